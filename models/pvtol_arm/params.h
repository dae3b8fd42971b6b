#pragma once
/// @file
/// Parameters of the PVTOL aerial manipulator (the PVTOL paper, Sec. III and Table III).

#include <string>

#include <Eigen/Core>

namespace aerocosim::pvtol_arm {

enum class JointType { Rigid, Elastic };

/// The four cases of Table I: joint rigid/elastic, attachment at the PVTOL CoM or generic.
enum class Case { RG, RC, EG, EC };

bool isElastic(Case c);
bool isCoinciding(Case c);
std::string caseName(Case c);
/// Parses "RC", "RG", "EC", "EG" (case-insensitive); returns false if it is none of them.
bool parseCase(const std::string& text, Case& out);

/// Physical parameters (the Model of Model/Data). Vectors are in the body frames:
/// d1 = P_M in F1, dG = P_G in F1, d2 = P_C2 relative to P_M in F2, de = P_E relative to P_C2 in F2.
struct Params {
  JointType joint = JointType::Rigid;
  double m1 = 1.00;    ///< [kg] PVTOL mass
  double mm = 0.20;    ///< [kg] motor mass (at P_M)
  double m2 = 0.30;    ///< [kg] link mass
  double J1 = 0.028;   ///< [kg m^2] PVTOL inertia
  double Jm = 0.4101;  ///< [kg m^2] reflected motor inertia g_r^2 J_ms = 270^2 * 5.625e-6 (docs/errata.md, P8)
  double J2 = 0.004;   ///< [kg m^2] link inertia
  Eigen::Vector2d d1{0.0, 0.0};
  Eigen::Vector2d d2{0.0, 0.2};
  Eigen::Vector2d de{0.0, 0.2};
  Eigen::Vector2d dG{0.01, 0.05};
  double ke = 8.0;  ///< [Nm/rad] joint stiffness (elastic only; Table III range 3..30)
  double g = 9.81;  ///< [m/s^2] gravity, +z (NED)

  int nq() const { return joint == JointType::Rigid ? 4 : 5; }
  double ms() const { return m1 + mm + m2; }
};

/// Actuator hard limits of Table III.
struct ActuatorLimits {
  double ut_min = 0.1;   ///< [N]
  double ut_max = 28.0;  ///< [N]
  double ur_max = 3.0;   ///< [Nm] |u_r|
  double tau_max = 5.0;  ///< [Nm] |tau|
};

/// Nominal Table III parameters for a case; generic cases take d1 (default (0.04, 0.04) m,
/// inside Table III's -8..8 cm range).
Params nominalParams(Case c);

}  // namespace aerocosim::pvtol_arm
