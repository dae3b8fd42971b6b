// What this file proves about the planar quadrotor's flatness-based law: the h and G it takes
// from the model on jets are the hand derivation's, and both are what finite differences of the
// simulated extended dynamics (plant + the thrust's double integrator) give; the flatness map
// inverts the dynamics (along a reference, the model's flat-output derivatives at the flat state
// are the reference's, y^(4) included under the map's new input); the law's prediction is the
// simulated motion; and in closed loop on the model the tracking error obeys the designed linear
// error dynamics.
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "controller/planar_quadrotor/dfl_law.h"
#include "controller/planar_quadrotor/flatness_map.h"
#include "models/planar_quadrotor/dynamics.h"

namespace aerocosim::planar_quadrotor {
namespace {

/// The extended system's state [x z theta x' z' theta' u_t u_t'] and its rate under ubar.
using Ext = Eigen::Matrix<double, 8, 1>;

Ext pack(const ExtendedState& x) {
  Ext e;
  e << x.q, x.v, x.ut, x.ut_dot;
  return e;
}
ExtendedState unpack(const Ext& e) {
  ExtendedState x;
  x.q = e.head<3>();
  x.v = e.segment<3>(3);
  x.ut = e[6];
  x.ut_dot = e[7];
  return x;
}

Ext extendedRate(const Params& p, const Ext& x, const Eigen::Vector2d& ubar) {
  Ext d;
  d.head<3>() = x.segment<3>(3);
  const double u[2] = {x[6], ubar[1]};
  accelerations(p, x.data(), u, d.data() + 3);
  d[6] = x[7];
  d[7] = ubar[0];
  return d;
}

/// Classical RK4 over s (negative s integrates backwards) in n steps.
Ext simulate(const Params& p, Ext x, const Eigen::Vector2d& ubar, double s, int n) {
  const double h = s / n;
  for (int k = 0; k < n; ++k) {
    const Ext k1 = extendedRate(p, x, ubar);
    const Ext k2 = extendedRate(p, x + h / 2 * k1, ubar);
    const Ext k3 = extendedRate(p, x + h / 2 * k2, ubar);
    const Ext k4 = extendedRate(p, x + h * k3, ubar);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

/// Random extended states with u_t > 0, moderate rates.
std::vector<ExtendedState> randomStates(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<ExtendedState> v;
  for (int i = 0; i < count; ++i) {
    ExtendedState x;
    x.q << U(rng), -1.0 + U(rng), 0.8 * U(rng);
    x.v << U(rng), U(rng), 2.0 * U(rng);
    x.ut = 9.81 + 4.0 * U(rng);
    x.ut_dot = 10.0 * U(rng);
    v.push_back(x);
  }
  return v;
}

DflLaw law(const Params& p, double pole = 5.0, bool integral = true) {
  return DflLaw(p, ChannelGains{pole, integral}, ChannelGains{pole, integral});
}

TEST(PlanarQuadrotorLaw, JetLinearizationIsTheHandDerivation) {
  const Params p;
  const DflLaw dut = law(p);
  for (const ExtendedState& x : randomStates(50, 1)) {
    const Linearization jet = dut.linearize(x), hand = DflLaw::linearizeClosedForm(p, x);
    for (int j = 0; j < 4; ++j) EXPECT_LT((jet.y[j] - hand.y[j]).norm(), 1e-12) << "y^(" << j << ")";
    EXPECT_LT((jet.h - hand.h).norm(), 1e-11 * (1.0 + hand.h.norm()));
    EXPECT_LT((jet.G - hand.G).norm(), 1e-13 * (1.0 + hand.G.norm()));
    EXPECT_NEAR(jet.G.determinant(), -x.ut / (p.m * p.m * p.J), 1e-10 * x.ut / (p.m * p.m * p.J));
  }
}

TEST(PlanarQuadrotorLaw, HAndGAreWhatTheSimulatedExtendedDynamicsGive) {
  const Params p;
  const DflLaw dut = law(p);
  // y^(4) by the central difference (y(2d) - 4y(d) + 6y(0) - 4y(-d) + y(-2d)) / d^4 of the
  // simulated outputs: truncation d^2/6 y^(6) (about 1e-4 here), round-off eps |y| / d^4 (1e-8).
  const double d = 0.01;
  for (const ExtendedState& x : randomStates(10, 2)) {
    const Linearization lin = dut.linearize(x);
    auto fourth = [&](const Eigen::Vector2d& ubar) {
      Eigen::Vector2d acc = 6.0 * x.q.head<2>();
      const double w[4] = {1.0, -4.0, -4.0, 1.0}, s[4] = {2 * d, d, -d, -2 * d};
      for (int i = 0; i < 4; ++i) acc += w[i] * simulate(p, pack(x), ubar, s[i], 200).head<2>();
      return Eigen::Vector2d(acc / std::pow(d, 4));
    };
    const Eigen::Vector2d h = fourth(Eigen::Vector2d::Zero());
    EXPECT_LT((h - lin.h).norm(), 2e-3 * (1.0 + lin.h.norm())) << h.transpose() << " vs " << lin.h.transpose();
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector2d Gc = fourth(Eigen::Vector2d::Unit(c)) - h;
      EXPECT_LT((Gc - lin.G.col(c)).norm(), 2e-3 * (1.0 + lin.G.col(c).norm())) << "column " << c;
    }
  }
}

TEST(PlanarQuadrotorLaw, FlatnessMapInvertsTheDynamicsAlongAReference) {
  const Params p;
  const DflLaw dut = law(p);
  const Reference ref(Eigen::Vector2d(0.0, -1.0), {{0, 1.0, 4.0, 1.0}, {1, 1.5, 4.5, -0.5}});
  int inside_moves = 0;
  for (double t = 0.5; t < 5.0; t += 0.137) {
    const FlatState fs = flatnessMap(p, ref.jets(t));
    const FlatReference r = ref.at(t);
    const Linearization lin = dut.linearize(fs.x);
    for (int j = 0; j < 4; ++j) EXPECT_LT((lin.y[j] - r.d[j]).norm(), 1e-11) << "t " << t << ", y^(" << j << ")";
    EXPECT_LT((lin.h + lin.G * fs.ubar - r.d[4]).norm(), 1e-10) << "t " << t << ", y^(4)";
    EXPECT_DOUBLE_EQ(fs.u[1], fs.ubar[1]);  // u_r is a new input as it is
    inside_moves += r.d[4].norm() > 0.01;
  }
  EXPECT_GT(inside_moves, 20);  // the times above sample the moves, not only rest
}

TEST(PlanarQuadrotorLaw, PredictionIsTheSimulatedMotion) {
  const Params p;
  const DflLaw dut = law(p);
  const Eigen::Vector2d ubar(30.0, 0.4);
  for (const ExtendedState& x : randomStates(10, 3)) {
    for (double s : {-0.003, 0.001, 0.003}) {
      const Ext predicted = pack(dut.predict(x, ubar, s));
      const Ext simulated = simulate(p, pack(x), ubar, s, 50);
      // The expansion of order 4 leaves s^5 / 120 q^(5) on q and s^4 / 24 q^(5) on q' (|q^(5)| up
      // to about 1e3 at these rates and new inputs): a few 1e-9 over 3 ms.
      EXPECT_LT((predicted - simulated).norm(), 1e-8) << "s " << s;
    }
  }
}

TEST(PlanarQuadrotorLaw, ClosedLoopOnTheModelFollowsTheDesignedErrorDynamics) {
  // The law applied continuously to its own model (evaluated at every RK4 stage) makes
  // (D + p)^5 int(e) = 0 (every root at -p): from rest at an offset, e(0) = e0 and e', e'', e'''
  // zero, each output's error is e0 (1 + pt + (pt)^2/2 + (pt)^3/6 - (pt)^4/6) exp(-pt).
  const Params p;
  const double pole = 4.0;
  const DflLaw dut = law(p, pole, true);
  const Eigen::Vector2d target(0.0, -1.0), offset(0.05, -0.03);
  const Reference ref(target, {});
  ExtendedState x0 = dut.hover(target + offset);
  // State: the extended state and the error integral.
  using Loop = Eigen::Matrix<double, 10, 1>;
  auto rate = [&](const Loop& z) {
    const ExtendedState x = unpack(z.head<8>());
    const FlatReference r = ref.at(0.0);
    const DflLaw::Result res = dut.compute(x, r, z.tail<2>());
    Loop d;
    d.head<8>() = extendedRate(p, z.head<8>(), res.ubar);
    d.tail<2>() = r.d[0] - x.q.head<2>();
    return d;
  };
  Loop z;
  z << pack(x0), 0.0, 0.0;
  const double h = 1e-3;
  double worst = 0.0;
  for (int k = 1; k <= 6000; ++k) {
    const Loop k1 = rate(z), k2 = rate(z + h / 2 * k1), k3 = rate(z + h / 2 * k2), k4 = rate(z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double pt = pole * k * h;
    const double shape = (1 + pt + pt * pt / 2 + pt * pt * pt / 6 - pt * pt * pt * pt / 6) * std::exp(-pt);
    const Eigen::Vector2d e = target - z.head<2>();
    worst = std::max(worst, (e - (-offset) * shape).norm());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT((target - z.head<2>()).norm(), 1e-3 * offset.norm());  // and it converged
}

}  // namespace
}  // namespace aerocosim::planar_quadrotor
