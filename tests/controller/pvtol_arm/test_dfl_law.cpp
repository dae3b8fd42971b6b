// The DFL laws of the four cases against an independent simulation of their extended
// dynamics: y^(r) = h + Gbar ubar (finite differences of the simulated motion), the
// closed-form determinants (17), (43), (68), (88), and the state prediction; and the fast
// fast paths against the implementation they replaced.
#include <cstring>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "controller/common/taylor_expansion.h"
#include "controller/pvtol_arm/dfl_law.h"
#include "models/pvtol_arm/dynamics.h"
#include "models/pvtol_arm/model.h"

namespace aerocosim::pvtol_arm {
namespace {

const std::array<ChannelGains, 3> kGains{ChannelGains{3.0, true}, ChannelGains{3.0, true}, ChannelGains{6.0, true}};
constexpr Case kAllCases[] = {Case::RC, Case::EC, Case::RG, Case::EG};

Params modelOf(Case c) {
  Params p = nominalParams(c);
  if (!isCoinciding(c)) p.d1 = Eigen::Vector2d(0.05, -0.03);
  return p;
}

DflState randomState(const DflLaw& law, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  DflState x;
  const int n = law.model().nq();
  for (int i = 0; i < n; ++i) {
    x.q[i] = 0.5 * U(rng);
    x.qd[i] = U(rng);
  }
  if (n == 5) x.q[4] = x.q[3] + 0.05 * U(rng);
  x.u[0] = {12.0 + 3.0 * U(rng), 5.0 * U(rng), 20.0 * U(rng), 50.0 * U(rng)};
  x.u[2] = {0.6 + 0.3 * U(rng), 2.0 * U(rng), 0.0, 0.0};
  x.theta_r = x.q[2] + 0.1 * U(rng);
  x.theta_r_dot = U(rng);
  return x;
}

/// An independent simulation of the extended dynamics with ubar held: RK4 at a small step.
/// State vector: q, qd, the u_t chain, the tau chain (, theta_r, theta_r' with the compensator).
class ExtendedSimulation {
 public:
  ExtendedSimulation(const DflLaw& law, const Eigen::Vector3d& ubar) : law_(law), ubar_(ubar) {}

