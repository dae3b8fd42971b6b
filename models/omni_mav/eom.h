#pragma once
/// @file
/// Method (a): the equations of motion (3) of the omni MAV paper with the terms of Table I,
///   M(x1) xdot2 + h(x1, x2) + gbar(x1) - taubar_f(x22) = W_app^0(x1),   q5dot = u_v,
/// with x2 = (V_1^0, qd_t) (12) and M = [[M_bb, M_bt], [M_bt^T, M_tt]]:
///   M_bb = M_B1 + M_B5 + sum_j M_Bj,  M_bt = (M_Bj S_j)_j,  M_tt = blockdiag(S_j^T M_Bj S_j).
/// The bias used here, derived again by Newton-Euler (sum over bodies of
/// M_B Vdot_B - ad_{V_B}^T M_B V_B = applied wrenches, projected on the joint screws), is
///   h_b = sum_B Mdot_B V_B + sum_j M_Bj Sdot_j qd_j     (Mdot_B V_B = -ad_{V_B}^T M_B V_B)
///   h_j = S_j^T (Mdot_Bj V_j + M_Bj Sdot_j qd_j)
///   gbar = (-sum_B W_grav,B ; -S_j^T W_grav,Bj),  W_app = (sum_i W_app,Bi ; S_j^T W_app,Bj)
/// with Sdot_j1 = ad_{V1} S_j1 and Sdot_j2 = ad_{V1 + S_j1 qd_j1} S_j2. Differences with the
/// printed Table I (errata in docs/errata.md, checked numerically in tests/models/omni_mav/test_dynamics.cpp):
///  - "Sdot_j = ad_{V_j} S_j" is wrong for the first column: S_j1 is fixed in the base, so
///    Sdot_j1 = ad_{V_1} S_j1; with V_j the product Sdot_j qd_j loses qd_j1 qd_j2 ad_{S_j1} S_j2.
///  - h_j has no extra "Mdot_Bj S_j qd_j" term (it would count the joint-rate part of
///    Mdot_Bj V_j twice), and h_b's first term is Mdot_bb V_1 (printed "M_bb V_1").
///  - Mdot_Bj uses the link's own twist V_j (printed with V_1; right only for B1 and B5).
///
/// B5 (velocity driven): its mass is a point at the joint centre r5, so M_B5 S_5 = 0: the
/// servo motion q5, qd5 = u_v and qdd5 exert no reaction on the base. The accelerations are
/// therefore independent of u_v and of du_v/dt (no assumption on u_v within a step is needed);
/// q5 enters only through the direction of propeller 5.

#include "models/omni_mav/kinematics.h"

namespace aerocosim::omni_mav {

template <typename T>
using Mat12 = Eigen::Matrix<T, 12, 12>;
template <typename T>
using Vec12 = Eigen::Matrix<T, 12, 1>;

/// The terms of (3) at one state, with rhs = W_app - h - gbar + taubar_f (12).
template <typename T>
struct EomTerms {
  Mat12<T> M;
  Vec12<T> h, gbar, tau_f, W_app;
  Vec12<T> rhs() const { return W_app - h - gbar + tau_f; }
};

template <typename T>
void computeEomTerms(const Terms<T>& t, EomTerms<T>& e) {
  e.M.setZero();
  e.h.setZero();
  e.gbar.setZero();
  e.tau_f.setZero();
  e.W_app.setZero();
  e.M.template topLeftCorner<6, 6>() = t.M1;
  Vec6<T> hb = adTransposeTimes<T>(t.V1, Vec6<T>(t.M1 * t.V1));  // -(Mdot V) of base + B5
  hb = -hb;
  Vec6<T> gb = -t.W1_grav;
  Vec6<T> wb = t.W1_app;
  for (int l = 0; l < 3; ++l) {
    const LinkTerms<T>& L = t.link[l];
    Eigen::Matrix<T, 6, 2> S;
    S << L.S1, L.S2;
    const Eigen::Matrix<T, 6, 2> MS = L.M * S;
    e.M.template topLeftCorner<6, 6>() += L.M;
    e.M.template block<6, 2>(0, 6 + 2 * l) = MS;
    e.M.template block<2, 6>(6 + 2 * l, 0) = MS.transpose();
    e.M.template block<2, 2>(6 + 2 * l, 6 + 2 * l) = S.transpose() * MS;
    const Vec6<T> MdotV = -adTransposeTimes<T>(L.V, Vec6<T>(L.M * L.V));
    const Vec6<T> MSdotqd = L.M * (L.S1dot * L.qd1 + L.S2dot * L.qd2);
    hb += MdotV + MSdotqd;
    e.h.template segment<2>(6 + 2 * l) = S.transpose() * (MdotV + MSdotqd);
    gb -= L.W_grav;
    e.gbar.template segment<2>(6 + 2 * l) = -(S.transpose() * L.W_grav);
    wb += L.W_app;
    e.W_app.template segment<2>(6 + 2 * l) = S.transpose() * L.W_app;
    e.tau_f(6 + 2 * l) = L.tau1;
    e.tau_f(7 + 2 * l) = L.tau2;
  }
  e.h.template head<6>() = hb;
  e.gbar.template head<6>() = gb;
  e.W_app.template head<6>() = wb;
}

/// Accelerations by (3): xdot2 = M^-1 (W_app - h - gbar + taubar_f), then p_dd from Vdot_1.
/// origin: the inertial origin o of the spatial quantities (see models/omni_mav/kinematics.h).
template <typename T>
AccelT<T> accelerationsEom(const Params& P, const StateT<T>& s, const InputT<T>& u, const Vec3<T>& origin) {
  Terms<T> t;
  computeTerms<T>(P, s, u.f, t, origin);
  EomTerms<T> e;
  computeEomTerms<T>(t, e);
  Vec12<T> x = e.rhs();
  solveSpd<T, 12>(e.M, x);
  AccelT<T> a;
  const Vec6<T> Vdot1 = x.template head<6>();
  a.w_d = Vdot1.template head<3>();
  a.p_dd = baseAccelerationFromSpatial<T>(t, s, Vdot1);
  a.qt_dd = x.template tail<6>();
  return a;
}
template <typename T>
AccelT<T> accelerationsEom(const Params& P, const StateT<T>& s, const InputT<T>& u) {
  return accelerationsEom<T>(P, s, u, s.p);
}

}  // namespace aerocosim::omni_mav
