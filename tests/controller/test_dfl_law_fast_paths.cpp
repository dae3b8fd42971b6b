// The DFL laws' fast paths against the implementation they replaced (issue 10): the Taylor
// expansion with each pass on jets cut at its own order gives the same linearization
// (y, h, Gbar), the same prediction and the same command as every pass at full order, to the
// bit, on random extended states of the four cases and at hover (exact zeros).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "controller/dfl_law.h"
#include "controller/taylor_expansion.h"
#include "models/pvtol_arm/pvtol_arm_dynamics.h"

namespace aerocosim {
namespace {

const std::array<ChannelGains, 3> kGains{ChannelGains{3.0, true}, ChannelGains{3.0, true}, ChannelGains{6.0, true}};

template <typename T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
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

void expectSameState(const DflState& a, const DflState& b, const std::string& what) {
  EXPECT_TRUE(sameBits(a.q, b.q) && sameBits(a.qd, b.qd) && sameBits(a.u, b.u)) << what;
  EXPECT_TRUE(sameBits(a.theta_r, b.theta_r) && sameBits(a.theta_r_dot, b.theta_r_dot)) << what;
}

TEST(TaylorExpansion, PassesAtTheirOwnOrderAreFullOrderToTheBit) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (PvtolCase c : {PvtolCase::RC, PvtolCase::EG}) {
    PvtolArmParams p = nominalParams(c);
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
        pvtol::forwardDynamics(p, q, qd, uk, qdd);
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
  for (PvtolCase c : {PvtolCase::RC, PvtolCase::EC, PvtolCase::RG, PvtolCase::EG}) {
    PvtolArmParams p = nominalParams(c);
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
}  // namespace aerocosim
