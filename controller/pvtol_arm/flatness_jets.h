#pragma once
/// @file
/// The flatness maps' algorithm (see flatness_map.h) on any jet type: the configuration q and
/// the inputs as jets in time of the flat outputs' jets. Templated so the same code gives the
/// controller's feed-forward (jets of doubles) and the throw planner's exact gradients (jets of
/// Tangent numbers, whose directions are the flat outputs' derivatives).

#include <array>

#include "models/pvtol_arm/dynamics.h"

namespace aerocosim::pvtol_arm {

template <class J>
struct FlatJets {
  J q[pvtol_arm::kMaxQ];  ///< canonical coordinates, p.nq() of them
  J ut, ur, tau;          ///< physical inputs
  J ur_minus_tau;         ///< the theta1 row's torque (the EG compensator needs it)
};

/// y: jets of [p_m theta12] (com_output false) or [p_c theta12] (true). A jet of order N gives
/// q exact to order N - 2 (elastic: theta1m to N - 2 as well, from the theta12 row) and the
/// inputs to order N - 2 (rigid) or N - 4 (elastic: tau needs theta1m'').
template <class J>
FlatJets<J> flatJets(const Params& p, bool com_output, const std::array<J, 3>& y) {
  const double ms = p.ms();
  J s12, c12;
  sincos(y[2], s12, c12);
  const auto link = pvtol_arm::rotate(s12, c12, p.d2);  // R12 d2
  // System CoM. Coinciding cases: p_c = p_m + (m2/m_s) R12 d2 (44).
  J pcx = y[0], pcz = y[1];
  if (!com_output) {
    pcx = y[0] + p.m2 / ms * link.x;
    pcz = y[1] + p.m2 / ms * link.z;
  }
  // (20)-(22): m_s p_c'' = -u_t [sin th1, cos th1] + [0, m_s g].
  const J wx = pcx.timeDerivative().timeDerivative();
  const J wz = pcz.timeDerivative().timeDerivative() - p.g;
  FlatJets<J> out;
  const J th1 = atan2(-1.0 * wx, -1.0 * wz);  // erratum 6
  out.ut = ms * sqrt(wx * wx + wz * wz);
  // P_M: the generic cases subtract the CoM offset (m1 R1 (-d1) + m2 R12 d2) / m_s.
  J* q = out.q;
  q[0] = y[0];
  q[1] = y[1];
  if (com_output) {
    J s1, c1;
    sincos(th1, s1, c1);
    const auto body = pvtol_arm::rotate(s1, c1, Eigen::Vector2d(-p.d1));
    q[0] = pcx - (p.m1 * body.x + p.m2 * link.x) / ms;
    q[1] = pcz - (p.m1 * body.z + p.m2 * link.z) / ms;
  }
  q[2] = th1;
  q[3] = y[2];
  const bool elastic = p.joint == JointType::Elastic;
  const int n = p.nq();
  // Generalized forces needed for the motion: M qdd - rhs(u = 0) = G u. With theta1m = theta12
  // the spring is slack, so the theta12 row reads off the spring torque it must provide.
  auto forces = [&](J(&f)[pvtol_arm::kMaxQ]) {
    J qd[pvtol_arm::kMaxQ], qdd[pvtol_arm::kMaxQ];
    for (int i = 0; i < n; ++i) {
      qd[i] = q[i].timeDerivative();
      qdd[i] = qd[i].timeDerivative();
    }
    const J zero[3] = {J(0.0), J(0.0), J(0.0)};
    pvtol_arm::Terms<J> t;
    pvtol_arm::computeTerms(p, q, qd, zero, t);
    for (int i = 0; i < n; ++i) {
      J acc(0.0);
      for (int j = 0; j < n; ++j) acc += t.M[i][j] * qdd[j];
      f[i] = acc - t.rhs[i];
    }
  };
  J f[pvtol_arm::kMaxQ];
  if (elastic) {
    q[4] = q[3];
    forces(f);
    q[4] = q[3] + f[3] / p.ke;  // k_e (theta1m - theta12) = the theta12 row, (70)/(89)
    forces(f);
    out.tau = f[4];  // J_m theta1m'' + k_e (theta1m - theta12), (71)/(91)
  } else {
    forces(f);
    out.tau = f[3];  // (45)
  }
  out.ur_minus_tau = f[2] - (p.dG.x() - p.d1.x()) * out.ut;  // theta1 row, (47)/(72)/(92)
  out.ur = out.ur_minus_tau + out.tau;
  return out;
}

}  // namespace aerocosim::pvtol_arm
