// Aerial grasping in the PVTOL-arm model (models/pvtol_arm/grasp.h) against physics:
// the link with the object is the same rigid body as link plus point mass (kinetic and
// potential energy, mass matrix), P_E stays put, and the impact force over T_i is a momentum
// balance: the robot ends with the momentum it would have had plus gravity on the object.
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "models/pvtol_arm/grasp.h"
#include "models/pvtol_arm/model.h"

namespace aerocosim::pvtol_arm {
namespace {

constexpr Case kAllCases[] = {Case::RG, Case::RC, Case::EG, Case::EC};
constexpr double kMo = 0.5;  // [kg] Sec. VIII-C

struct State {
  Eigen::VectorXd q, qd;
};

State randomState(const Params& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s{Eigen::VectorXd(p.nq()), Eigen::VectorXd(p.nq())};
  for (int i = 0; i < p.nq(); ++i) {
    s.q[i] = 2.0 * U(rng);
    s.qd[i] = 3.0 * U(rng);
  }
  return s;
}

Params withOffsets(Case c) {
  Params p = nominalParams(c);
  p.de = Eigen::Vector2d(0.03, 0.2);  // off the link axis, so every term of the shift shows
  return p;
}

TEST(PvtolGrasp, LinkWithObjectIsLinkPlusPointMass) {
  std::mt19937 rng(11);
  for (Case c : kAllCases) {
    const Params p = withOffsets(c);
    const Params g = withGraspedObject(p, kMo);
    EXPECT_DOUBLE_EQ(g.ms(), p.ms() + kMo);
    for (int k = 0; k < 20; ++k) {
      const State s = randomState(p, rng);
      const Points before = points(p, s.q, s.qd), after = points(g, s.q, s.qd);
      EXPECT_LT((after.p_e - before.p_e).norm(), 1e-14) << caseName(c);
      EXPECT_LT((after.v_e - before.v_e).norm(), 1e-13) << caseName(c);
      // T and U of the composite body = the link's + the point mass's (z down: U = -m g z).
      EXPECT_NEAR(kineticEnergy(g, s.q, s.qd), kineticEnergy(p, s.q, s.qd) + 0.5 * kMo * before.v_e.squaredNorm(),
                  1e-12)
          << caseName(c);
      EXPECT_NEAR(potentialEnergy(g, s.q), potentialEnergy(p, s.q) - kMo * p.g * before.p_e.y(), 1e-12) << caseName(c);
      // Mass matrix: M + m_o J_E^T J_E, and the system CoM moves with the object.
      const Eigen::MatrixXd J = endEffectorJacobian(p, s.q);
      const Eigen::MatrixXd dM = decompose(g, s.q, s.qd).M - decompose(p, s.q, s.qd).M;
      EXPECT_LT((dM - kMo * J.transpose() * J).norm(), 1e-12) << caseName(c);
      EXPECT_LT((after.p_c * g.ms() - before.p_c * p.ms() - kMo * before.p_e).norm(), 1e-12) << caseName(c);
    }
  }
}

TEST(PvtolGrasp, EndEffectorJacobianGivesItsVelocity) {
  std::mt19937 rng(5);
  for (Case c : kAllCases) {
    const Params p = withOffsets(c);
    const State s = randomState(p, rng);
    EXPECT_LT((endEffectorJacobian(p, s.q) * s.qd - points(p, s.q, s.qd).v_e).norm(), 1e-13) << caseName(c);
  }
}

TEST(PvtolGrasp, PlantsForceTermIsJacobianTransposeTimesForce) {
  std::mt19937 rng(21);
  for (Case c : kAllCases) {
    const Params p = withOffsets(c);
    const State s = randomState(p, rng);
    const Eigen::Vector3d u(12.0, 0.3, -0.2);
    const Eigen::Vector2d F(3.0, -7.0);
    const Decomposition d = decompose(p, s.q, s.qd);
    const Eigen::VectorXd expected =
        d.M.ldlt().solve(d.G * u - d.c - d.g + d.fE + generalizedForceAtEndEffector(p, s.q, F));
    Eigen::VectorXd qdd(p.nq());
    forwardDynamicsWithEndEffectorForce(p, s.q.data(), s.qd.data(), u.data(), F, qdd.data());
    EXPECT_LT((qdd - expected).norm(), 1e-10 * (1.0 + expected.norm())) << caseName(c);
  }
}

/// Free flight (no inputs) over T with an optional force at P_E, RK4 at step h.
State fly(const Params& p, State s, double T, double h, const Eigen::Vector2d& F) {
  const auto f = [&](const State& x) {
    const Decomposition d = decompose(p, x.q, x.qd);
    const Eigen::VectorXd rhs = -d.c - d.g + d.fE + generalizedForceAtEndEffector(p, x.q, F);
    return State{x.qd, d.M.ldlt().solve(rhs)};
  };
  const auto add = [](const State& a, const State& b, double k) { return State{a.q + k * b.q, a.qd + k * b.qd}; };
  for (int i = 0; i < static_cast<int>(std::lround(T / h)); ++i) {
    const State k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)), k4 = f(add(s, k3, h));
    s.q += h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
    s.qd += h / 6 * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
  }
  return s;
}

// Grasp a resting object and hold the impact force for T_i = 0.01 s in free flight: the
// robot + object momentum ends at the robot's own momentum without a grasp plus gravity on
// the object, m_o g T_i (the force takes back exactly what the model switch gave the object).
TEST(PvtolGrasp, ImpactForceBalancesTheMomentumTheGraspGives) {
  std::mt19937 rng(9);
  const double T_i = 0.01, h = 1e-4;
  for (Case c : kAllCases) {
    const Params p = withOffsets(c);
    const Params g = withGraspedObject(p, kMo);
    State s0 = randomState(p, rng);
    const Eigen::Vector2d v_e = points(p, s0.q, s0.qd).v_e;
    ASSERT_GT(v_e.norm(), 0.1);
    const Eigen::Vector2d F = graspImpactForce(kMo, v_e, Eigen::Vector2d::Zero(), T_i);
    const State free = fly(p, s0, T_i, h, Eigen::Vector2d::Zero());
    const State grasped = fly(g, s0, T_i, h, F);
    const Eigen::Vector2d p_free = p.ms() * points(p, free.q, free.qd).v_c;
    const Eigen::Vector2d p_grasped = g.ms() * points(g, grasped.q, grasped.qd).v_c;
    EXPECT_LT((p_grasped - p_free - Eigen::Vector2d(0.0, kMo * p.g * T_i)).norm(), 1e-9) << caseName(c);
    // Without the force the model switch alone would have created m_o v_E.
    const State no_force = fly(g, s0, T_i, h, Eigen::Vector2d::Zero());
    EXPECT_NEAR((g.ms() * points(g, no_force.q, no_force.qd).v_c - p_free).norm(),
                (kMo * v_e + Eigen::Vector2d(0.0, kMo * p.g * T_i)).norm(), 1e-9)
        << caseName(c);
  }
}

TEST(PvtolGrasp, BadArgumentsAreRefused) {
  const Params p = nominalParams(Case::RC);
  EXPECT_THROW(withGraspedObject(p, -0.1), std::invalid_argument);
  EXPECT_THROW(graspImpactForce(0.5, Eigen::Vector2d(1, 0), Eigen::Vector2d::Zero(), 0.0), std::invalid_argument);
  EXPECT_EQ(withGraspedObject(p, 0.0).m2, p.m2);
}

}  // namespace
}  // namespace aerocosim::pvtol_arm
