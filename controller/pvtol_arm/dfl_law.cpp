#include "controller/pvtol_arm/dfl_law.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include <Eigen/LU>

#include "controller/common/taylor_expansion.h"
#include "models/pvtol_arm/dynamics.h"
#include "models/pvtol_arm/model.h"

namespace aerocosim::pvtol_arm {
namespace {

/// The jet of an input with m integrators: sum_i u^(i) s^i / i! + ubar s^m / m!.
template <int K>
Jet<K> integratorChain(const std::array<double, 4>& derivs, int m, double ubar) {
  Jet<K> j;
  double fact = 1.0;
  for (int i = 0; i < m && i <= K; ++i) {
    if (i > 0) fact *= i;
    j.c[i] = derivs[i] / fact;
  }
  if (m <= K) j.c[m] = ubar / (fact * std::max(m, 1));
  return j;
}

/// s^e: std::pow but for e = 0 and 1, where its result is exactly 1 and s anyway.
double power(double s, int e) { return e == 0 ? 1.0 : e == 1 ? s : std::pow(s, e); }

double factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

}  // namespace

DflLaw::DflLaw(Case model_case, const Params& nominal, const std::array<ChannelGains, 3>& gains,
               const CompensatorParams& compensator)
    : structure_(dflStructure(model_case)), model_(nominal), compensator_(compensator) {
  model_.joint = isElastic(model_case) ? JointType::Elastic : JointType::Rigid;
  if (isCoinciding(model_case)) model_.d1.setZero();
  for (int i = 0; i < 3; ++i) loops_[i] = placePoles(gains[i], structure_.relative_degree[i]);
}

template <int K>
void DflLaw::outputJets(const DflState& x, const Eigen::Vector3d& ubar, Jet<K> (&y)[3], Jet<K> (&config)[6],
                        int first_pass) const {
  const int nq = model_.nq();
  const DflStructure& st = structure_;
  const int n = nq + (st.compensator ? 1 : 0);
  double q0[6], qd0[6];
  for (int i = 0; i < nq; ++i) {
    q0[i] = x.q[i];
    qd0[i] = x.qd[i];
  }
  if (st.compensator) {
    q0[nq] = x.theta_r;
    qd0[nq] = x.theta_r_dot;
  }
  // Inputs as functions of time along the extended dynamics.
  const Jet<K> ut = integratorChain<K>(x.u[0], st.integrators[0], ubar[0]);
  const Jet<K> tau = integratorChain<K>(x.u[2], st.integrators[2], ubar[2]);
  const Jet<K> ur_direct = integratorChain<K>(x.u[1], st.integrators[1], ubar[1]);
  const double kr = compensator_.kr, Jr = compensator_.Jr;
  // On jets of any order k <= K (taylor_expansion.h): the inputs cut to it.
  auto accel = [&](const auto* q, const auto* qd, auto* qdd) {
    using J = std::remove_const_t<std::remove_pointer_t<decltype(q)>>;
    constexpr int k = J::kOrder;
    J u[3] = {ut.template truncated<k>(), ur_direct.template truncated<k>(), tau.template truncated<k>()};
    if (st.compensator) u[1] = u[2] + kr * (q[nq] - q[2]);  // (54): u_r - tau = k_r (th_r - th1)
    pvtol_arm::forwardDynamics(model_, q, qd, u, qdd);
    if (st.compensator) qdd[nq] = (ubar[1] - kr * (q[nq] - q[2])) / Jr;  // ubar_2 = u_n
  };
  if (full_order_expansion_)
    expandConfigurationAtFullOrder<K>(n, q0, qd0, accel, config);
  else
    expandConfiguration<K>(n, q0, qd0, accel, config, first_pass);
  if (st.com_output) {
    // p_c = p_m + (m1 R1 (-d1) + m2 R12 d2) / m_s
    Jet<K> s1, c1, s12, c12;
    sincos(config[2], s1, c1);
    sincos(config[3], s12, c12);
    const auto a = pvtol_arm::rotate(s1, c1, Eigen::Vector2d(-model_.d1));
    const auto b = pvtol_arm::rotate(s12, c12, model_.d2);
    const double ms = model_.ms();
    y[0] = config[0] + (model_.m1 * a.x + model_.m2 * b.x) / ms;
    y[1] = config[1] + (model_.m1 * a.z + model_.m2 * b.z) / ms;
  } else {
    y[0] = config[0];
    y[1] = config[1];
  }
  y[2] = config[3];
}

template <int K>
DflLinearization DflLaw::linearizeImpl(const DflState& x) const {
  DflLinearization lin;
  Jet<K> y[3], config[6];
  outputJets<K>(x, Eigen::Vector3d::Zero(), y, config);
  for (int i = 0; i < 3; ++i) {
    const int r = structure_.relative_degree[i];
    for (int j = 0; j < r; ++j) lin.y[i][j] = y[i].derivative(j);
    lin.h[i] = y[i].derivative(r);
  }
  // y^(r) is affine in ubar: each column of Gbar is the response to a unit new input. A unit
  // ubar_c enters the expansion at pass m_c (the order of its input's integrator chain; u_r
  // and the compensator's u_n at once): the passes before it are the drift's, resumed.
  const Jet<K>(&drift)[6] = config;
  for (int c = 0; c < 3; ++c) {
    Jet<K> yc[3], config_c[6];
    int first_pass = 0;
    if (!full_order_expansion_ && !(c == 1 && structure_.compensator)) {
      first_pass = structure_.integrators[c];
      std::copy(std::begin(drift), std::end(drift), std::begin(config_c));
    }
    outputJets<K>(x, Eigen::Vector3d::Unit(c), yc, config_c, first_pass);
    for (int i = 0; i < 3; ++i) lin.Gbar(i, c) = yc[i].derivative(structure_.relative_degree[i]) - lin.h[i];
  }
  return lin;
}

template <int K>
void DflLaw::predictImpl(const DflState& x, const Eigen::Vector3d& ubar, const double* times, int count,
                         DflState* out) const {
  Jet<K> y[3], config[6];
  outputJets<K>(x, ubar, y, config);
  const int nq = model_.nq();
  for (int c = 0; c < count; ++c) {
    const double s = times[c];
    auto evaluate = [s](const Jet<K>& j, double& value, double& rate) {
      value = 0.0;
      rate = 0.0;
      for (int k = K; k >= 0; --k) value = value * s + j.c[k];
      for (int k = K; k >= 1; --k) rate = rate * s + k * j.c[k];
    };
    DflState& o = out[c];
    o = advanceIntegrators(x, ubar, s);
    for (int i = 0; i < nq; ++i) evaluate(config[i], o.q[i], o.qd[i]);
    if (structure_.compensator) evaluate(config[nq], o.theta_r, o.theta_r_dot);
  }
}

DflState DflLaw::advanceIntegrators(const DflState& x, const Eigen::Vector3d& ubar, double s) const {
  DflState out = x;
  // s^e and e! for every e the chains take, each computed once (per term, the same pow(s, 2)
  // was called again for each chain and row: the same values).
  int top = 0;
  for (int j = 0; j < 3; ++j) top = std::max(top, structure_.integrators[j]);
  if (top >= kMaxRelativeDegree) throw std::logic_error("DflLaw: an integrator chain longer than its relative degree");
  std::array<double, kMaxRelativeDegree> pw{}, fact{};
  for (int e = 0; e <= top; ++e) {
    pw[e] = power(s, e);
    fact[e] = factorial(e);
  }
  for (int j = 0; j < 3; ++j) {  // the integrator chains are polynomials in s
    const int m = structure_.integrators[j];
    for (int i = 0; i < m; ++i) {
      double v = 0.0;
      for (int l = i; l < m; ++l) v += x.u[j][l] * pw[l - i] / fact[l - i];
      v += ubar[j] * pw[m - i] / fact[m - i];
      out.u[j][i] = v;
    }
  }
  return out;
}

DflLinearization DflLaw::linearize(const DflState& x) const {
  return structure_.order() <= 4 ? linearizeImpl<4>(x) : linearizeImpl<6>(x);
}

void DflLaw::predict(const DflState& x, const Eigen::Vector3d& ubar, const double* times, int count,
                     DflState* out) const {
  if (structure_.order() <= 4)
    predictImpl<4>(x, ubar, times, count, out);
  else
    predictImpl<6>(x, ubar, times, count, out);
}

DflState DflLaw::predict(const DflState& x, const Eigen::Vector3d& ubar, double s) const {
  DflState out;
  predict(x, ubar, &s, 1, &out);
  return out;
}

DflLaw::Result DflLaw::compute(const DflState& x, const FlatOutputReference& ref,
                               const Eigen::Vector3d& integral_e) const {
  Result r;
  r.lin = linearize(x);
  for (int i = 0; i < 3; ++i) {
    const int order = structure_.relative_degree[i];
    std::array<double, kMaxRelativeDegree> e{};
    for (int j = 0; j < order; ++j) e[j] = ref.d[j][i] - r.lin.y[i][j];
    r.v[i] = outerLoop(loops_[i], ref.d[order][i], e, integral_e[i]);
  }
  r.ubar = r.lin.Gbar.partialPivLu().solve(r.v - r.lin.h);
  return r;
}

Eigen::Vector3d DflLaw::inputs(const DflState& x, const Eigen::Vector3d& ubar) const {
  Eigen::Vector3d u;
  for (int j = 0; j < 3; ++j) u[j] = structure_.integrators[j] > 0 ? x.u[j][0] : ubar[j];
  if (structure_.compensator) u[1] = u[2] + compensator_.kr * (x.theta_r - x.q[2]);
  return u;
}

DflState DflLaw::hover(const Eigen::Vector3d& y0) const {
  const pvtol_arm::Equilibrium eq = pvtol_arm::hoverEquilibrium(model_, y0, structure_.com_output);
  DflState x;
  for (int i = 0; i < model_.nq(); ++i) x.q[i] = eq.q[i];
  for (int j = 0; j < 3; ++j) x.u[j][0] = eq.u[j];
  if (structure_.compensator) x.theta_r = x.q[2] + (eq.u[1] - eq.u[2]) / compensator_.kr;
  return x;
}

double DflLaw::closedFormDeterminant(const DflState& x) const {
  const Params& p = model_;
  const double ms = p.ms(), ut = x.u[0][0];
  const double th2 = x.q[3] - x.q[2];
  // CoM-coordinate rotational inertia (8): m_a, m_b, m_ab(theta2).
  const double ma = p.m1 * (p.m2 + p.mm) / ms * p.d1.squaredNorm() + p.J1;
  const double mb = p.m2 * (p.m1 + p.mm) / ms * p.d2.squaredNorm() + p.J2 + p.Jm;
  const Eigen::Vector2d R2d2(std::cos(th2) * p.d2.x() + std::sin(th2) * p.d2.y(),
                             -std::sin(th2) * p.d2.x() + std::cos(th2) * p.d2.y());
  const double mab = p.m1 * p.m2 / ms * p.d1.dot(R2d2);
  switch (structure_.model_case) {
    case Case::RG:  // (17)
      return -ut / (ms * ms * (ma * mb - mab * mab));
    case Case::RC:  // (43)
      return -ut / (p.J1 * ms * ((p.J2 + p.Jm) * ms + p.m2 * (p.m1 + p.mm) * p.d2.squaredNorm()));
    case Case::EG:  // (68), |B| with B = [[m_a, m_ab], [m_ab, m_b - J_m]]
      return -ut * compensator_.kr * p.ke / (p.Jm * compensator_.Jr * ms * ms * (ma * (mb - p.Jm) - mab * mab));
    case Case::EC:  // (88)
      return -ut * p.ke / (p.J1 * p.Jm * ms * (p.J2 * ms + p.m2 * (p.m1 + p.mm) * p.d2.squaredNorm()));
  }
  return 0.0;
}

}  // namespace aerocosim::pvtol_arm
