// Omni MAV (the omni MAV paper) equilibria, Sec. III and VII-B: PJD2's vertical configuration (42) with
// the thrusts (49), PJD1's with the residual drag (50)-(54). Every equilibrium is plugged back
// into the dynamics here, independently of the solver's own check.
#include <cmath>

#include <gtest/gtest.h>

#include "models/omni_mav/equilibrium.h"
#include "models/omni_mav/model.h"
#include "tests/models/omni_mav/test_helpers.h"

namespace aerocosim::omni_mav {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Largest acceleration (either method) at the equilibrium with zero velocities.
double residualAcceleration(const Params& P, const Eigen::Matrix3d& R, const Equilibrium& e) {
  State s;
  s.p = Eigen::Vector3d(0.3, -2.0, 5.0);  // the position must not matter
  s.R = R;
  s.qt = e.q_te;
  s.q5 = e.q_5e;
  Input u;
  u.f = e.f_e;
  u.uv = Eigen::Vector2d(0.2, 0.1);  // nor the servo rate
  double worst = 0.0;
  for (DynamicsMethod m : {DynamicsMethod::MassMatrix, DynamicsMethod::ArticulatedBody}) {
    const Accel a = accelerations(P, s, u, m);
    worst = std::max({worst, a.p_dd.norm(), a.w_d.norm(), a.qt_dd.norm()});
  }
  return worst;
}

double minPropellerVerticality(const Params& P, const Eigen::Matrix3d& R, const Equilibrium& e) {
  State s;
  s.R = R;
  s.qt = e.q_te;
  s.q5 = e.q_5e;
  double worst = 1.0;
  for (const auto& prop : propellers(P, s)) worst = std::min(worst, prop.axis.z());
  return worst;
}

Eigen::Matrix3d pitch(double deg) { return rotY<double>(deg * kDeg); }
Eigen::Matrix3d secVPose() { return rotX<double>(-60 * kDeg) * rotY<double>(-30 * kDeg) * rotZ<double>(60 * kDeg); }

TEST(OmniMavEquilibrium, Pjd2HasVerticalPropellersAndMinimalThrustAtEveryPose) {
  const Params P = nominalParams(Design::PJD2);
  EXPECT_NEAR(P.fbar(), 7.3575, 1e-12);
  std::mt19937 rng(21);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix3d R = testing::randomRotation(rng);
    const Equilibrium dut = equilibrium(P, R);
    ASSERT_TRUE(dut.exists) << dut.reason;
    EXPECT_NEAR(dut.f_e.sum(), P.m_tot() * P.g, 1e-9);
    EXPECT_NEAR(dut.thrust_ratio, 1.0, 1e-12);
    EXPECT_NEAR(dut.internal_force_excess, 0.0, 1e-12);
    EXPECT_LT((dut.f_e - Eigen::Vector4d::Constant(P.fbar())).norm(), 1e-12);  // (49)
    EXPECT_GT(minPropellerVerticality(P, R, dut), 1.0 - 1e-12);
    EXPECT_LT(residualAcceleration(P, R, dut), 1e-9);
    EXPECT_EQ(dut.path, "vertical");
  }
}

