#pragma once
/// @file
/// Parameters of the omnidirectional MAV of the omni MAV paper (Ali, Gabellieri, Franchi), Table II,
/// and its two passive-joint designs (Sec. II-A): PJD1 (plain universal joints) and PJD2
/// (a pulley-belt-spring module adds tau_sj = -k_j fbar sin(q_j2) on each q_j1, Sec. III-A).
///
/// Conventions (binding for every layer):
///  - World frame z up, gravity (0, 0, -g), g = 9.81 m/s^2.
///  - Base B1: mass m_b, CoM at the base frame origin, inertia diag(I_bx, I_by, I_bz).
///  - Joint centres (= propeller centres, coplanar), base frame:
///      r2 = (-a/2, +a/2, 0), r3 = (+a/2, +a/2, 0), r4 = (+a/2, -a/2, 0), r5 = (-a/2, -a/2, 0).
///  - Link j orientation relative to the base R_j = Rx(q_j1) Ry(q_j2) (axes e_j1, e_j2 of Sec. II).
///  - Pendulum links B2..B4: mass m_p, CoM at r_j + R_j (0, 0, -c), inertia diag(I_px, I_py, I_pz)
///    in the link frame, viscous friction -b_f qdot on each passive axis.
///  - B5: point mass m_a at r5, no inertia, angles kinematically driven, q5dot = u_v.
///  - Propeller i = 2..5: thrust f_i R_i e3 at r_i, drag torque k_i f_i R_i e3,
///    k2 = k4 = -|k|, k3 = k5 = +|k|.
///  - PJD2: tau_sj = -k_j fbar sin(q_j2) on q_j1, fbar = g (m_b/4 + m_p) = 7.3575 N.

#include <string>

#include <Eigen/Core>

namespace aerocosim::omni_mav {

enum class Design { PJD1, PJD2 };

/// "PJD1" / "PJD2".
std::string designName(Design d);
/// Parses "PJD1", "PJD2" (case-insensitive, also "1", "2"); returns false if it is neither.
bool parseDesign(const std::string& text, Design& out);

/// Physical parameters (the immutable Model of Model/Data). Table II of the omni MAV paper.
struct Params {
  Design design = Design::PJD1;
  double m_p = 0.5;         ///< [kg] mass of each pendulum link B2..B4
  double m_a = 0.5;         ///< [kg] mass of the actively tilted link B5 (point mass at r5)
  double m_b = 1.0;         ///< [kg] base B1 mass
  double a = 0.5;           ///< [m] distance between adjacent joints (side of the square)
  double c = 0.25;          ///< [m] joint centre to pendulum-link CoM
  double g = 9.81;          ///< [m/s^2] gravity, along -z_w
  double I_px = 2.1875e-3;  ///< [kg m^2] link inertia about x_p
  double I_py = 2.1875e-3;  ///< [kg m^2] link inertia about y_p
  double I_pz = 1.168e-6;   ///< [kg m^2] link inertia about z_p
  /// [kg m^2] base inertias as printed. docs/errata.md, O9: I_bx + I_by = 1.66666e-2 < I_bz =
  /// 1.6667e-2 violates the triangle inequality by 4e-7 (rounding of 1/60, 1/120); harmless
  /// for the equations here (the base inertia is only used through M), kept as printed.
  double I_bx = 8.3333e-3;
  double I_by = 8.3333e-3;
  double I_bz = 1.6667e-2;
  double b_fx = 0.9;  ///< [N m s/rad] viscous friction about e_j1
  double b_fy = 0.9;  ///< [N m s/rad] viscous friction about e_j2
  double k = 0.01;    ///< [m] |k|, drag-to-thrust ratio of every propeller

  double m_tot() const { return m_b + 3.0 * m_p + m_a; }  ///< [kg]
  /// [N] fbar = g (m_b/4 + m_p), the PJD2 spring scale and each thrust of (49).
  double fbar() const { return g * (0.25 * m_b + m_p); }
  /// Signed drag ratio k_i of propeller i = 2..5: k2 = k4 = -|k|, k3 = k5 = +|k|.
  double dragRatio(int i) const { return (i == 2 || i == 4) ? -k : k; }
  /// Joint centre r_i (i = 2..5) in the base frame.
  Eigen::Vector3d jointCentre(int i) const;
};

/// Table II parameters for a design.
Params nominalParams(Design design);

}  // namespace aerocosim::omni_mav
