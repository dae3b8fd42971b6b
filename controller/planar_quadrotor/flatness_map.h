#pragma once
/// @file
/// The planar quadrotor's flatness map: from jets of the flat outputs y = (x, z), the whole
/// extended state of the DFL law, the physical inputs and the law's new input. With
/// w = y'' - [0, g] the dynamics read m w = -u_t [sin theta, cos theta], so
///   theta = atan2(-w_x, -w_z),  u_t = m |w|,  u_r = J theta'',  ubar = [u_t'', u_r]
/// (u_t > 0 fixes the sign: the body never flies upside down along a flat trajectory). All
/// derivatives come from the jets, exact. Feed-forward for the controller's initial state, and
/// the tests' oracle of the law.

#include <array>

#include <Eigen/Core>

#include "controller/planar_quadrotor/dfl_law.h"
#include "controller/planar_quadrotor/reference.h"

namespace aerocosim::planar_quadrotor {

struct FlatState {
  ExtendedState x;       ///< the law's extended state
  Eigen::Vector2d u;     ///< physical inputs [u_t u_r]
  Eigen::Vector2d ubar;  ///< the law's new input [u_t'', u_r]
};

/// y: jets in time of (x, z), order kReferenceOrder (y^(4) is needed for u_r and u_t'').
FlatState flatnessMap(const Params& p, const std::array<ReferenceJet, 2>& y);
/// The attitude along y as a jet: exact to order kReferenceOrder - 2 (it needs y'').
ReferenceJet attitudeOf(const Params& p, const std::array<ReferenceJet, 2>& y);

}  // namespace aerocosim::planar_quadrotor
