#include "hover_law.h"

#include <cmath>

namespace hover {
namespace {
// Table III, nominal.
constexpr double kG = 9.81;                                        // [m/s^2]
constexpr double kMass = 1.00 + 0.20 + 0.30;                       // [kg] PVTOL + motor + link
constexpr double kJ1 = 0.028;                                      // [kg m^2] PVTOL inertia
constexpr double kArmInertia = 0.30 * 0.2 * 0.2 + 0.004 + 0.4101;  // [kg m^2] link about P_M + reflected motor
constexpr double kLinkGravity = 0.30 * kG * 0.2;                   // [Nm] m2 g |d2|
constexpr double kDgX = 0.01;                                      // [m] thrust line offset
// Gains: position 2 rad/s, PVTOL angle 25 rad/s, link 8 rad/s (each well inside the one below).
constexpr double kKpPos = 4.0, kKdPos = 3.6, kKiPos = 1.0;
constexpr double kKpAtt = 625.0, kKdAtt = 50.0;
constexpr double kKpArm = 64.0, kKdArm = 16.0;
}  // namespace

std::array<double, 3> HoverLaw::inputs(const Measured& m, double dt) {
  const double ex = m.p[0] - x_ref_, ez = m.p[1] - z_ref_;
  integral_x_ += ex * dt;
  integral_z_ += ez * dt;
  const double ax = -kKpPos * ex - kKdPos * m.v[0] - kKiPos * integral_x_;
  const double az = -kKpPos * ez - kKdPos * m.v[1] - kKiPos * integral_z_;
  // -sin(theta1) u_t = m ax, -cos(theta1) u_t = m (az - g)
  const double ut = kMass * std::hypot(ax, kG - az);
  const double theta1_ref = std::atan2(-ax, kG - az);
  const double theta12 = m.theta1 + m.theta2, theta12_dot = m.theta1_dot + m.theta2_dot;
  const double tau =
      kArmInertia * (-kKpArm * (theta12 - theta12_ref_) - kKdArm * theta12_dot) + kLinkGravity * std::sin(theta12);
  // J1 theta1'' = dG_x u_t + u_r - tau
  const double ur = kJ1 * (-kKpAtt * (m.theta1 - theta1_ref) - kKdAtt * m.theta1_dot) - kDgX * ut + tau;
  return {ut, ur, tau};
}

}  // namespace hover
