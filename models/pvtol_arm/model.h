#pragma once
/// @file
/// Double-precision views of the PVTOL-arm model for tests, probes and analysis:
/// the separate terms of (1), kinematics of the points of Fig. 1 and the energy.

#include <Eigen/Core>

#include "models/pvtol_arm/dynamics.h"

namespace aerocosim::pvtol_arm {

/// The terms of (1) at (q, qd): M qdd = G u - c - g + f_E.
struct Decomposition {
  Eigen::MatrixXd M;   ///< n x n
  Eigen::MatrixXd G;   ///< n x 3
  Eigen::VectorXd c;   ///< centrifugal/Coriolis
  Eigen::VectorXd g;   ///< gravity
  Eigen::VectorXd fE;  ///< elastic joint
};
Decomposition decompose(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

Eigen::VectorXd accelerations(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::Vector3d& u);

/// World positions and velocities of the points of Fig. 1.
struct Points {
  Eigen::Vector2d p_c1, p_m, p_c2, p_e, p_c;  ///< PVTOL CoM, joint, link CoM, end effector, system CoM
  Eigen::Vector2d v_c1, v_m, v_c2, v_e, v_c;
};
Points points(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

/// System CoM acceleration for given accelerations qdd (kinematics differentiated twice).
Eigen::Vector2d comAcceleration(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd);

double kineticEnergy(const Params& p, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd);
/// Gravity (z = 0 reference, z down) plus spring energy.
double potentialEnergy(const Params& p, const Eigen::Ref<const Eigen::VectorXd>& q);
/// The same two at q whose angles are `an` (anglesOf(q)): the plant's truth message needs
/// both and the input powers at every tick, from one sine and cosine per angle.
double kineticEnergy(const Params& p, const Angles<double>& an, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd);
double potentialEnergy(const Params& p, const Angles<double>& an, const Eigen::Ref<const Eigen::VectorXd>& q);
double totalEnergy(const Params& p, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Hover equilibrium with P_M at (x, z) and link angle theta12 at rest: the state q and the
/// input u that keep it there (theta1 = 0, u_t = m_s g; elastic: theta1m = theta12 + tau/k_e).
struct Equilibrium {
  Eigen::VectorXd q;
  Eigen::Vector3d u;
};
Equilibrium hoverEquilibrium(const Params& p, double x_m, double z_m, double theta12);
/// The same with the system CoM p_c (instead of P_M) at (x_c, z_c).
Equilibrium hoverEquilibriumAtCenterOfMass(const Params& p, double x_c, double z_c, double theta12);
/// Hover with the flat outputs y0 = [x z theta12] of P_M, or of the CoM when center_of_mass.
Equilibrium hoverEquilibrium(const Params& p, const Eigen::Vector3d& y0, bool center_of_mass);

}  // namespace aerocosim::pvtol_arm
