#pragma once
/// @file
/// Exact time derivatives of a mechanical system along its own motion (Taylor-mode AD):
/// given q(0), qd(0) and the inputs as jets u(s), the configuration's Taylor coefficients
/// up to order K follow from K-1 evaluations of qdd = f(q, qd, u) on jets. This is how the
/// DFL laws get y^(r) = h + Gbar ubar exactly, with no numerical differentiation (Remark 3).

#include <utility>

#include "models/math/jet.h"

namespace aerocosim {

namespace detail {

/// Pass k of expandConfiguration on jets cut at order k: all it needs (see Jet::truncated).
template <int k, int K, int MaxN, typename Accel>
void expansionPasses(int n, int first_pass, Accel& accel, Jet<K> (&q)[MaxN]) {
  if constexpr (k <= K - 2) {
    if (k < first_pass) return expansionPasses<k + 1, K>(n, first_pass, accel, q);
    Jet<k> qk[MaxN], qdk[MaxN], qddk[MaxN];
    for (int i = 0; i < n; ++i) {
      qk[i] = q[i].template truncated<k>();
      qdk[i] = q[i].timeDerivative().template truncated<k>();
    }
    accel(qk, qdk, qddk);
    for (int i = 0; i < n; ++i) q[i].c[k + 2] = qddk[i].c[k] / ((k + 1.0) * (k + 2.0));
    expansionPasses<k + 1, K>(n, first_pass, accel, q);
  }
}

}  // namespace detail

/// accel(q, qd, qdd) evaluates the accelerations on jets of any order (a generic functor; the
/// inputs it captures it cuts to its arguments' order, Jet::truncated). On return q[i] holds
/// the Taylor coefficients of q_i up to order K.
///
/// At pass k, q is exact to order k+1 and qd to order k, so qdd is exact to order k, which
/// gives q's coefficient k+2. Pass k runs on jets of order k: the coefficients above it are
/// not known yet and cannot reach order k, so this is expandConfigurationAtFullOrder bit for
/// bit at about a quarter of the arithmetic (a product of jets of order k costs
/// (k+1)(k+2)/2 multiplications).
///
/// Pass k reads q's coefficients up to k+1 only, so an expansion can resume another one:
/// with first_pass p > 0, q must hold an expansion (of the same q0, qd0) whose inputs agree
/// with accel's up to order p-1; passes p.. then give what a fresh expansion would, bit for
/// bit. The DFL laws' Gbar columns (a unit new input enters a chain's input at the order of
/// its integrators) resume the drift's expansion that way.
template <int K, int MaxN, typename Accel>
void expandConfiguration(int n, const double* q0, const double* qd0, Accel&& accel, Jet<K> (&q)[MaxN],
                         int first_pass = 0) {
  static_assert(K >= 2, "needs at least the acceleration");
  if (first_pass == 0)
    for (int i = 0; i < n; ++i) q[i] = Jet<K>::variable(q0[i], qd0[i]);
  detail::expansionPasses<0, K>(n, first_pass, accel, q);
}

/// The same with every pass at order K: the implementation before the fast paths, kept as the
/// oracle of the tests (tests/controller/pvtol_arm/test_dfl_law.cpp).
template <int K, int MaxN, typename Accel>
void expandConfigurationAtFullOrder(int n, const double* q0, const double* qd0, Accel&& accel, Jet<K> (&q)[MaxN]) {
  static_assert(K >= 2, "needs at least the acceleration");
  for (int i = 0; i < n; ++i) {
    q[i] = Jet<K>::variable(q0[i], qd0[i]);
  }
  Jet<K> qd[MaxN], qdd[MaxN];
  for (int k = 0; k <= K - 2; ++k) {
    for (int i = 0; i < n; ++i) qd[i] = q[i].timeDerivative();
    accel(q, qd, qdd);
    for (int i = 0; i < n; ++i) q[i].c[k + 2] = qdd[i].c[k] / ((k + 1.0) * (k + 2.0));
  }
}

}  // namespace aerocosim
