#pragma once
/// @file
/// Lagrangian dynamics (1) of the PVTOL aerial manipulator in the canonical coordinates
///   rigid   q = [x_m z_m theta1 theta12]          (n = 4)
///   elastic q = [x_m z_m theta1 theta12 theta1m]  (n = 5)
/// for any d1 (RC/EC are d1 = 0) and any dG:  M(q) qdd = G(q) u - c(q, qd) - g(q) + f_E(q).
/// These are the paper's eqs. (25)-(29) (with (30)-(32) for d1 = 0) and (50) for the
/// elastic joint, derived again in docs/equations.md. The functions are templates on the
/// scalar so the same code runs on doubles (plant) and on Taylor jets (controllers).
/// Nothing here allocates.

#include "models/math/jet.h"
#include "models/math/small_solve.h"
#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

constexpr int kMaxQ = 5;

/// R(theta) r and dR/dtheta r for the paper's R = [[c, s], [-s, c]].
template <typename T>
struct Rotated {
  T x, z;    ///< R r
  T dx, dz;  ///< R' r
};
template <typename T>
Rotated<T> rotate(const T& s, const T& c, const Eigen::Vector2d& r) {
  return {c * r.x() + s * r.y(), -s * r.x() + c * r.y(), -s * r.x() + c * r.y(), -c * r.x() - s * r.y()};
}

/// Everything (1) needs at one configuration; rhs = G u - c - g + f_E.
template <typename T>
struct Terms {
  T M[kMaxQ][kMaxQ];
  T rhs[kMaxQ];
};

/// The sines and cosines of theta1 and theta12 at a configuration: the dynamics and the input
/// powers of one evaluation share them (the plant's right-hand side needs both).
template <typename T>
struct Angles {
  T s1, c1, s12, c12;
};
template <typename T>
Angles<T> anglesOf(const T* q) {
  Angles<T> a;
  sincos(q[2], a.s1, a.c1);
  sincos(q[3], a.s12, a.c12);
  return a;
}

/// Fills M and rhs at q whose angles are `an` (anglesOf(q)).
template <typename T>
void computeTerms(const Params& p, const Angles<T>& an, const T* q, const T* qd, const T* u, Terms<T>& t) {
  const int n = p.nq();
  const T& s1 = an.s1;
  const T& c1 = an.c1;
  const T& s12 = an.s12;
  const T& c12 = an.c12;
  const Eigen::Vector2d r1 = -p.d1;             // P_C1 relative to P_M, in F1
  const Rotated<T> a = rotate(s1, c1, r1);      // PVTOL CoM offset
  const Rotated<T> b = rotate(s12, c12, p.d2);  // link CoM offset
  const double ms = p.ms();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) t.M[i][j] = T(0.0);
  // Mass matrix (25)-(26): alpha = m1 R1' r1 = -m1 R1' d1, beta = m2 R12' d2.
  const T ax = p.m1 * a.dx, az = p.m1 * a.dz, bx = p.m2 * b.dx, bz = p.m2 * b.dz;
  t.M[0][0] = T(ms);
  t.M[1][1] = T(ms);
  t.M[0][2] = t.M[2][0] = ax;
  t.M[1][2] = t.M[2][1] = az;
  t.M[0][3] = t.M[3][0] = bx;
  t.M[1][3] = t.M[3][1] = bz;
  t.M[2][2] = T(p.m1 * p.d1.squaredNorm() + p.J1);
  const bool rigid = p.joint == JointType::Rigid;
  t.M[3][3] = T(p.m2 * p.d2.squaredNorm() + p.J2 + (rigid ? p.Jm : 0.0));
  if (!rigid) t.M[4][4] = T(p.Jm);
  // Centrifugal terms (27)-(28): only the translational rows, -sum m_i R r_i thetadot^2.
  const T w1 = qd[2] * qd[2], w12 = qd[3] * qd[3];
  const T cx = -p.m1 * a.x * w1 - p.m2 * b.x * w12;
  const T cz = -p.m1 * a.z * w1 - p.m2 * b.z * w12;
  // Gravity g = dV/dq with V = -g sum m_i z_i (z down).
  const T gz = T(-ms * p.g), g3 = -p.g * az, g4 = -p.g * bz;
  // Input matrix (29): thrust -u_t z1 at P_G, u_r on the PVTOL, tau between PVTOL and motor.
  const T& ut = u[0];
  const T& ur = u[1];
  const T& tau = u[2];
  t.rhs[0] = -s1 * ut - cx;
  t.rhs[1] = -c1 * ut - cz - gz;
  t.rhs[2] = (p.dG.x() - p.d1.x()) * ut + ur - tau - g3;
  if (rigid) {
    t.rhs[3] = tau - g4;
  } else {
    const T spring = p.ke * (q[4] - q[3]);  // f_l = k_e (theta1m - theta12), (50)
    t.rhs[3] = spring - g4;
    t.rhs[4] = tau - spring;
  }
}

/// Fills M and rhs. q, qd have p.nq() entries, u = [u_t u_r tau].
template <typename T>
void computeTerms(const Params& p, const T* q, const T* qd, const T* u, Terms<T>& t) {
  computeTerms(p, anglesOf(q), q, qd, u, t);
}

/// Mechanical power of each input, P_j = u_j (G_j . qd): thrust, PVTOL torque, motor torque.
/// (s1, c1: the sine and cosine of theta1.)
template <typename T>
void inputPower(const Params& p, const T& s1, const T& c1, const T* qd, const T* u, T* power) {
  const int motor = p.joint == JointType::Rigid ? 3 : 4;  // the coordinate the motor torque drives
  power[0] = u[0] * (-s1 * qd[0] - c1 * qd[1] + (p.dG.x() - p.d1.x()) * qd[2]);
  power[1] = u[1] * qd[2];
  power[2] = u[2] * (qd[motor] - qd[2]);
}
template <typename T>
void inputPower(const Params& p, const T* q, const T* qd, const T* u, T* power) {
  T s1, c1;
  sincos(q[2], s1, c1);
  inputPower(p, s1, c1, qd, u, power);
}

/// qdd = M^-1 (G u - c - g + f_E).
/// (an: anglesOf(q).)
template <typename T>
void forwardDynamics(const Params& p, const Angles<T>& an, const T* q, const T* qd, const T* u, T* qdd) {
  Terms<T> t;
  computeTerms(p, an, q, qd, u, t);
  solveSpdInPlace(t.M, t.rhs, p.nq());
  for (int i = 0; i < p.nq(); ++i) qdd[i] = t.rhs[i];
}
template <typename T>
void forwardDynamics(const Params& p, const T* q, const T* qd, const T* u, T* qdd) {
  forwardDynamics(p, anglesOf(q), q, qd, u, qdd);
}

}  // namespace aerocosim::pvtol_arm
