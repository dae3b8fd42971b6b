#pragma once
/// @file
/// Double-precision entry points and diagnostics of the omni MAV model for the plant, probes,
/// tests and analysis: accelerations by either method, the state derivative, the mass matrix,
/// energy, system CoM and momentum. Conventions: models/omni_mav/params.h and models/omni_mav/state.h.

#include <array>

#include "models/omni_mav/aba.h"
#include "models/omni_mav/eom.h"

namespace aerocosim::omni_mav {

using State = StateT<double>;
using Input = InputT<double>;
using Accel = AccelT<double>;

enum class DynamicsMethod { MassMatrix, ArticulatedBody };

/// (p_dd, w_d, qt_dd) of (3)-(4); both methods give the same result (tests: 1e-9).
Accel accelerations(const Params& P, const State& s, const Input& u,
                    DynamicsMethod method = DynamicsMethod::ArticulatedBody);

/// Full state derivative: pdot = v, Rdot = [w] R, vdot = p_dd, wdot = w_d, qt' = qtd,
/// qtd' = qt_dd, q5' = u_v.
StateDot<double> stateDerivative(const Params& P, const State& s, const Input& u,
                                 DynamicsMethod method = DynamicsMethod::ArticulatedBody);

/// Generalized mass matrix M of (3) (12 x 12, rows/cols: V_1 = (w, v_o) then qd_t), spatial
/// quantities about the inertial origin `origin` (world axes): origin = 0 is the paper's F_w.
Eigen::Matrix<double, 12, 12> massMatrix(const Params& P, const State& s, const Eigen::Vector3d& origin);
/// All the terms of (3) at (s, f) about `origin`.
EomTerms<double> eomTerms(const Params& P, const State& s, const Eigen::Vector4d& f, const Eigen::Vector3d& origin);

/// [J] kinetic energy of all bodies (B5 as a point mass).
double kineticEnergy(const Params& P, const State& s);
/// [J] gravity potential, zero at z_w = 0. (PJD2's spring torque has no potential, docs/errata.md, O10.)
double potentialEnergy(const Params& P, const State& s);
double totalEnergy(const Params& P, const State& s);

/// [m] system CoM, world.
Eigen::Vector3d centerOfMass(const Params& P, const State& s);
/// [kg m/s] total linear momentum, world.
Eigen::Vector3d linearMomentum(const Params& P, const State& s);
/// [N] total external force: sum of thrusts f_i R_i e3 plus gravity -m_tot g e3.
Eigen::Vector3d externalForce(const Params& P, const State& s, const Eigen::Vector4d& f);

/// Propeller i = 2..5 (index i-2) geometry in the world frame.
struct PropellerPose {
  Eigen::Vector3d centre;  ///< [m] propeller (= joint) centre, world
  Eigen::Vector3d axis;    ///< unit thrust direction R R_i e3, world
};
std::array<PropellerPose, 4> propellers(const Params& P, const State& s);

}  // namespace aerocosim::omni_mav
