#pragma once
/// @file
/// Exact time derivatives of a mechanical system along its own motion (Taylor-mode AD):
/// given q(0), qd(0) and the inputs as jets u(s), the configuration's Taylor coefficients
/// up to order K follow from K-1 evaluations of qdd = f(q, qd, u) on jets. This is how the
/// DFL laws get y^(r) = h + Gbar ubar exactly, with no numerical differentiation (Remark 3).

#include "models/math/jet.h"

namespace aerocosim {

/// accel(q, qd, qdd) evaluates the accelerations on jets (inputs captured by the functor).
/// On return q[i] holds the Taylor coefficients of q_i up to order K.
template <int K, int MaxN, typename Accel>
void expandConfiguration(int n, const double* q0, const double* qd0, Accel&& accel, Jet<K> (&q)[MaxN]) {
  static_assert(K >= 2, "needs at least the acceleration");
  for (int i = 0; i < n; ++i) {
    q[i] = Jet<K>::variable(q0[i], qd0[i]);
  }
  Jet<K> qd[MaxN], qdd[MaxN];
  // At pass k, q is exact to order k+1 and qd to order k, so qdd is exact to order k,
  // which gives q's coefficient k+2.
  for (int k = 0; k <= K - 2; ++k) {
    for (int i = 0; i < n; ++i) qd[i] = q[i].timeDerivative();
    accel(q, qd, qdd);
    for (int i = 0; i < n; ++i) q[i].c[k + 2] = qdd[i].c[k] / ((k + 1.0) * (k + 2.0));
  }
}

}  // namespace aerocosim
