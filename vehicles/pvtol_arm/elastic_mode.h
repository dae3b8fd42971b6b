#pragma once
/// @file
/// The elastic joint's vibration mode near hover, for the report's aliasing check: what the
/// sensors' Nyquist frequencies and the controller's delay must stay clear of.

#include <Eigen/Core>

#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

struct ElasticMode {
  double frequency_hz = 0.0;    ///< of the full model linearized at hover (0 for a rigid joint)
  double two_inertia_hz = 0.0;  ///< the textbook estimate with the PVTOL held still
  double link_inertia = 0.0;    ///< [kg m^2] J2 + m2 |d2|^2, about the joint
};

/// At the hover equilibrium with the flat outputs y0 (of P_M, or of the CoM when center_of_mass).
ElasticMode elasticModeNearHover(const Params& p, const Eigen::Vector3d& y0, bool center_of_mass);

}  // namespace aerocosim::pvtol_arm
