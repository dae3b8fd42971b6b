#pragma once
/// @file
/// Aerial grasping (the PVTOL paper, Sec. VIII-C): the arm's end effector P_E closes on a
/// stationary point object of mass m_o. From the grasp on, the link carries the object: its mass,
/// CoM and inertia change (withGraspedObject), and for the impact time T_i the gripper exerts
/// on the object the force that brings it from its own velocity to the end effector's, so the
/// link feels the opposite (graspImpactForce, momentum balance). Pure math, Eigen only.
///
/// Why this is a momentum balance: with the grasped model the object moves with P_E at once,
/// i.e. the model alone would give it the momentum m_o (v_E - v_o) for free; the impact force
/// -m_o (v_E - v_o) / T_i held over T_i takes exactly that impulse back out of the robot.

#include <Eigen/Core>

#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

/// The parameters with a point mass m_o [kg] held at P_E: link mass m2 + m_o, its CoM moved
/// toward P_E by m_o / (m2 + m_o) of d_e, inertia J2 + m2 m_o / (m2 + m_o) |d_e|^2
/// (parallel axes), d_e re-measured from the new CoM; P_E itself does not move.
Params withGraspedObject(const Params& p, double m_o);

/// J_E(q), 2 x n: the world velocity of the end effector, v_E = J_E qd (exact: v_E is linear in qd).
Eigen::MatrixXd endEffectorJacobian(const Params& p, const Eigen::VectorXd& q);

/// The force [N, world] on the end effector while the gripper takes the object from its
/// velocity v_o to the end effector's v_e over T_i [s]: -m_o (v_e - v_o) / T_i.
Eigen::Vector2d graspImpactForce(double m_o, const Eigen::Vector2d& v_e, const Eigen::Vector2d& v_o, double T_i);

/// The generalized force of a world force F [N] at P_E: J_E^T F.
Eigen::VectorXd generalizedForceAtEndEffector(const Params& p, const Eigen::VectorXd& q, const Eigen::Vector2d& F);

/// qdd of (1) with a world force F [N] at P_E: M qdd = G u - c - g + f_E + J_E^T F.
/// Allocation-free (the plant's right-hand side during an impact).
void forwardDynamicsWithEndEffectorForce(const Params& p, const double* q, const double* qd, const double* u,
                                         const Eigen::Vector2d& F, double* qdd);

}  // namespace aerocosim::pvtol_arm