TEST(OmniMavEquilibrium, VerticalJointAnglesAgreeWithEq42WhereItAppliesAndExtendIt) {
  std::mt19937 rng(22);
  int flipped = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d R = testing::randomRotation(rng);
    const Eigen::Vector2d dut = verticalJointAngles(R);
    // The link z axis is the world vertical seen from the base, R_j e3 = R^T e3 (41).
    const Eigen::Vector3d z = rotX<double>(dut(0)) * rotY<double>(dut(1)) * Eigen::Vector3d::UnitZ();
    EXPECT_LT((z - R.transpose() * Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    // (42) as printed: l_s1 = -r32 / sqrt(1 - r31^2), l_c1 = +sqrt(1 - l_s1^2), l_s2 = r31.
    const double r31 = R(2, 0), r32 = R(2, 1), r33 = R(2, 2);
    const double ls1 = -r32 / std::sqrt(1.0 - r31 * r31), lc1 = std::sqrt(1.0 - ls1 * ls1);
    const double ls2 = r31, lc2 = std::sqrt(1.0 - ls2 * ls2);
    const Eigen::Vector2d printed(std::atan2(ls1, lc1), std::atan2(ls2, lc2));
    if (r33 >= 0.0) {
      EXPECT_LT((printed - dut).norm(), 1e-9);
    } else {  // base tilted beyond 90 deg: (42) points the propellers away from the vertical
      const Eigen::Vector3d zp = rotX<double>(printed(0)) * rotY<double>(printed(1)) * Eigen::Vector3d::UnitZ();
      EXPECT_GT((zp - R.transpose() * Eigen::Vector3d::UnitZ()).norm(), 1e-3);
      ++flipped;
    }
  }
  EXPECT_GT(flipped, 50);
}

TEST(OmniMavEquilibrium, Pjd1AtIdentityIsTheVerticalConfigurationWithoutInternalForce) {
  // With the base level, q_j2 = 0: the drag torque has no component on e_j1 (tau_dj = k f sin q_j2 = 0),
  // so PJD1's continued equilibrium is the vertical one, exactly at m_tot g. (The paper's ~2 %
  // excess is at the Sec. V attitude, +60 deg about y_w: see below.)
  const Params P = nominalParams(Design::PJD1);
  const Equilibrium dut = equilibrium(P, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(dut.exists) << dut.reason;
  EXPECT_NEAR(dut.thrust_ratio, 1.0, 1e-12);
  EXPECT_LT(dut.q_te.norm() + dut.q_5e.norm(), 1e-12);
  EXPECT_LT(residualAcceleration(P, Eigen::Matrix3d::Identity(), dut), 1e-9);
}

TEST(OmniMavEquilibrium, Pjd1At60DegreesPitchNeedsAbout1Point6PercentMoreThrust) {
  // Sec. V's attitude set point R = Ry(60 deg): the paper reports about 2 % (Fig. 5), an
  // independent implementation 1.6 % (docs/errata.md, O8).
  const Params P = nominalParams(Design::PJD1);
  const Equilibrium dut = equilibrium(P, pitch(60.0));
  ASSERT_TRUE(dut.exists) << dut.reason;
  EXPECT_NEAR(dut.internal_force_excess, 0.016, 0.001);
  EXPECT_NEAR(dut.thrust_ratio, 1.0 + dut.internal_force_excess, 1e-15);
  EXPECT_GT(dut.f_e.minCoeff(), 0.0);
  EXPECT_LT(residualAcceleration(P, pitch(60.0), dut), 1e-9);
  // Prop. 1, statement 3: with drag, the propellers are not all vertical.
  EXPECT_LT(minPropellerVerticality(P, pitch(60.0), dut), 1.0 - 1e-4);
}

TEST(OmniMavEquilibrium, SecVInitialPoseHasAnEquilibriumForBothDesigns) {
  for (Design d : testing::kDesigns) {
    const Params P = nominalParams(d);
    const Equilibrium dut = equilibrium(P, secVPose());
    ASSERT_TRUE(dut.exists) << designName(d) << ": " << dut.reason;
    EXPECT_LT(residualAcceleration(P, secVPose(), dut), 1e-9);
    EXPECT_GT(dut.f_e.minCoeff(), 0.0);
    if (d == Design::PJD1) {
      EXPECT_GT(dut.internal_force_excess, 1e-4);
      EXPECT_LT(dut.internal_force_excess, 0.01);
    } else {
      EXPECT_NEAR(dut.thrust_ratio, 1.0, 1e-12);
    }
  }
}

TEST(OmniMavEquilibrium, Pjd1ExistsAlongPitchOnlyBetweenAboutMinus57And64Degrees) {
  const Params P = nominalParams(Design::PJD1);
  for (double deg : {-56.0, -40.0, -10.0, 10.0, 30.0, 63.0}) {
    const Equilibrium dut = equilibrium(P, pitch(deg));
    ASSERT_TRUE(dut.exists) << deg << ": " << dut.reason;
    EXPECT_LT(residualAcceleration(P, pitch(deg), dut), 1e-9) << deg;
    EXPECT_GT(dut.internal_force_excess, 0.0) << deg;
  }
  // The excess grows fast towards the edges.
  EXPECT_GT(equilibrium(P, pitch(63.0)).internal_force_excess, 0.03);
  for (double deg : {-58.0, -70.0, 65.0, 80.0}) {
    const Equilibrium dut = equilibrium(P, pitch(deg));
    EXPECT_FALSE(dut.exists) << deg;
    EXPECT_FALSE(dut.reason.empty()) << deg;
  }
}

TEST(OmniMavEquilibrium, DragAndPosePathsFindTheSameBranch) {
  const Params P = nominalParams(Design::PJD1);
  for (const Eigen::Matrix3d& R :
       {pitch(45.0), pitch(-10.0), secVPose(), Eigen::Matrix3d(rotX<double>(0.5) * rotY<double>(0.3))}) {
    const Equilibrium drag = equilibrium(P, R, EquilibriumSearch::DragOnly);
    const Equilibrium dut = equilibrium(P, R, EquilibriumSearch::PoseOnly);
    ASSERT_TRUE(drag.exists && dut.exists) << drag.reason << " / " << dut.reason;
    EXPECT_LT((dut.f_e - drag.f_e).norm() + (dut.q_te - drag.q_te).norm() + (dut.q_5e - drag.q_5e).norm(), 1e-9);
  }
}

TEST(OmniMavEquilibrium, AnyReportedEquilibriumBalancesAndYawDoesNotMatter) {
  const Params P = nominalParams(Design::PJD1);
  std::mt19937 rng(23);
  int found = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d R = testing::randomRotation(rng);
    const Equilibrium dut = equilibrium(P, R);
    if (!dut.exists) continue;
    ++found;
    EXPECT_LT(residualAcceleration(P, R, dut), 1e-9);
    EXPECT_GE(dut.f_e.minCoeff(), 0.0);
    EXPECT_GE(dut.internal_force_excess, 0.0);
    // Gravity is invariant under a rotation about z_w: the same joint angles and thrusts.
    const Eigen::Matrix3d yawed = rotZ<double>(1.0) * R;
    const Equilibrium same = equilibrium(P, yawed);
    ASSERT_TRUE(same.exists);
    EXPECT_LT((same.f_e - dut.f_e).norm() + (same.q_te - dut.q_te).norm(), 1e-8);
  }
  EXPECT_GT(found, 10);
}

}  // namespace
}  // namespace aerocosim::omni_mav
