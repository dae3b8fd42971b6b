// Omni MAV (paper 001) dynamics: the equations of motion (3) against the articulated-body
// algorithm (22)-(26), and physics invariants (energy, CoM free fall, momentum, hover).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "models/omni_mav/omni_mav_model.h"
#include "tests/models/omni_mav_test_helpers.h"

namespace aerocosim::omni {
namespace {

using testing::kDesigns;
using testing::randomInput;
using testing::randomState;
using testing::rk4Step;

double maxDiff(const Accel& a, const Accel& b) {
  return std::max({(a.p_dd - b.p_dd).cwiseAbs().maxCoeff(), (a.w_d - b.w_d).cwiseAbs().maxCoeff(),
                   (a.qt_dd - b.qt_dd).cwiseAbs().maxCoeff()});
}

TEST(OmniMavDynamics, MassMatrixMethodAndArticulatedBodyAlgorithmAgree) {
  std::mt19937 rng(11);
  for (OmniDesign d : kDesigns) {
    const OmniMavParams P = nominalOmniParams(d);
    for (int trial = 0; trial < 200; ++trial) {
      const State s = randomState(rng);
      const Input u = randomInput(rng);
      const Accel dut = accelerations(P, s, u, DynamicsMethod::ArticulatedBody);
      const Accel ref = accelerations(P, s, u, DynamicsMethod::MassMatrix);
      ASSERT_LT(maxDiff(dut, ref), 1e-9) << designName(d) << " trial " << trial;
      // Accelerations are large and state dependent here: the comparison is not trivially 0 = 0.
      EXPECT_GT(ref.qt_dd.norm(), 1e-3);
    }
  }
}

TEST(OmniMavDynamics, AccelerationsDoNotDependOnTheInertialOriginOfTheSpatialTerms) {
  std::mt19937 rng(12);
  const OmniMavParams P = nominalOmniParams(OmniDesign::PJD2);
  for (int trial = 0; trial < 50; ++trial) {
    const State s = randomState(rng);
    const Input u = randomInput(rng);
    const Accel atBase = accelerationsAba<double>(P, s, u);
    const Eigen::Vector3d world = Eigen::Vector3d::Zero();
    // About o = 0 the spatial terms grow with |p| (up to 5 m here): a little more rounding.
    EXPECT_LT(maxDiff(accelerationsAba<double>(P, s, u, world), atBase), 1e-8);
    EXPECT_LT(maxDiff(accelerationsEom<double>(P, s, u, world), atBase), 1e-8);
  }
}

TEST(OmniMavDynamics, ServoRatesDoNotReactOnTheBase) {
  // B5 is a point mass at its joint centre: u_v moves only the direction of propeller 5 later.
  std::mt19937 rng(13);
  const OmniMavParams P = nominalOmniParams(OmniDesign::PJD1);
  const State s = randomState(rng);
  Input u = randomInput(rng);
  const Accel a0 = accelerations(P, s, u);
  u.uv = Eigen::Vector2d(5.0, -7.0);
  EXPECT_EQ(maxDiff(accelerations(P, s, u), a0), 0.0);
  EXPECT_EQ(stateDerivative(P, s, u).q5_d, u.uv);
}

TEST(OmniMavDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng(14);
  const OmniMavParams P = nominalOmniParams(OmniDesign::PJD1);
  for (int trial = 0; trial < 100; ++trial) {
    const State s = randomState(rng);
    for (const Eigen::Vector3d& o : {Eigen::Vector3d(s.p), Eigen::Vector3d(Eigen::Vector3d::Zero())}) {
      const Eigen::Matrix<double, 12, 12> dut = massMatrix(P, s, o);
      EXPECT_LT((dut - dut.transpose()).cwiseAbs().maxCoeff(), 1e-14);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> eig(dut);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-7);
    }
  }
}

TEST(OmniMavDynamics, KineticEnergyIsHalfTheMassMatrixQuadraticForm) {
  std::mt19937 rng(15);
  const OmniMavParams P = nominalOmniParams(OmniDesign::PJD1);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(rng);
    const Eigen::Matrix<double, 12, 12> M = massMatrix(P, s, Eigen::Vector3d::Zero());
    Eigen::Matrix<double, 12, 1> x2;
    x2 << s.w, s.v - s.w.cross(s.p), s.qtd;
    EXPECT_NEAR(kineticEnergy(P, s), 0.5 * x2.dot(M * x2), 1e-12 * (1.0 + kineticEnergy(P, s)));
  }
}

