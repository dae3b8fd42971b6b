#pragma once
/// @file
/// Double-precision views of the planar quadrotor for tests, the plant and the analysis:
/// energies and the hover equilibrium.

#include <Eigen/Core>

#include "models/planar_quadrotor/dynamics.h"

namespace aerocosim::planar_quadrotor {

/// 1/2 m (x'^2 + z'^2) + 1/2 J theta'^2.
double kineticEnergy(const Params& p, const Eigen::Vector3d& qd);
/// Gravity's potential -m g z (z = 0 reference, z down).
double potentialEnergy(const Params& p, const Eigen::Vector3d& q);
double totalEnergy(const Params& p, const Eigen::Vector3d& q, const Eigen::Vector3d& qd);

/// qdd at (q, u) (allocation-free wrapper of accelerations()).
Eigen::Vector3d accelerations(const Params& p, const Eigen::Vector3d& q, const Eigen::Vector2d& u);

/// The input that holds the body at rest, level, anywhere: [m g, 0].
Eigen::Vector2d hoverInput(const Params& p);

}  // namespace aerocosim::planar_quadrotor
