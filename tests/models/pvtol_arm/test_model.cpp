// Physics checks of the PVTOL-arm model: mass matrix, free fall, the paper's CoM form.
#include <cmath>
#include <cstring>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "models/pvtol_arm/model.h"

namespace aerocosim::pvtol_arm {
namespace {

constexpr Case kAllCases[] = {Case::RG, Case::RC, Case::EG, Case::EC};

struct RandomState {
  Eigen::VectorXd q, qd;
  Eigen::Vector3d u;
};

RandomState randomState(const Params& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  RandomState s;
  s.q = Eigen::VectorXd(p.nq());
  s.qd = Eigen::VectorXd(p.nq());
  for (int i = 0; i < p.nq(); ++i) {
    s.q[i] = 2.0 * U(rng);
    s.qd[i] = 3.0 * U(rng);
  }
  s.u = Eigen::Vector3d(10.0 + 5.0 * U(rng), U(rng), 2.0 * U(rng));
  return s;
}

Params generic(Case c, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-0.08, 0.08);
  Params p = nominalParams(c);
  if (!isCoinciding(c)) p.d1 = Eigen::Vector2d(U(rng), U(rng));
  p.d2 = Eigen::Vector2d(0.3 * U(rng), 0.2 + U(rng));
  p.dG = Eigen::Vector2d(U(rng), U(rng));
  return p;
}

/// Calls check(case, params, state) for `trials` random generic models and states of every case.
template <typename Check>
void forRandomModelsAndStates(unsigned seed, int trials, Check&& check) {
  std::mt19937 rng(seed);
  for (Case c : kAllCases) {
    for (int trial = 0; trial < trials; ++trial) {
      const Params p = generic(c, rng);
      const RandomState s = randomState(p, rng);
      check(c, p, s);
    }
  }
}

TEST(PvtolArmModel, MassMatrixIsSymmetricPositiveDefinite) {
  forRandomModelsAndStates(1, 50, [](Case c, const Params& p, const RandomState& s) {
    const Eigen::MatrixXd M = decompose(p, s.q, s.qd).M;
    EXPECT_LT((M - M.transpose()).norm(), 1e-15) << caseName(c);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-4) << caseName(c);
  });
}

// With u = 0 the only external force is gravity, so the whole-system CoM falls at exactly g
// whatever the joint, the offsets or the motion: p_c'' = [0, g].
TEST(PvtolArmModel, CenterOfMassFallsAtGravityWithoutInputs) {
  forRandomModelsAndStates(2, 50, [](Case c, const Params& p, const RandomState& s) {
    const Eigen::VectorXd qdd = accelerations(p, s.q, s.qd, Eigen::Vector3d::Zero());
    const Eigen::Vector2d acc = comAcceleration(p, s.q, s.qd, qdd);
    EXPECT_NEAR(acc.x(), 0.0, 1e-10) << caseName(c);
    EXPECT_NEAR(acc.y(), p.g, 1e-10) << caseName(c);
  });
}

// Thrust accelerates the CoM along -z1 with u_t / m_s whatever the other inputs (eq. 12, 20).
TEST(PvtolArmModel, ThrustAloneMovesTheCenterOfMass) {
  forRandomModelsAndStates(3, 1, [](Case c, const Params& p, const RandomState& s) {
    const Eigen::VectorXd qdd = accelerations(p, s.q, s.qd, s.u);
    const Eigen::Vector2d acc = comAcceleration(p, s.q, s.qd, qdd);
    const double ms = p.ms();
    EXPECT_NEAR(acc.x(), -std::sin(s.q[2]) * s.u[0] / ms, 1e-10) << caseName(c);
    EXPECT_NEAR(acc.y(), -std::cos(s.q[2]) * s.u[0] / ms + p.g, 1e-10) << caseName(c);
  });
}

// The paper's CoM-coordinate form, q' = [p_c theta1 theta12 (theta1m)]: (7)-(10) rigid,
// (48)-(50) elastic, written out here independently of the canonical model.
Eigen::VectorXd comFormAccelerations(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::Vector3d& u) {
  const int n = p.nq();
  const double ms = p.ms(), m1 = p.m1, m2 = p.m2, mm = p.mm;
  const double th1 = q[2], th12 = q[3], th2 = th12 - th1;
  auto R = [](double t) {
    Eigen::Matrix2d r;
    r << std::cos(t), std::sin(t), -std::sin(t), std::cos(t);
    return r;
  };
  auto Rb = [](double t) {
    Eigen::Matrix2d r;
    r << -std::sin(t), std::cos(t), -std::cos(t), -std::sin(t);
    return r;
  };
  const double ma = m1 * (m2 + mm) / ms * p.d1.squaredNorm() + p.J1;
  const double mb = m2 * (m1 + mm) / ms * p.d2.squaredNorm() + p.J2 + p.Jm;
  const double mab = m1 * m2 / ms * p.d1.dot(R(th2) * p.d2);
  const double cc = m1 * m2 / ms * p.d1.dot(Rb(th2) * p.d2);
  const bool elastic = p.joint == JointType::Elastic;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  M(0, 0) = M(1, 1) = ms;
  M(2, 2) = ma;
  M(2, 3) = M(3, 2) = mab;
  M(3, 3) = elastic ? mb - p.Jm : mb;
  if (elastic) M(4, 4) = p.Jm;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n), g = Eigen::VectorXd::Zero(n), fE = Eigen::VectorXd::Zero(n);
  c[2] = cc * qd[3] * qd[3];
  c[3] = -cc * qd[2] * qd[2];
  g[1] = -ms * p.g;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, 3);
  G(0, 0) = -std::sin(th1);
  G(1, 0) = -std::cos(th1);
  G(2, 0) = -(m2 + mm) / ms * p.d1.x() + p.dG.x();
  G(2, 1) = 1.0;
  G(2, 2) = -1.0;
  G(3, 0) = -m2 / ms * (p.d2.x() * std::cos(th2) + p.d2.y() * std::sin(th2));
  if (elastic) {
    G(4, 2) = 1.0;
    fE[3] = p.ke * (q[4] - q[3]);
    fE[4] = p.ke * (q[3] - q[4]);
  } else {
    G(3, 2) = 1.0;
  }
  return M.ldlt().solve(G * u - c - g + fE);
}

