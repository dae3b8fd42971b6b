#pragma once
/// @file
/// Kinematics and the per-body terms both dynamics methods share (the "Data" of Model/Data):
/// spatial twists, screws and their rates, spatial inertias, applied and gravity wrenches,
/// joint generalized forces. Generic in the scalar; nothing allocates.
///
/// Spatial quantities are taken about an inertial origin o with world axes. By default o is
/// the base CoM's current position (the results do not depend on o; choosing it there keeps
/// the numbers independent of how far the vehicle is from the world origin); any o may be
/// given (o = 0 is the paper's F_w literally).

#include "models/omni_mav/params.h"
#include "models/omni_mav/state.h"

namespace aerocosim::omni_mav {

/// One pendulum link B_j (j = 2, 3, 4) and its universal joint J_1j.
template <typename T>
struct LinkTerms {
  Vec3<T> centre;  ///< joint (= propeller) centre relative to o
  Mat3<T> R;       ///< link orientation, world <- link (R_1 R_j)
  Vec3<T> com;     ///< link CoM relative to o
  Vec6<T> S1, S2;  ///< spatial screws of q_j1 (axis R e_x) and q_j2 (axis R Rx(q_j1) e_y)
  Vec6<T> S1dot;   ///< dS1/dt = ad_{V1} S1 (S1 is fixed in the base)
  Vec6<T> S2dot;   ///< dS2/dt = ad_{V1 + S1 qd_j1} S2 (S2 is fixed in the intermediate link)
  Vec6<T> V;       ///< link twist V_j = V1 + S1 qd_j1 + S2 qd_j2
  Mat6<T> M;       ///< spatial inertia M_Bj^0
  Vec6<T> W_grav;  ///< gravity wrench M_Bj^0 G^0
  Vec6<T> W_app;   ///< propeller j's thrust and drag
  T qd1, qd2;      ///< joint rates qd_j1, qd_j2
  T tau1, tau2;    ///< joint generalized forces: friction (and PJD2's spring on q_j1)
};

template <typename T>
struct Terms {
  Vec3<T> x_base;        ///< base CoM relative to o
  Vec6<T> V1;            ///< base spatial twist (w, v - w × x_base)
  Mat6<T> M1;            ///< base + B5 spatial inertia (B5 is a point mass at r5: M_B5 S_5 = 0)
  Vec6<T> W1_grav;       ///< gravity on the base and on B5
  Vec6<T> W1_app;        ///< propeller 5's thrust and drag (B5 passes it to the base)
  LinkTerms<T> link[3];  ///< B2, B3, B4
  Vec3<T> centre5;       ///< r5 relative to o
  Mat3<T> R5;            ///< B5 orientation, world <- link 5
};

/// Propeller unit wrench per newton of thrust at centre c with orientation Rp and drag ratio k:
/// force Rp e3 at c plus torque k Rp e3 (the paper's Ad^T_{C_f^-1} fbar_i).
template <typename T>
Vec6<T> propellerUnitWrench(const Vec3<T>& c, const Mat3<T>& Rp, double k) {
  const Vec3<T> n = Rp.col(2);
  return wrenchAt<T>(c, n, Vec3<T>(T(k) * n));
}

/// Fills t for the state s and thrusts f (u_v does not enter: see models/omni_mav/eom.h).
/// drag_scale multiplies every k_i (1 = the model; the equilibrium continuation uses 0..1).
template <typename T>
void computeTerms(const Params& P, const StateT<T>& s, const Vec4<T>& f, Terms<T>& t, const Vec3<T>& origin,
                  double drag_scale = 1.0) {
  const Vec3<T> gvec(T(0.0), T(0.0), T(-P.g));
  t.x_base = s.p - origin;
  t.V1 = stack<T>(s.w, Vec3<T>(s.v - cross<T>(s.w, t.x_base)));
  const Mat3<T> Jb = s.R * Vec3<T>(T(P.I_bx), T(P.I_by), T(P.I_bz)).asDiagonal() * s.R.transpose();
  t.centre5 = t.x_base + s.R * P.jointCentre(5).cast<T>();
  t.M1 = spatialInertia<T>(T(P.m_b), t.x_base, Jb) + spatialInertia<T>(T(P.m_a), t.centre5, Mat3<T>::Zero());
  t.W1_grav = wrenchAt<T>(t.x_base, Vec3<T>(T(P.m_b) * gvec), Vec3<T>::Zero()) +
              wrenchAt<T>(t.centre5, Vec3<T>(T(P.m_a) * gvec), Vec3<T>::Zero());
  t.R5 = s.R * rotX<T>(s.q5(0)) * rotY<T>(s.q5(1));
  t.W1_app = f(3) * propellerUnitWrench<T>(t.centre5, t.R5, drag_scale * P.dragRatio(5));

  const Vec3<T> Jp(T(P.I_px), T(P.I_py), T(P.I_pz));
  const Vec3<T> ex(T(1.0), T(0.0), T(0.0)), ey(T(0.0), T(1.0), T(0.0)), down(T(0.0), T(0.0), T(-P.c));
  for (int l = 0; l < 3; ++l) {
    const int j = l + 2;
    LinkTerms<T>& L = t.link[l];
    const T& q1 = s.qt(2 * l);
    const T& q2 = s.qt(2 * l + 1);
    const T& qd1 = s.qtd(2 * l);
    const T& qd2 = s.qtd(2 * l + 1);
    const Mat3<T> R1 = s.R * rotX<T>(q1);  // intermediate link
    L.R = R1 * rotY<T>(q2);
    L.centre = t.x_base + s.R * P.jointCentre(j).cast<T>();
    L.com = L.centre + L.R * down;
    L.S1 = revoluteScrew<T>(Vec3<T>(s.R * ex), L.centre);
    L.S2 = revoluteScrew<T>(Vec3<T>(R1 * ey), L.centre);
    L.S1dot = adTimes<T>(t.V1, L.S1);
    const Vec6<T> Vmid = t.V1 + L.S1 * qd1;
    L.S2dot = adTimes<T>(Vmid, L.S2);
    L.V = Vmid + L.S2 * qd2;
    const Mat3<T> J = L.R * Jp.asDiagonal() * L.R.transpose();
    L.M = spatialInertia<T>(T(P.m_p), L.com, J);
    L.W_grav = wrenchAt<T>(L.com, Vec3<T>(T(P.m_p) * gvec), Vec3<T>::Zero());
    const double kj = drag_scale * P.dragRatio(j);
    L.W_app = f(l) * propellerUnitWrench<T>(L.centre, L.R, kj);
    L.qd1 = qd1;
    L.qd2 = qd2;
    L.tau1 = -P.b_fx * qd1;
    L.tau2 = -P.b_fy * qd2;
    if (P.design == Design::PJD2) {
      using std::sin;
      L.tau1 = L.tau1 - (kj * P.fbar()) * sin(q2);  // tau_sj = -k_j fbar sin(q_j2), Sec. III-A
    }
  }
}

/// The accelerations in the state's terms from the base spatial acceleration Vdot1 = (wdot,
/// vdot_o): p_dd = vdot_o + wdot × x_base + w × v.
template <typename T>
Vec3<T> baseAccelerationFromSpatial(const Terms<T>& t, const StateT<T>& s, const Vec6<T>& Vdot1) {
  return Vec3<T>(Vdot1.template tail<3>() + cross<T>(Vec3<T>(Vdot1.template head<3>()), t.x_base) + cross<T>(s.w, s.v));
}

}  // namespace aerocosim::omni_mav
