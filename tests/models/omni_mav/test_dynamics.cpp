// Omni MAV (the omni MAV paper) dynamics: the equations of motion (3) against the articulated-body
// algorithm (22)-(26), and physics invariants (energy, CoM free fall, momentum, hover).
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "models/omni_mav/model.h"
#include "tests/models/omni_mav/test_helpers.h"

namespace aerocosim::omni_mav {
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
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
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
  const Params P = nominalParams(Design::PJD2);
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
  const Params P = nominalParams(Design::PJD1);
  const State s = randomState(rng);
  Input u = randomInput(rng);
  const Accel a0 = accelerations(P, s, u);
  u.uv = Eigen::Vector2d(5.0, -7.0);
  EXPECT_EQ(maxDiff(accelerations(P, s, u), a0), 0.0);
  EXPECT_EQ(stateDerivative(P, s, u).q5_d, u.uv);
}

TEST(OmniMavDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng(14);
  const Params P = nominalParams(Design::PJD1);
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
  const Params P = nominalParams(Design::PJD1);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(rng);
    const Eigen::Matrix<double, 12, 12> M = massMatrix(P, s, Eigen::Vector3d::Zero());
    Eigen::Matrix<double, 12, 1> x2;
    x2 << s.w, s.v - s.w.cross(s.p), s.qtd;
    EXPECT_NEAR(kineticEnergy(P, s), 0.5 * x2.dot(M * x2), 1e-12 * (1.0 + kineticEnergy(P, s)));
  }
}

TEST(OmniMavDynamics, EnergyIsConservedWithoutThrustAndFriction) {
  // PJD1 only: PJD2's spring torque acts on q_j1 but depends on q_j2, it has no potential (docs/errata.md, O10).
  std::mt19937 rng(16);
  Params P = nominalParams(Design::PJD1);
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
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);  // friction and (PJD2) springs are internal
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
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
    for (int trial = 0; trial < 10; ++trial) {
      State s = randomState(rng);
      Input u = randomInput(rng);
      u.uv.setZero();  // keep propeller 5's direction constant over the difference
      const Eigen::Vector3d dut =
          (linearMomentum(P, rk4Step(P, s, u, h)) - linearMomentum(P, rk4Step(P, s, u, -h))) / (2.0 * h);
      const Eigen::Vector3d F = externalForce(P, s, u.f);
      EXPECT_LT((dut - F).norm(), 2e-5) << designName(d) << " " << dut.transpose() << " vs " << F.transpose();
      // The momentum is the CoM's: m_tot times the CoM velocity.
      const Eigen::Vector3d vc =
          (centerOfMass(P, rk4Step(P, s, u, h)) - centerOfMass(P, rk4Step(P, s, u, -h))) / (2.0 * h);
      EXPECT_LT((linearMomentum(P, s) - P.m_tot() * vc).norm(), 2e-5);
    }
  }
}

TEST(OmniMavDynamics, HoversAtIdentityWithEqualThrusts) {
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
    State s;
    s.p = Eigen::Vector3d(1.0, -1.0, 2.0);
    Input u;
    u.f.setConstant(P.m_tot() * P.g / 4.0);
    EXPECT_NEAR(u.f(0), 7.3575, 1e-12);  // = fbar (49): m_a = m_p (docs/errata.md, O7)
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
}  // namespace aerocosim::omni_mav