TEST(PvtolArmModel, AgreesWithThePapersCenterOfMassForm) {
  forRandomModelsAndStates(4, 50, [](Case c, const Params& p, const RandomState& s) {
    const Eigen::VectorXd qdd = accelerations(p, s.q, s.qd, s.u);
    // Map canonical accelerations to the CoM coordinates: the angles are shared and
    // p_c'' follows from differentiating the CoM kinematics.
    const Eigen::Vector2d pcdd = comAcceleration(p, s.q, s.qd, qdd);
    Eigen::VectorXd qCom = s.q, qdCom = s.qd;
    qCom.head<2>() = points(p, s.q, s.qd).p_c;
    qdCom.head<2>() = points(p, s.q, s.qd).v_c;
    const Eigen::VectorXd expected = comFormAccelerations(p, qCom, qdCom, s.u);
    EXPECT_NEAR(pcdd.x(), expected[0], 1e-9) << caseName(c);
    EXPECT_NEAR(pcdd.y(), expected[1], 1e-9) << caseName(c);
    for (int i = 2; i < p.nq(); ++i) EXPECT_NEAR(qdd[i], expected[i], 1e-9) << caseName(c) << " row " << i;
  });
}

TEST(PvtolArmModel, HoverEquilibriumHasZeroAcceleration) {
  std::mt19937 rng(5);
  for (Case c : kAllCases) {
    const Params p = generic(c, rng);
    const Equilibrium e = hoverEquilibrium(p, 0.3, -1.0, 0.4);
    const Eigen::VectorXd qdd = accelerations(p, e.q, Eigen::VectorXd::Zero(p.nq()), e.u);
    EXPECT_LT(qdd.norm(), 1e-12) << caseName(c);
  }
}

// Power balance: dE/dt = u . (G^T qd), the work rate of the inputs (no dissipation in (1)).
TEST(PvtolArmModel, EnergyRateEqualsInputPower) {
  forRandomModelsAndStates(6, 1, [](Case c, const Params& p, const RandomState& s) {
    const Eigen::VectorXd qdd = accelerations(p, s.q, s.qd, s.u);
    const double h = 1e-5;
    const double Ep = totalEnergy(p, s.q + h * s.qd + 0.5 * h * h * qdd, s.qd + h * qdd);
    const double Em = totalEnergy(p, s.q - h * s.qd + 0.5 * h * h * qdd, s.qd - h * qdd);
    const Eigen::MatrixXd G = decompose(p, s.q, s.qd).G;
    EXPECT_NEAR((Ep - Em) / (2 * h), s.u.dot(G.transpose() * s.qd), 1e-5) << caseName(c);
  });
}

}  // namespace
}  // namespace aerocosim::pvtol_arm

namespace aerocosim::pvtol_arm {
namespace {

// The power of the inputs is u^T G^T qd, input by input.
TEST(PvtolArmModel, InputPowerIsTheWorkRateOfEachInput) {
  forRandomModelsAndStates(7, 5, [](Case c, const Params& p, const RandomState& s) {
    const Eigen::MatrixXd G = decompose(p, s.q, s.qd).G;
    double power[3];
    inputPower(p, s.q.data(), s.qd.data(), s.u.data(), power);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(power[j], s.u[j] * G.col(j).dot(s.qd), 1e-12) << caseName(c) << " input " << j;
  });
}

}  // namespace
}  // namespace aerocosim::pvtol_arm

namespace aerocosim::pvtol_arm {
namespace {

bool sameBits(const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }

// The plant's right-hand side computes the sines once for the dynamics and the input powers:
// each must be, to the bit, what it gives from its own std::sin and std::cos (as before).
TEST(PvtolArmModel, SharedAnglesGiveTheBitsOfSeparateSines) {
  forRandomModelsAndStates(8, 20, [](Case c, const Params& p, const RandomState& s) {
    const double* q = s.q.data();
    const Angles<double> shared = anglesOf(q);
    const double s1 = std::sin(q[2]), c1 = std::cos(q[2]), s12 = std::sin(q[3]), c12 = std::cos(q[3]);
    const Angles<double> separate{s1, c1, s12, c12};
    EXPECT_TRUE(sameBits(&shared.s1, &separate.s1, 1) && sameBits(&shared.c1, &separate.c1, 1) &&
                sameBits(&shared.s12, &separate.s12, 1) && sameBits(&shared.c12, &separate.c12, 1))
        << caseName(c);
    double qdd_shared[kMaxQ], qdd_own[kMaxQ], power_shared[3], power_own[3];
    forwardDynamics(p, shared, q, s.qd.data(), s.u.data(), qdd_shared);
    forwardDynamics(p, separate, q, s.qd.data(), s.u.data(), qdd_own);
    EXPECT_TRUE(sameBits(qdd_shared, qdd_own, p.nq())) << caseName(c);
    inputPower(p, shared.s1, shared.c1, s.qd.data(), s.u.data(), power_shared);
    inputPower(p, s1, c1, s.qd.data(), s.u.data(), power_own);
    EXPECT_TRUE(sameBits(power_shared, power_own, 3)) << caseName(c);
  });
}

}  // namespace
}  // namespace aerocosim::pvtol_arm
