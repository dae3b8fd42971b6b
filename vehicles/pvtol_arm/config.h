#pragma once
/// @file
/// The `vehicle:` section of a PVTOL aerial-manipulator scenario (vehicle.type pvtol_arm):
/// case, nominal parameters (Table III), actuator limits, Table IV deviations and noise,
/// sensor rates, the DFL controller and the composite trajectory of the flat outputs.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "controller/common/outer_loop.h"
#include "controller/pvtol_arm/composite_trajectory.h"
#include "controller/pvtol_arm/flat_output_plan.h"
#include "cosim/scenario.h"
#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

/// Table IV deviations of the true plant from the nominal parameters. Each one is drawn
/// (seeded) uniformly in [-value, +value]; a relative one scales the nominal value.
struct Deviations {
  bool enabled = false;
  double mass_pct = 2.0;
  double inertia_pct = 10.0;
  Eigen::Vector2d d2_m{0.0, 0.01};
  Eigen::Vector2d dG_m{0.0, 0.01};
  double stiffness_pct = 0.0;
};

/// Table IV noise, 3-sigma values of zero-mean Gaussian noise.
struct Noise {
  bool enabled = false;
  double position_m = 0.01;
  double velocity_mps = 0.02;
  double theta1_rad = 0.01;
  double theta1_dot_radps = 0.02;
  double joint_rad = 0.001;
  double joint_dot_radps = 0.002;
};

/// Rates of the PVTOL's sensors (Sec. VIII-B: camera + IMU 30 Hz, IMU and encoders 500 Hz).
struct SensorRates {
  double position_hz = 30.0;
  double attitude_hz = 500.0;
  double joint_hz = 500.0;
};

struct ControllerConfig {
  /// rc_dfl (Prop. 2), rg_dfl (Prop. 1), ec_dfl (Prop. 4), eg_dfl (Prop. 3); default: the case's own
  std::string type = "rc_dfl";
  ChannelGains x_m{5.0, true};
  ChannelGains z_m{5.0, true};
  ChannelGains theta12{10.0, true};
  double thrust_guard_n = 0.5;   ///< |u_t| used in the decoupling inverse is kept above this (u_t -> 0)
  double compensator_Jr = 0.01;  ///< [kg m^2] eg_dfl: inertia J_r of the dynamic compensator (54)
  double compensator_kr = 2.0;   ///< [Nm/rad] eg_dfl: stiffness k_r of the dynamic compensator (54)
};

/// Aerial grasping (the PVTOL paper, Sec. VIII-C): at t_g the end effector takes a resting point
/// object; the plant switches to the link carrying it and applies the impact force over T_i
/// (models/pvtol_arm/grasp.h). Both times are multiples of the plant step, so no
/// integrator step straddles a switch.
struct Grasp {
  bool enabled = false;
  double t_g_s = 2.67;          ///< [s] grasp instant (the arm at its largest swing, Sec. VIII-C)
  double object_mass_kg = 0.5;  ///< [kg] m_o
  double impact_time_s = 0.01;  ///< [s] T_i, over which the impact force acts
  /// The controller's law switches to the grasped model for the commands acting from t_g on
  /// (the "known mass" runs of Sec. VIII-C); otherwise it keeps the empty-handed model.
  bool controller_knows_mass = true;
};

/// Aerial throwing (the PVTOL paper, Sec. VIII-D): the reference is a plan written by `aerocosim plan
/// throw` (its trajectory.json); the end effector holds the plan's object from the start and
/// lets go at the plan's t_L, after which the plant flies it ballistically to the plan's ground
/// height z_g (events release, landing).
struct Throw {
  bool enabled = false;
  /// trajectory.json of a plan (relative paths from the scenario file's folder), or the plan's
  /// JSON text itself: once loaded, the text (the resolved scenario carries the plan).
  std::string plan;
  /// The law models the object until t_L (then the empty-handed arm); otherwise never.
  bool controller_knows_mass = true;
  std::shared_ptr<const FlatOutputPlan> loaded;  ///< the plan read (not a field)
};

class Config : public VehicleConfig {
 public:
  static constexpr const char* kType = "pvtol_arm";

  Case plant_case = Case::RC;
  Params params;  ///< nominal parameters (Table III); the controller knows only these
  ActuatorLimits limits;
  Deviations deviations;
  Noise noise;
  SensorRates sensor_rates;
  ControllerConfig controller;
  TrajectoryConfig trajectory;
  Grasp grasp;
  Throw throwing;

  std::string type() const override { return kType; }
  std::string variant() const override { return caseName(plant_case); }
  void write(FieldWriter& w) const override;

  /// The case whose model the controller's law is derived for (rc_dfl -> RC, ...).
  Case controllerCase() const;
  /// Whether the reference is of the system CoM p_c (RG, EG laws) rather than of P_M.
  bool referenceIsCenterOfMass() const { return !isCoinciding(controllerCase()); }

  /// Reads and validates the section (the case first: it decides the defaults).
  static std::shared_ptr<const Config> read(FieldReader& section, const Scenario& run);
};

/// The PVTOL section of a scenario (throws std::logic_error for another vehicle's).
inline const Config& configOf(const Scenario& s) { return s.vehicleAs<Config>(); }

}  // namespace aerocosim::pvtol_arm

namespace aerocosim {

template <>
struct TextValue<pvtol_arm::Case> {
  static bool parse(const std::string& s, pvtol_arm::Case& out) { return pvtol_arm::parseCase(s, out); }
  static std::string print(pvtol_arm::Case c) { return pvtol_arm::caseName(c); }
  static const char* allowed() { return "RC, RG, EC, EG"; }
};

}  // namespace aerocosim
