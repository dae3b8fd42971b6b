#pragma once
/// @file
/// A hover law for the PVTOL aerial manipulator with a rigid joint at the PVTOL's centre of mass
/// (case RC), in the simplest form that holds it: a PID on the position of the joint point P_M
/// gives the acceleration the thrust must produce, which sets the thrust and the PVTOL angle
/// theta1 to aim it; a PD on theta1 gives the PVTOL torque, a PD with gravity compensation on the
/// link angle theta12 the motor torque. Pure math: no bus, no clock. The same law as the Java and
/// Python examples (examples/java/HoverLaw.java, examples/python/hover_law.py).
///
/// Conventions (docs/equations.md): plane x-z, NED (z down, gravity +z); thrust -u_t z1 at P_G,
/// so with R(theta1) = [[c, s], [-s, c]] it accelerates the vehicle by (-sin theta1, -cos theta1)
/// u_t / m. Nominal parameters of Table III of B. Yüksel, A. Franchi, "PVTOL Aerial Manipulators
/// with a Rigid or an Elastic Joint: Analysis, Control, and Comparison", 2016, HAL hal-01388462.

#include <array>

namespace hover {

struct Measured {
  double p[2], v[2];          ///< P_M position and velocity [m, m/s] (NED)
  double theta1, theta1_dot;  ///< PVTOL angle and rate [rad, rad/s]
  double theta2, theta2_dot;  ///< link angle and rate relative to the PVTOL [rad, rad/s]
};

class HoverLaw {
 public:
  /// The set-point: P_M at (x, z) [m] and the link at theta12 [rad], at rest.
  HoverLaw(double x, double z, double theta12) : x_ref_(x), z_ref_(z), theta12_ref_(theta12) {}
  /// [u_t (N), u_r (Nm), tau (Nm)]; dt [s]: the time since the last call (for the integral).
  std::array<double, 3> inputs(const Measured& m, double dt);
  double xRef() const { return x_ref_; }
  double zRef() const { return z_ref_; }
  double theta12Ref() const { return theta12_ref_; }

 private:
  double x_ref_, z_ref_, theta12_ref_;
  double integral_x_ = 0.0, integral_z_ = 0.0;
};

}  // namespace hover
