#pragma once
/// @file
/// Dynamics of the planar quadrotor in the PVTOL convention of models/pvtol_arm/: plane x-z,
/// NED (z down, gravity +z), body attitude theta with R(theta) = [[c, s], [-s, c]] (body to
/// world), thrust -u_t z1 along the body's -z axis through the CoM:
///   q = [x z theta],  u = [u_t (N), u_r (N m)],
///   m x''     = -u_t sin(theta)
///   m z''     = -u_t cos(theta) + m g
///   J theta'' =  u_r
/// (the PVTOL paper's (25)-(29) with the arm's masses and inertias set to zero). Templates on
/// the scalar: the plant runs them on doubles, the controller on Taylor jets. No allocation.

#include "models/math/jet.h"
#include "models/planar_quadrotor/params.h"

namespace aerocosim::planar_quadrotor {

constexpr int kNq = 3;  ///< configuration size
constexpr int kNu = 2;  ///< inputs

/// qdd from q and u (the dynamics depend on neither the position nor the velocities).
template <typename T>
void accelerations(const Params& p, const T* q, const T* u, T* qdd) {
  T s, c;
  sincos(q[2], s, c);
  qdd[0] = -(s * u[0]) / p.m;
  qdd[1] = -(c * u[0]) / p.m + T(p.g);
  qdd[2] = u[1] / p.J;
}

/// Mechanical power of each input: thrust -u_t [s, c] . [x', z'], torque u_r theta'.
template <typename T>
void inputPower(const T* q, const T* qd, const T* u, T* power) {
  T s, c;
  sincos(q[2], s, c);
  power[0] = u[0] * (-(s * qd[0]) - c * qd[1]);
  power[1] = u[1] * qd[2];
}

}  // namespace aerocosim::planar_quadrotor
