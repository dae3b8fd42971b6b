#pragma once
/// @file
/// Flatness maps of the four cases (paper eqs. 20-22, 44-47, 70-72, 89-92): from a flat
/// output trajectory y(t) and its derivatives, the whole extended state (q, qd, the
/// extension's integrators, the EG compensator), the physical inputs and the DFL law's
/// new input. Used as feed-forward, by the planners, and to check the laws.
///
/// One algorithm serves the four cases, by inverse dynamics on jets:
///   p_c from y ((44) for RC/EC), w = p_c'' - [0 g], theta1 = atan2(-w_x, -w_z) and
///   u_t = m_s |w| ((21)-(22), with erratum 6: the printed atan2(w_z, w_x) is wrong for
///   u_t > 0), P_M from p_c for the generic cases, then the rows of (1) on the jets of q:
///   rigid: tau from the theta12 row ((45)); elastic: theta1m from the theta12 row ((70),
///   (89)) and tau from the motor row ((71), (91)); u_r - tau from the theta1 row ((47),
///   (72), (92)); EG: theta_r from (54) and u_n = J_r theta_r'' + k_r (theta_r - theta1).
/// Derivatives are exact (jets), so no formula for u_t', u_t''... is written by hand.

#include <array>

#include <Eigen/Core>

#include "controller/pvtol_arm/composite_trajectory.h"
#include "controller/pvtol_arm/dfl_law.h"

namespace aerocosim::pvtol_arm {

struct FlatState {
  DflState x;            ///< extended state of the case's DFL law
  Eigen::Vector3d u;     ///< physical inputs [u_t u_r tau]
  Eigen::Vector3d ubar;  ///< the law's new input
};

/// y: jets (in time) of the law's flat outputs ([p_m th12] or [p_c th12]), order 6.
FlatState flatnessMap(const DflLaw& law, const std::array<TrajectoryJet, 3>& y);

}  // namespace aerocosim::pvtol_arm