  Eigen::VectorXd pack(const DflState& x) const {
    const int n = law_.model().nq();
    const auto& st = law_.structure();
    Eigen::VectorXd z(2 * n + st.integrators[0] + st.integrators[2] + (st.compensator ? 2 : 0));
    int k = 0;
    for (int i = 0; i < n; ++i) z[k++] = x.q[i];
    for (int i = 0; i < n; ++i) z[k++] = x.qd[i];
    for (int i = 0; i < st.integrators[0]; ++i) z[k++] = x.u[0][i];
    for (int i = 0; i < st.integrators[2]; ++i) z[k++] = x.u[2][i];
    if (st.compensator) {
      z[k++] = x.theta_r;
      z[k++] = x.theta_r_dot;
    }
    return z;
  }
  Eigen::Vector3d inputs(const Eigen::VectorXd& z) const {
    const int n = law_.model().nq();
    const auto& st = law_.structure();
    const int m0 = st.integrators[0], m2 = st.integrators[2];
    const double ut = m0 > 0 ? z[2 * n] : ubar_[0];
    const double tau = m2 > 0 ? z[2 * n + m0] : ubar_[2];
    const double ur = st.compensator ? tau + law_.compensator().kr * (z[z.size() - 2] - z[2]) : ubar_[1];
    return Eigen::Vector3d(ut, ur, tau);
  }
  Eigen::VectorXd derivative(const Eigen::VectorXd& z) const {
    const int n = law_.model().nq();
    const auto& st = law_.structure();
    Eigen::VectorXd dz = Eigen::VectorXd::Zero(z.size());
    dz.head(n) = z.segment(n, n);
    dz.segment(n, n) = pvtol_arm::accelerations(law_.model(), z.head(n), z.segment(n, n), inputs(z));
    int k = 2 * n;
    for (int j : {0, 2}) {
      const int m = st.integrators[j];
      for (int i = 0; i < m; ++i, ++k) dz[k] = i + 1 < m ? z[k + 1] : ubar_[j];
    }
    if (st.compensator) {
      const CompensatorParams& cp = law_.compensator();
      dz[k] = z[k + 1];
      dz[k + 1] = (ubar_[1] - cp.kr * (z[k] - z[2])) / cp.Jr;
    }
    return dz;
  }
  Eigen::VectorXd integrate(Eigen::VectorXd z, double T) const {
    const int steps = 400;
    const double h = T / steps;
    for (int i = 0; i < steps; ++i) {
      const auto k1 = derivative(z), k2 = derivative(z + 0.5 * h * k1), k3 = derivative(z + 0.5 * h * k2),
                 k4 = derivative(z + h * k3);
      z += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return z;
  }
  /// y'' at a state vector, from the model (p_c'' from the CoM kinematics for the generic laws).
  Eigen::Vector3d outputAcceleration(const Eigen::VectorXd& z) const {
    const int n = law_.model().nq();
    const Eigen::VectorXd q = z.head(n), qd = z.segment(n, n);
    const Eigen::VectorXd qdd = pvtol_arm::accelerations(law_.model(), q, qd, inputs(z));
    Eigen::Vector2d p = qdd.head<2>();
    if (law_.structure().com_output) p = pvtol_arm::comAcceleration(law_.model(), q, qd, qdd);
    return Eigen::Vector3d(p.x(), p.y(), qdd[3]);
  }

 private:
  const DflLaw& law_;
  Eigen::Vector3d ubar_;
};

TEST(DflLaw, DecouplingDeterminantsMatchTheClosedForms) {
  std::mt19937 rng(11);
  for (Case c : kAllCases) {
    const DflLaw dut(c, modelOf(c), kGains);
    for (int trial = 0; trial < 20; ++trial) {
      const DflState x = randomState(dut, rng);
      const double det = dut.linearize(x).Gbar.determinant();
      const double expected = dut.closedFormDeterminant(x);
      EXPECT_NEAR(det, expected, 1e-8 * std::fabs(expected)) << caseName(c);
    }
  }
}

TEST(DflLaw, HighestOutputDerivativesMatchFiniteDifferencesOfTheSimulatedMotion) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (Case c : kAllCases) {
    const DflLaw dut(c, modelOf(c), kGains);
    for (int trial = 0; trial < 4; ++trial) {
      const DflState x = randomState(dut, rng);
      const Eigen::Vector3d ubar(20.0 * U(rng), 0.5 * U(rng), 0.5 * U(rng));
      const DflLinearization lin = dut.linearize(x);
      const Eigen::Vector3d predicted = lin.h + lin.Gbar * ubar;
      const ExtendedSimulation sim(dut, ubar);
      const Eigen::VectorXd z0 = sim.pack(x);
      // y'' along the simulated motion at t = k T, and its central differences.
      auto ydd = [&](int k, double T) { return sim.outputAcceleration(k == 0 ? z0 : sim.integrate(z0, k * T)); };
      const Eigen::Vector3d f0 = ydd(0, 0.0);
      for (int i = 0; i < 3; ++i) {
        const int r = dut.structure().relative_degree[i];
        if (r > 2) {
          EXPECT_NEAR(lin.y[i][2], f0[i], 1e-9 * (1 + std::fabs(f0[i]))) << caseName(c);
        }
        double fd = f0[i];
        if (r == 4) {
          const double T = 1e-3;
          fd = (ydd(1, T)[i] - 2 * f0[i] + ydd(-1, T)[i]) / (T * T);
        } else if (r == 6) {
          const double T = 2e-3;
          fd = (ydd(2, T)[i] - 4 * ydd(1, T)[i] + 6 * f0[i] - 4 * ydd(-1, T)[i] + ydd(-2, T)[i]) / std::pow(T, 4);
        }
        EXPECT_NEAR(predicted[i], fd, 2e-3 * (1.0 + std::fabs(fd)))
            << caseName(c) << " output " << i << " (relative degree " << r << ")";
      }
    }
  }
}

TEST(DflLaw, PredictionFollowsTheSimulatedMotion) {
  std::mt19937 rng(13);
  for (Case c : kAllCases) {
    const DflLaw dut(c, modelOf(c), kGains);
    const DflState x = randomState(dut, rng);
    const Eigen::Vector3d ubar(5.0, 0.1, 0.2);
    const ExtendedSimulation sim(dut, ubar);
    const double s = 3e-3;
    const Eigen::VectorXd expected = sim.integrate(sim.pack(x), s);
    const Eigen::VectorXd predicted = sim.pack(dut.predict(x, ubar, s));
    // 4th- (6th- for EG) order Taylor over 3 ms: the truncation is far below what matters.
    EXPECT_LT((predicted - expected).lpNorm<Eigen::Infinity>(), 1e-6) << caseName(c);
  }
}

TEST(DflLaw, HoverIsAnEquilibriumOfTheExtendedDynamics) {
  for (Case c : kAllCases) {
    const DflLaw dut(c, modelOf(c), kGains);
    const DflState x = dut.hover(Eigen::Vector3d(0.2, -1.0, 0.3));
    const DflLinearization lin = dut.linearize(x);
    EXPECT_NEAR(lin.y[0][0], 0.2, 1e-12) << caseName(c);
    EXPECT_NEAR(lin.y[1][0], -1.0, 1e-12) << caseName(c);
    EXPECT_NEAR(lin.y[2][0], 0.3, 1e-12) << caseName(c);
    for (int i = 0; i < 3; ++i)
      for (int j = 1; j < dut.structure().relative_degree[i]; ++j) EXPECT_NEAR(lin.y[i][j], 0.0, 1e-9) << caseName(c);
    // The new input that keeps y^(r) = 0 is the hover input: no thrust acceleration, and
    // the physical inputs of the equilibrium.
    const Eigen::Vector3d ubar = lin.Gbar.partialPivLu().solve(-lin.h);
    EXPECT_NEAR(ubar[0], 0.0, 1e-9) << caseName(c);
    const Eigen::Vector3d u = dut.inputs(x, ubar);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(u[j], x.u[j][0], 1e-9) << caseName(c) << " input " << j;
  }
}

TEST(DflLaw, PolePlacementGivesTheBinomialGains) {
  const ChannelLoop rc = placePoles(ChannelGains{2.0, true}, 4);
  EXPECT_DOUBLE_EQ(rc.K[0], 5 * 16.0);
  EXPECT_DOUBLE_EQ(rc.K[1], 10 * 8.0);
  EXPECT_DOUBLE_EQ(rc.K[2], 10 * 4.0);
  EXPECT_DOUBLE_EQ(rc.K[3], 5 * 2.0);
  EXPECT_DOUBLE_EQ(rc.Ki, 32.0);
  const ChannelLoop rg = placePoles(ChannelGains{3.0, false}, 2);
  EXPECT_DOUBLE_EQ(rg.K[0], 9.0);
  EXPECT_DOUBLE_EQ(rg.K[1], 6.0);
  EXPECT_DOUBLE_EQ(rg.Ki, 0.0);
}

// The fast paths against the implementation they replaced: the Taylor expansion
// with each pass on jets cut at its own order, and Gbar's columns resuming the drift's
// expansion, give the same linearization (y, h, Gbar), command and predictions as every pass
// at full order, to the bit, on random extended states of the four cases and at hover.
template <typename T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

void expectSameState(const DflState& a, const DflState& b, const std::string& what) {
  EXPECT_TRUE(sameBits(a.q, b.q) && sameBits(a.qd, b.qd) && sameBits(a.u, b.u)) << what;
  EXPECT_TRUE(sameBits(a.theta_r, b.theta_r) && sameBits(a.theta_r_dot, b.theta_r_dot)) << what;
}

TEST(TaylorExpansion, PassesAtTheirOwnOrderAreFullOrderToTheBit) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (Case c : {Case::RC, Case::EG}) {
    Params p = nominalParams(c);
    if (!isCoinciding(c)) p.d1 = Eigen::Vector2d(0.05, -0.03);
    const int n = p.nq();
    for (int trial = 0; trial < 20; ++trial) {
      double q0[5], qd0[5];
      for (int i = 0; i < n; ++i) {
        q0[i] = U(rng);
        qd0[i] = 2.0 * U(rng);
      }
      Jet<6> u[3] = {Jet<6>::variable(12.0 + U(rng), U(rng)), Jet<6>(U(rng)), Jet<6>::variable(U(rng), U(rng))};
      auto accel = [&](const auto* q, const auto* qd, auto* qdd) {
        using J = std::remove_const_t<std::remove_pointer_t<decltype(q)>>;
        constexpr int k = J::kOrder;
        const J uk[3] = {u[0].template truncated<k>(), u[1].template truncated<k>(), u[2].template truncated<k>()};
        pvtol_arm::forwardDynamics(p, q, qd, uk, qdd);
      };
      Jet<6> fast[5], reference[5];
      expandConfiguration<6>(n, q0, qd0, accel, fast);
      expandConfigurationAtFullOrder<6>(n, q0, qd0, accel, reference);
      for (int i = 0; i < n; ++i) EXPECT_TRUE(sameBits(fast[i].c, reference[i].c)) << caseName(c) << " q" << i;
      EXPECT_NE(fast[0].c[6], 0.0);  // the expansion reached its last order
    }
  }
}

TEST(DflLaw, FastPathsGiveTheReferenceLawToTheBit) {
  std::mt19937 rng(11);
  for (Case c : {Case::RC, Case::EC, Case::RG, Case::EG}) {
    Params p = nominalParams(c);
    if (!isCoinciding(c)) p.d1 = Eigen::Vector2d(0.05, -0.03);
    const DflLaw dut(c, p, kGains);
    DflLaw reference(c, p, kGains);
    reference.useFullOrderExpansion(true);
    std::vector<DflState> states{dut.hover(Eigen::Vector3d(0.0, -1.0, 0.0)), dut.hover(Eigen::Vector3d(0.3, 0.2, 0.5))};
    for (int i = 0; i < 30; ++i) states.push_back(randomState(dut, rng));
    FlatOutputReference ref;
    for (auto& d : ref.d) d = {0.1, -0.2, 0.05};
    const Eigen::Vector3d integral(0.01, -0.02, 0.003);
    for (std::size_t s = 0; s < states.size(); ++s) {
      const std::string what = caseName(c) + " state " + std::to_string(s);
      const DflState& x = states[s];
      const DflLinearization a = dut.linearize(x), b = reference.linearize(x);
      EXPECT_TRUE(sameBits(a.y, b.y)) << what;
      EXPECT_TRUE(sameBits(a.h, b.h)) << what;
      EXPECT_TRUE(sameBits(a.Gbar, b.Gbar)) << what;
      const DflLaw::Result ra = dut.compute(x, ref, integral), rb = reference.compute(x, ref, integral);
      EXPECT_TRUE(sameBits(ra.ubar, rb.ubar)) << what;
      const double times[3] = {-0.003, 0.001, 0.002};
      DflState pa[3], pb[3];
      dut.predict(x, ra.ubar, times, 3, pa);
      reference.predict(x, ra.ubar, times, 3, pb);
      for (int k = 0; k < 3; ++k) expectSameState(pa[k], pb[k], what + " t " + std::to_string(times[k]));
    }
  }
}

}  // namespace
}  // namespace aerocosim::pvtol_arm
