#include "controller/planar_quadrotor/dfl_law.h"

#include <cmath>
#include <type_traits>

#include <Eigen/LU>

#include "controller/common/taylor_expansion.h"
#include "models/planar_quadrotor/dynamics.h"

namespace aerocosim::planar_quadrotor {
namespace {

constexpr int kOrder = 4;  // the outputs' relative degree: y^(4) is the highest derivative needed
using OrderJet = Jet<kOrder>;

/// The configuration's Taylor coefficients to order 4 along the extended dynamics with ubar
/// held: u_t(s) = u_t + u_t' s + ubar_0 s^2 / 2, u_r(s) = ubar_1.
void expand(const Params& p, const ExtendedState& x, const Eigen::Vector2d& ubar, OrderJet (&config)[kNq]) {
  OrderJet ut(x.ut);
  ut.c[1] = x.ut_dot;
  ut.c[2] = 0.5 * ubar[0];
  const OrderJet ur(ubar[1]);
  // On jets of any order k <= 4 (controller/taylor_expansion.h): the inputs cut to it.
  auto accel = [&](const auto* q, const auto* /*qd*/, auto* qdd) {
    using J = std::remove_const_t<std::remove_pointer_t<decltype(q)>>;
    constexpr int k = J::kOrder;
    const J u[kNu] = {ut.template truncated<k>(), ur.template truncated<k>()};
    accelerations(p, q, u, qdd);
  };
  expandConfiguration<kOrder>(kNq, x.q.data(), x.v.data(), accel, config);
}

}  // namespace

DflLaw::DflLaw(const Params& nominal, const ChannelGains& x, const ChannelGains& z) : model_(nominal) {
  loops_[0] = placePoles(x, kOrder);
  loops_[1] = placePoles(z, kOrder);
}

Linearization DflLaw::linearize(const ExtendedState& x) const {
  Linearization lin;
  OrderJet drift[kNq];
  expand(model_, x, Eigen::Vector2d::Zero(), drift);
  for (int j = 0; j < kOrder; ++j) lin.y[j] = Eigen::Vector2d(drift[0].derivative(j), drift[1].derivative(j));
  lin.h = Eigen::Vector2d(drift[0].derivative(kOrder), drift[1].derivative(kOrder));
  // y^(4) is affine in ubar: each column of G is the response to a unit new input.
  for (int c = 0; c < kNu; ++c) {
    OrderJet unit[kNq];
    expand(model_, x, Eigen::Vector2d::Unit(c), unit);
    lin.G.col(c) = Eigen::Vector2d(unit[0].derivative(kOrder), unit[1].derivative(kOrder)) - lin.h;
  }
  return lin;
}

Linearization DflLaw::linearizeClosedForm(const Params& p, const ExtendedState& x) {
  const double s = std::sin(x.q[2]), c = std::cos(x.q[2]), w = x.v[2];
  const double ut = x.ut, utd = x.ut_dot, m = p.m, J = p.J;
  Linearization lin;
  lin.y[0] = x.q.head<2>();
  lin.y[1] = x.v.head<2>();
  lin.y[2] = Eigen::Vector2d(-ut * s / m, -ut * c / m + p.g);
  lin.y[3] = Eigen::Vector2d(-(utd * s + ut * w * c) / m, -(utd * c - ut * w * s) / m);
  lin.h = Eigen::Vector2d(ut * w * w * s - 2.0 * utd * w * c, ut * w * w * c + 2.0 * utd * w * s) / m;
  lin.G << -s / m, -ut * c / (m * J), -c / m, ut * s / (m * J);
  return lin;
}

void DflLaw::predict(const ExtendedState& x, const Eigen::Vector2d& ubar, const double* times, int count,
                     ExtendedState* out) const {
  OrderJet config[kNq];
  expand(model_, x, ubar, config);
  for (int n = 0; n < count; ++n) {
    const double s = times[n];
    ExtendedState& o = out[n];
    o = advanceExtension(x, ubar, s);
    for (int i = 0; i < kNq; ++i) {  // Horner on the polynomial and on its derivative
      double value = 0.0, rate = 0.0;
      for (int k = kOrder; k >= 0; --k) value = value * s + config[i].c[k];
      for (int k = kOrder; k >= 1; --k) rate = rate * s + k * config[i].c[k];
      o.q[i] = value;
      o.v[i] = rate;
    }
  }
}

ExtendedState DflLaw::predict(const ExtendedState& x, const Eigen::Vector2d& ubar, double s) const {
  ExtendedState out;
  predict(x, ubar, &s, 1, &out);
  return out;
}

ExtendedState DflLaw::advanceExtension(const ExtendedState& x, const Eigen::Vector2d& ubar, double s) {
  ExtendedState out = x;
  out.ut = x.ut + x.ut_dot * s + 0.5 * ubar[0] * s * s;
  out.ut_dot = x.ut_dot + ubar[0] * s;
  return out;
}

DflLaw::Result DflLaw::compute(const ExtendedState& x, const FlatReference& ref,
                               const Eigen::Vector2d& integral_e) const {
  Result r;
  r.lin = linearize(x);
  for (int i = 0; i < 2; ++i) {
    std::array<double, kMaxRelativeDegree> e{};
    for (int j = 0; j < kOrder; ++j) e[j] = ref.d[j][i] - r.lin.y[j][i];
    r.v[i] = outerLoop(loops_[i], ref.d[kOrder][i], e, integral_e[i]);
  }
  r.ubar = r.lin.G.partialPivLu().solve(r.v - r.lin.h);
  return r;
}

ExtendedState DflLaw::hover(const Eigen::Vector2d& y0) const {
  ExtendedState x;
  x.q << y0[0], y0[1], 0.0;
  x.ut = model_.m * model_.g;
  return x;
}

}  // namespace aerocosim::planar_quadrotor