namespace aerocosim::omni_mav {
namespace {

using J1 = Jet<1>;

template <int R, int C>
Eigen::Matrix<J1, R, C> jetOf(const Eigen::Matrix<double, R, C>& x, const Eigen::Matrix<double, R, C>& xdot) {
  Eigen::Matrix<J1, R, C> j;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) j(r, c) = J1::variable(x(r, c), xdot(r, c));
  return j;
}

TEST(OmniMavDynamics, BothMethodsRunOnJetsAndGiveTheTimeDerivativeOfTheAccelerations) {
  // The jets carry the directional derivative of the accelerations along sdot = f(s, u);
  // compare with central differences along the same direction (these random states are
  // violent, |d a/dt| ~ 1e3, so differences along the flow itself would need tiny steps).
  std::mt19937 rng(19);
  const double h = 1e-6;
  for (Design d : testing::kDesigns) {
    const Params P = nominalParams(d);
    for (int trial = 0; trial < 5; ++trial) {
      const State s = randomState(rng);
      Input u = randomInput(rng);
      u.uv.setZero();
      const StateDot<double> sd = stateDerivative(P, s, u);
      StateT<J1> js;
      js.p = jetOf<3, 1>(s.p, sd.p_d);
      js.R = jetOf<3, 3>(s.R, sd.R_d);
      js.v = jetOf<3, 1>(s.v, sd.v_d);
      js.w = jetOf<3, 1>(s.w, sd.w_d);
      js.qt = jetOf<6, 1>(s.qt, sd.qt_d);
      js.qtd = jetOf<6, 1>(s.qtd, sd.qtd_d);
      js.q5 = jetOf<2, 1>(s.q5, sd.q5_d);
      InputT<J1> ju;
      ju.f = u.f.cast<J1>();
      const AccelT<J1> dut = accelerationsAba<J1>(P, js, ju);
      const AccelT<J1> eom = accelerationsEom<J1>(P, js, ju);
      const Accel ap = accelerations(P, testing::addScaled(s, sd, h), u);
      const Accel am = accelerations(P, testing::addScaled(s, sd, -h), u);
      const Accel a0 = accelerations(P, s, u);
      Eigen::Matrix<double, 12, 1> fd, jet, jetEom, val;
      fd << (ap.p_dd - am.p_dd) / (2 * h), (ap.w_d - am.w_d) / (2 * h), (ap.qt_dd - am.qt_dd) / (2 * h);
      for (int i = 0; i < 3; ++i) {
        jet(i) = dut.p_dd(i).derivative(1), jet(3 + i) = dut.w_d(i).derivative(1);
        jetEom(i) = eom.p_dd(i).derivative(1), jetEom(3 + i) = eom.w_d(i).derivative(1);
        val(i) = dut.p_dd(i).value() - a0.p_dd(i), val(3 + i) = dut.w_d(i).value() - a0.w_d(i);
      }
      for (int i = 0; i < 6; ++i) {
        jet(6 + i) = dut.qt_dd(i).derivative(1);
        jetEom(6 + i) = eom.qt_dd(i).derivative(1);
        val(6 + i) = dut.qt_dd(i).value() - a0.qt_dd(i);
      }
      EXPECT_LT(val.cwiseAbs().maxCoeff(), 1e-10);
      EXPECT_LT((jet - jetEom).cwiseAbs().maxCoeff(), 1e-7 * (1.0 + jet.norm()));
      EXPECT_LT((jet - fd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + jet.norm())) << designName(d) << "\n"
                                                                             << jet.transpose() << "\n"
                                                                             << fd.transpose();
    }
  }
}

}  // namespace
}  // namespace aerocosim::omni_mav

