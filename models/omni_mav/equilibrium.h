#pragma once
/// @file
/// Forced equilibria of the omni MAV (the omni MAV paper, Sec. III and VII-B) for a given base pose:
/// PJD2's joint equilibrium (42) with the thrusts (49), and PJD1's with the residual drag
/// (50)-(54). The position of the base does not matter; only its orientation R (world <- base).
///
/// The equilibrium meant is the one reached continuously from the all-vertical configuration
/// as the drag ratios grow from 0 to k: every k_i (propeller drag and PJD2 spring
/// alike) is scaled by lambda, and the 12 static balance equations (6 base, 6 joints: (6)-(7))
/// in the 12 unknowns (q_t, q_5, f) are followed by natural-parameter continuation in lambda
/// with Newton corrections (exact Jacobians from jets). Where that path degenerates (its
/// start at lambda -> 0 is singular at some poses, see equilibrium()), the branch is followed
/// instead at full drag along the rotation from the identity (where the vertical
/// configuration is exact for every lambda, so it is the same branch). Every result is checked by the
/// dynamics (both methods): all accelerations below 1e-9 at zero velocities. When the branch
/// does not reach lambda = 1 (a fold: PJD1 at large tilts, docs/errata.md, O8), or it reaches it
/// with a negative thrust, or the check fails, exists = false: never a wrong answer.
/// Equilibria are not unique (tilted ones with internal force exist, for PJD2 too); this is
/// the branch described above.

#include <string>

#include <Eigen/Core>

#include "models/omni_mav/params.h"

namespace aerocosim::omni_mav {

struct Equilibrium {
  bool exists = false;
  Eigen::Matrix<double, 6, 1> q_te = Eigen::Matrix<double, 6, 1>::Zero();  ///< [rad] (q21 q22 q31 q32 q41 q42)
  Eigen::Vector2d q_5e = Eigen::Vector2d::Zero();                          ///< [rad] (q51 q52)
  Eigen::Vector4d f_e = Eigen::Vector4d::Zero();                           ///< [N] (f2 f3 f4 f5)
  double thrust_ratio = 0.0;           ///< sum f / (m_tot g) (1 = no internal force, Def. 1)
  double internal_force_excess = 0.0;  ///< thrust_ratio - 1 (fraction; 0.016 = 1.6 %)
  double max_acceleration = 0.0;       ///< check: max |acceleration| at the result, zero velocities
  std::string path;    ///< how it was found: "vertical" (exact, (42) + (49)), "drag" or "pose" continuation
  std::string reason;  ///< why it does not exist (empty when it does)
};

/// The joint angles (q_j1, q_j2) that make a link frame's z axis vertical, R_j z = R^T e3,
/// for the base orientation R: (42) in the form valid for every pose,
///   q_j2 = atan2(r31, sqrt(r32^2 + r33^2)),  q_j1 = atan2(-r32, r33).
/// (42) as printed takes l_c1 = +sqrt(1 - l_s1^2), i.e. it assumes cos q_j1 >= 0 (r33 >= 0,
/// base tilted less than 90 deg); atan2(-r32, r33) is the same there and right beyond.
/// At r31 = +-1 (base x axis vertical) q_j1 is arbitrary and 0 is returned.
Eigen::Vector2d verticalJointAngles(const Eigen::Matrix3d& R);

/// PJD2 (and any design without drag): the all-vertical configuration with f_i = fbar (49).
/// Filled without a check; equilibrium() checks it.
Equilibrium verticalConfiguration(const Params& P, const Eigen::Matrix3d& R);

/// Which continuation paths equilibrium() may use: Auto = the drag path, then the pose path if
/// the former fails; the other two are for cross-checks.
enum class EquilibriumSearch { Auto, DragOnly, PoseOnly };

/// The equilibrium of P.design at base orientation R (see the file comment).
Equilibrium equilibrium(const Params& P, const Eigen::Matrix3d& R, EquilibriumSearch search = EquilibriumSearch::Auto);

/// The 12 static balance residuals (base wrench about its CoM, then the joint torques) at zero
/// velocities for unknowns x = (q_t, q_5, f), drag ratios scaled by lambda.
Eigen::Matrix<double, 12, 1> staticResidual(const Params& P, const Eigen::Matrix3d& R,
                                            const Eigen::Matrix<double, 12, 1>& x, double lambda = 1.0);

}  // namespace aerocosim::omni_mav