TEST(OmniMavDynamics, EnergyIsConservedWithoutThrustAndFriction) {
  // PJD1 only: PJD2's spring torque acts on q_j1 but depends on q_j2, it has no potential (ERRATA omni 5).
  std::mt19937 rng(16);
  OmniMavParams P = nominalOmniParams(OmniDesign::PJD1);
  P.b_fx = P.b_fy = 0.0;
  State s = randomState(rng);
  const Input u;  // f = 0, u_v = 0
  const double E0 = totalEnergy(P, s);
  double maxKinetic = 0.0, maxDrift = 0.0;
  for (int step = 0; step < 2000; ++step) {  // 1 s at 0.5 ms
    s = rk4Step(P, s, u, 5e-4);
    maxKinetic = std::max(maxKinetic, kineticEnergy(P, s));
    maxDrift = std::max(maxDrift, std::abs(totalEnergy(P, s) - E0));
  }
  EXPECT_LT(maxDrift, 1e-7 * maxKinetic);
  EXPECT_GT(maxKinetic, 1.0);  // it did move
  // With friction the energy must go down: the check above can fail.
  P.b_fx = P.b_fy = 0.9;
  State s2 = randomState(rng);
  const double E1 = totalEnergy(P, s2);
  for (int step = 0; step < 200; ++step) s2 = rk4Step(P, s2, u, 5e-4);
  EXPECT_LT(totalEnergy(P, s2), E1 - 1e-3);
}

TEST(OmniMavDynamics, SystemCenterOfMassFallsFreelyWithoutThrust) {
  std::mt19937 rng(17);
  const double h = 2e-4;  // central differences: truncation O(h^2), rounding O(eps/h^2)
  for (OmniDesign d : kDesigns) {
    const OmniMavParams P = nominalOmniParams(d);  // friction and (PJD2) springs are internal
    for (int trial = 0; trial < 10; ++trial) {
      const State s = randomState(rng);
      Input u;
      u.uv = Eigen::Vector2d(0.3, -0.2);
      const Eigen::Vector3d cp = centerOfMass(P, rk4Step(P, s, u, h));
      const Eigen::Vector3d c0 = centerOfMass(P, s);
      const Eigen::Vector3d cm = centerOfMass(P, rk4Step(P, s, u, -h));
      const Eigen::Vector3d dut = (cp - 2.0 * c0 + cm) / (h * h);
      EXPECT_LT((dut - Eigen::Vector3d(0.0, 0.0, -P.g)).norm(), 2e-5) << designName(d) << " " << dut.transpose();
    }
  }
}

TEST(OmniMavDynamics, LinearMomentumRateEqualsThrustsPlusGravity) {
  std::mt19937 rng(18);
  const double h = 2e-4;
  for (OmniDesign d : kDesigns) {
    const OmniMavParams P = nominalOmniParams(d);
    for (int trial = 0; trial < 10; ++trial) {
      State s = randomState(rng);
      Input u = randomInput(rng);
      u.uv.setZero();  // keep propeller 5's direction constant over the difference
      const Eigen::Vector3d dut =
          (linearMomentum(P, rk4Step(P, s, u, h)) - linearMomentum(P, rk4Step(P, s, u, -h))) / (2.0 * h);
      const Eigen::Vector3d F = externalForce(P, s, u.f);
      EXPECT_LT((dut - F).norm(), 2e-5) << designName(d) << " " << dut.transpose() << " vs " << F.transpose();
      // The momentum is the CoM's: m_tot times the CoM velocity.
      const Eigen::Vector3d vc = (centerOfMass(P, rk4Step(P, s, u, h)) - centerOfMass(P, rk4Step(P, s, u, -h))) / (2.0 * h);
      EXPECT_LT((linearMomentum(P, s) - P.m_tot() * vc).norm(), 2e-5);
    }
  }
}

TEST(OmniMavDynamics, HoversAtIdentityWithEqualThrusts) {
  for (OmniDesign d : kDesigns) {
    const OmniMavParams P = nominalOmniParams(d);
    State s;
    s.p = Eigen::Vector3d(1.0, -1.0, 2.0);
    Input u;
    u.f.setConstant(P.m_tot() * P.g / 4.0);
    EXPECT_NEAR(u.f(0), 7.3575, 1e-12);  // = fbar (49): m_a = m_p (ERRATA omni 1)
    for (DynamicsMethod m : {DynamicsMethod::MassMatrix, DynamicsMethod::ArticulatedBody}) {
      const Accel dut = accelerations(P, s, u, m);
      EXPECT_LT(dut.p_dd.norm() + dut.w_d.norm() + dut.qt_dd.norm(), 1e-12) << designName(d);
    }
    // 10 % more thrust: straight up at 0.1 g, no rotation, joints stay.
    u.f *= 1.1;
    const Accel up = accelerations(P, s, u);
    EXPECT_LT((up.p_dd - Eigen::Vector3d(0.0, 0.0, 0.1 * P.g)).norm(), 1e-12);
    EXPECT_LT(up.w_d.norm() + up.qt_dd.norm(), 1e-12);
  }
}

}  // namespace
}  // namespace aerocosim::omni
