#pragma once
/// @file
/// Parameters of the planar quadrotor: the PVTOL body of B. Yüksel, A. Franchi, "PVTOL Aerial
/// Manipulators with a Rigid or an Elastic Joint: Analysis, Control, and Comparison", 2016,
/// HAL hal-01388462 (the PVTOL paper), without its arm. Mass, inertia and actuator limits are
/// the PVTOL body's of that paper's Table III (the values models/pvtol_arm/ holds as m1, J1 and
/// ActuatorLimits); nothing here depends on the arm.

namespace aerocosim::planar_quadrotor {

/// The physical parameters (the Model of Model/Data): a rigid body in the vertical x-z plane.
struct Params {
  double m = 1.00;   ///< [kg] body mass (Table III, m1)
  double J = 0.028;  ///< [kg m^2] body inertia about the plane's normal (Table III, J1)
  double g = 9.81;   ///< [m/s^2] gravity, +z (NED, z down)
};

/// The actuators' hard limits (Table III's thrust and PVTOL torque bounds).
struct Limits {
  double thrust_min_n = 0.1;   ///< [N] propellers only push
  double thrust_max_n = 28.0;  ///< [N]
  double torque_max_nm = 3.0;  ///< [N m] |u_r|
};

}  // namespace aerocosim::planar_quadrotor
