#pragma once
/// @file
/// Method (b): the modified articulated-body algorithm of the omni MAV paper, Sec. IV-C, (22)-(26).
/// Per pendulum j = 2, 3, 4 (two 1-DoF joints in series, the intermediate link massless):
///   M_j2^A = M_Bj,  psi_j2 = (S_j2^T M_j2^A S_j2)^-1,  W_j2^A = -ad_{V_j}^T M_Bj V_j - W_app,Bj - W_grav,Bj
///   qdd'_j2 = psi_j2 (tau_j2 - S_j2^T (M_j2^A Sdot_j2 qd_j2 + W_j2^A))                  (23)
///   M_j1^A = M_j2^A - M_j2^A S_j2 psi_j2 S_j2^T M_j2^A
///   W_j1^A = M_j2^A (S_j2 qdd'_j2 + Sdot_j2 qd_j2) + W_j2^A                            (22)
///   qdd'_j1 = psi_j1 (tau_j1 - S_j1^T (M_j1^A Sdot_j1 qd_j1 + W_j1^A))
/// then the base (24)-(25): M_1^A Vdot_1 + W_1^A = 0, and back (26):
///   qdd_j1 = qdd'_j1 - psi_j1 S_j1^T M_j1^A Vdot_1
///   Vdot_j1 = Vdot_1 + S_j1 qdd_j1 + Sdot_j1 qd_j1
///   qdd_j2 = qdd'_j2 - psi_j2 S_j2^T M_j2^A Vdot_j1.
/// Differences with the printed text (errata: docs/errata.md):
///  - (26), third line: the parent acceleration of joint j2 is the intermediate link's
///    Vdot_j1 (just computed on the line before), not Vdot_1.
///  - (24): W_1^A must also subtract W_app,B5 (propeller 5's thrust and drag, carried by B5
///    to the base), unless W_app,B1 is read as including it; and -ad^T(M_B1 + M_B5) V_1 is
///    right because B5 is a point mass at its joint (it moves with the base's velocity field).
///  - Sdot_j1 = ad_{V_1} S_j1 and Sdot_j2 = ad_{V_1 + S_j1 qd_j1} S_j2 (see models/omni_mav/eom.h).
/// tau_ji = -b_f qd_ji (and PJD2's spring on q_j1), the paper's tau_f,ji.

#include "models/omni_mav/kinematics.h"

namespace aerocosim::omni_mav {

/// The accelerations from terms already computed for (s, u.f) (a caller that needs the terms
/// too, e.g. for the input powers, computes them once).
template <typename T>
AccelT<T> accelerationsAbaFromTerms(const Terms<T>& t, const StateT<T>& s) {
  Mat6<T> MA = t.M1;
  Vec6<T> WA = -adTransposeTimes<T>(t.V1, Vec6<T>(t.M1 * t.V1)) - t.W1_app - t.W1_grav;
  Mat6<T> MA1[3], MA2[3];
  T psi1[3], psi2[3], qdd1p[3], qdd2p[3];
  for (int l = 0; l < 3; ++l) {
    const LinkTerms<T>& L = t.link[l];
    MA2[l] = L.M;
    const Vec6<T> WA2 = -adTransposeTimes<T>(L.V, Vec6<T>(L.M * L.V)) - L.W_app - L.W_grav;
    const Vec6<T> MS2 = MA2[l] * L.S2;
    psi2[l] = T(1.0) / L.S2.dot(MS2);
    const Vec6<T> c2 = L.S2dot * L.qd2;
    qdd2p[l] = psi2[l] * (L.tau2 - L.S2.dot(Vec6<T>(MA2[l] * c2 + WA2)));
    MA1[l] = MA2[l] - (psi2[l] * MS2) * MS2.transpose();
    const Vec6<T> WA1 = MA2[l] * Vec6<T>(L.S2 * qdd2p[l] + c2) + WA2;
    const Vec6<T> MS1 = MA1[l] * L.S1;
    psi1[l] = T(1.0) / L.S1.dot(MS1);
    const Vec6<T> c1 = L.S1dot * L.qd1;
    qdd1p[l] = psi1[l] * (L.tau1 - L.S1.dot(Vec6<T>(MA1[l] * c1 + WA1)));
    MA += MA1[l] - (psi1[l] * MS1) * MS1.transpose();
    WA += MA1[l] * Vec6<T>(L.S1 * qdd1p[l] + c1) + WA1;
  }
  Vec6<T> Vdot1 = -WA;
  solveSpd<T, 6>(MA, Vdot1);  // (25), M_1^A symmetric positive definite
  AccelT<T> a;
  a.w_d = Vdot1.template head<3>();
  a.p_dd = baseAccelerationFromSpatial<T>(t, s, Vdot1);
  for (int l = 0; l < 3; ++l) {
    const LinkTerms<T>& L = t.link[l];
    const T qdd1 = qdd1p[l] - psi1[l] * L.S1.dot(Vec6<T>(MA1[l] * Vdot1));
    const Vec6<T> Vdotj1 = Vdot1 + L.S1 * qdd1 + L.S1dot * L.qd1;
    const T qdd2 = qdd2p[l] - psi2[l] * L.S2.dot(Vec6<T>(MA2[l] * Vdotj1));
    a.qt_dd(2 * l) = qdd1;
    a.qt_dd(2 * l + 1) = qdd2;
  }
  return a;
}

template <typename T>
AccelT<T> accelerationsAba(const Params& P, const StateT<T>& s, const InputT<T>& u, const Vec3<T>& origin) {
  Terms<T> t;
  computeTerms<T>(P, s, u.f, t, origin);
  return accelerationsAbaFromTerms<T>(t, s);
}

template <typename T>
AccelT<T> accelerationsAba(const Params& P, const StateT<T>& s, const InputT<T>& u) {
  return accelerationsAba<T>(P, s, u, s.p);
}

}  // namespace aerocosim::omni_mav