namespace aerocosim::omni_mav {
namespace {

using Mat6d = Eigen::Matrix<double, 6, 6>;
using Vec6d = Eigen::Matrix<double, 6, 1>;

Mat6d adMatrix(const Vec6d& V) {
  Mat6d A = Mat6d::Zero();
  A.topLeftCorner<3, 3>() = skew<double>(V.head<3>());
  A.bottomRightCorner<3, 3>() = skew<double>(V.head<3>());
  A.bottomLeftCorner<3, 3>() = skew<double>(V.tail<3>());
  return A;
}
Mat6d inertiaRate(const Mat6d& M, const Vec6d& V) { return -M * adMatrix(V) - adMatrix(V).transpose() * M; }

/// Table I's bias h assembled literally, with each of its three doubtful readings switchable.
struct TableIReading {
  bool inertiaRateWithV1;  ///< Mdot_Bj = -M ad_{V1} - ad_{V1}^T M (as printed) instead of V_j
  bool screwRateWithVj;    ///< Sdot_j = ad_{V_j} S_j for both columns (as printed)
  bool extraJointTerm;     ///< h_j with the "+ Mdot_Bj S_j qd_j" term (as printed)
};

double worstAccelerationErrorOf(const TableIReading& r, unsigned seed) {
  std::mt19937 rng(seed);
  const Params P = nominalParams(Design::PJD1);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(rng);
    const Input u = randomInput(rng);
    Terms<double> t;
    computeTerms<double>(P, s, u.f, t, s.p);
    EomTerms<double> e;
    computeEomTerms<double>(t, e);
    Vec6d hb = inertiaRate(t.M1, t.V1) * t.V1;
    for (int l = 0; l < 3; ++l) {
      const LinkTerms<double>& L = t.link[l];
      Eigen::Matrix<double, 6, 2> S, Sd;
      S << L.S1, L.S2;
      if (r.screwRateWithVj)
        Sd << adMatrix(L.V) * L.S1, adMatrix(L.V) * L.S2;
      else
        Sd << L.S1dot, L.S2dot;
      const Mat6d Md = inertiaRate(L.M, r.inertiaRateWithV1 ? t.V1 : L.V);
      const Eigen::Vector2d qd(L.qd1, L.qd2);
      hb += Md * t.V1 + (L.M * Sd + Md * S) * qd;  // h_b of Table I (with Mdot_bb V_1)
      Eigen::Matrix<double, 6, 2> joint = L.M * Sd;
      if (r.extraJointTerm) joint += Md * S;
      e.h.segment<2>(6 + 2 * l) = S.transpose() * (joint * qd + Md * L.V);
    }
    e.h.head<6>() = hb;
    const Eigen::Matrix<double, 12, 1> x = e.M.ldlt().solve(e.rhs());
    const Accel ref = accelerations(P, s, u, DynamicsMethod::ArticulatedBody);
    worst = std::max(
        {worst, (x.head<3>() - ref.w_d).cwiseAbs().maxCoeff(), (x.tail<6>() - ref.qt_dd).cwiseAbs().maxCoeff()});
  }
  return worst;
}

TEST(OmniMavDynamics, TableIBiasIsRightOnlyWithTheCorrectedReadings) {
  // The reading used by the model (models/omni_mav/eom.h): Mdot_Bj with V_j, Sdot_j1 = ad_{V1} S_j1,
  // Sdot_j2 = ad_{V1 + S_j1 qd_j1} S_j2, no extra joint term. Any printed reading breaks it.
  EXPECT_LT(worstAccelerationErrorOf({false, false, false}, 31), 1e-9);
  EXPECT_GT(worstAccelerationErrorOf({true, false, false}, 31), 1e-2);
  EXPECT_GT(worstAccelerationErrorOf({false, true, false}, 31), 1e-2);
  EXPECT_GT(worstAccelerationErrorOf({false, false, true}, 31), 1e-2);
  EXPECT_GT(worstAccelerationErrorOf({true, true, true}, 31), 1e-2);
}

}  // namespace
}  // namespace aerocosim::omni_mav

namespace aerocosim::omni_mav {
namespace {

TEST(OmniMavState, QuaternionHelpersMatchTheRotationAndItsRate) {
  std::mt19937 rng(41);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector4d q(N(rng), N(rng), N(rng), N(rng));
    q /= q.norm();
    if (q(0) < 0.0) q = -q;
    const Eigen::Matrix3d R = rotationFromQuaternion<double>(q);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT((quaternionFromRotation(R) - q).norm(), 1e-12);
    // Hamilton, scalar first, base -> world: the same as Eigen's Quaterniond(w, x, y, z).
    EXPECT_LT((Eigen::Quaterniond(q(0), q(1), q(2), q(3)).toRotationMatrix() - R).norm(), 1e-14);
    // qdot for the WORLD angular velocity gives Rdot = [w] R.
    const Eigen::Vector3d w(N(rng), N(rng), N(rng));
    const double h = 1e-6;
    const Eigen::Matrix3d Rdot =
        (rotationFromQuaternion<double>(Eigen::Vector4d(q + h * quaternionRateWorld<double>(q, w))) -
         rotationFromQuaternion<double>(Eigen::Vector4d(q - h * quaternionRateWorld<double>(q, w)))) /
        (2.0 * h);
    EXPECT_LT((Rdot - skew<double>(w) * R).norm(), 1e-8);
    State s;
    s.R = R;
    s.setAngularVelocityBody(R.transpose() * w);
    EXPECT_LT((s.w - w).norm(), 1e-14);
    EXPECT_LT((s.angularVelocityBody() - R.transpose() * w).norm(), 1e-14);
  }
  // R = Rx(roll) Ry(pitch) Rz(yaw), and back.
  EXPECT_LT((rotationFromRpy<double>(0.1, 0.2, 0.3) - rotX<double>(0.1) * rotY<double>(0.2) * rotZ<double>(0.3)).norm(),
            1e-15);
  EXPECT_LT((rollPitchYawOf(rotationFromRpy<double>(-1.0, 0.7, 2.5)) - Eigen::Vector3d(-1.0, 0.7, 2.5)).norm(), 1e-14);
  EXPECT_NEAR(rotY<double>(0.5)(0, 2), std::sin(0.5), 1e-15);  // right-handed about y
}

}  // namespace
}  // namespace aerocosim::omni_mav
