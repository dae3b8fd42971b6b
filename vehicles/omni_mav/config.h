#pragma once
/// @file
/// The `vehicle:` section of an omnidirectional-MAV scenario (vehicle.type omni_mav, paper
/// 001): design (PJD1, PJD2), nominal parameters (Table II), the true plant's deviations
/// (Sec. V: every parameter +5 %), the actuator noise (27), the initial state, the sensors,
/// the controller gains (Sec. V) and the set-point phases.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cosim/scenario.h"
#include "models/omni_mav/params.h"

namespace aerocosim::omni_mav {

/// The true plant: every parameter of Table II scaled by (1 + pct/100) (Sec. V: +5 %).
struct Deviations {
  bool enabled = false;
  double pct = 5.0;
};

/// Low-pass filtered Gaussian actuator noise (27): beta' = -k beta + mu, mu ~ N(0, l^2 I),
/// added to the six inputs (f [N], u_v [rad/s]); seeded (stream "plant.actuator_noise").
///
/// (27) does not say what mu is in time, and the two readings differ by 1/sqrt(step):
///  - per_step (default): a fresh mu ~ N(0, l^2 I) each plant step, held over it (how (27) is
///    simulated with a per-step random draw); stationary std of beta = l sqrt(step / 2k)
///    = 3.3e-4 at 1 kHz (l = 0.1, k = 45).
///  - white: mu is white noise of intensity l^2; std of beta = l / sqrt(2k) = 0.0105.
/// Under `white` the paper's law at its Sec. V gains amplifies the thrust noise far beyond what
/// Fig. 3 shows: the closed loop linearized at the 60 deg attitude gives a stationary attitude
/// std of 3.7 deg, thrust commands of +-7 N std and servo angles of 23 deg std (`aerocosim model
/// closed-loop --design PJD2 --rpy 0,60,0 --noise white`), and the simulation agrees (negative
/// thrusts, propellers wandering 12 deg). Fig. 3's convergence fits the per_step reading, where all of that is 1/31.6
/// as large.
enum class NoiseReading { PerStep, White };

struct ActuatorNoise {
  bool enabled = false;
  double l = 0.1;
  double k = 45.0;  ///< [1/s]
  NoiseReading mu = NoiseReading::PerStep;
};

/// Where the plant starts. Attitude R = Rx(r) Ry(p) Rz(y) of rpy_deg as in Sec. V.
struct InitialState {
  Eigen::Vector3d p{0.0, 0.0, 0.0};        ///< [m] base CoM, world
  Eigen::Vector3d rpy_deg{0.0, 0.0, 0.0};  ///< [deg] R = Rx(rpy[0]) Ry(rpy[1]) Rz(rpy[2])
  double q_t_rad = 0.0;                    ///< every passive joint angle
  double q_t_dot_radps = 0.0;              ///< every passive joint rate
  double q5_rad = 0.0;                     ///< both servo angles
  /// Initial thrusts as a multiple of PJD2's equilibrium thrust f_e = fbar each (49) (Sec. V: 1.05).
  double thrust_scale = 1.05;
};

/// Actuator hard limits. The paper bounds nothing, and the exact inverse of its Sec. V
/// transients asks for negative thrust (about -11 N) and servo rates of tens of rad/s; the
/// defaults are wide enough for that (a reversible-propeller reading of the paper). Set
/// thrust_min_n: 0 for propellers that only push.
struct Limits {
  double thrust_min_n = -60.0;          ///< [N] each
  double thrust_max_n = 60.0;           ///< [N] each
  double servo_rate_max_radps = 500.0;  ///< [rad/s] |u_v| each
};

struct SensorRates {
  double position_hz = 30.0;   ///< camera + IMU position / velocity
  double attitude_hz = 500.0;  ///< IMU attitude and gyro
  double joints_hz = 500.0;    ///< encoders
};

/// 3-sigma values of zero-mean Gaussian sensor noise (the PVTOL's Table IV values).
struct SensorNoise {
  bool enabled = false;
  double position_m = 0.01;
  double velocity_mps = 0.02;
  double attitude_rad = 0.01;
  double angular_rate_radps = 0.02;
  double joint_rad = 0.001;
  double joint_rate_radps = 0.002;
};

/// Gains of Sec. V (each the diagonal of a 6x6 matrix).
struct ControllerConfig {
  double kp = 0.1;       ///< K_p of the kinematic controller (92)
  double kd = 5.5576;    ///< Kbar_d of (20)
  double ka = 14.9433;   ///< Kbar_a of (20)
  double ki = 60.0;      ///< K_I of (108)
  bool integral = true;  ///< use (108)
  /// Estimate the model mismatch of zeta_2 and of the joints' accelerations and add it to the law
  /// (docs/omni_controller.md). Not in the paper: false runs its controller as printed.
  bool disturbance_observer = true;
  double guard_f5_min_n = 0.2;    ///< singularity guard: tilted propeller's thrust below this [N]
  double guard_rcond_min = 1e-5;  ///< ... or D2's reciprocal condition number below this
};

/// One constant set-point of the base pose from t0_s on (until the next phase).
struct Phase {
  double t0_s = 0.0;
  Eigen::Vector3d p{0.0, 0.0, 0.0};        ///< [m]
  Eigen::Vector3d rpy_deg{0.0, 0.0, 0.0};  ///< [deg] R = Rx Ry Rz as above
};

class Config : public VehicleConfig {
 public:
  static constexpr const char* kType = "omni_mav";

  Design design = Design::PJD2;
  Params params;
  Limits limits;
  Deviations deviations;
  ActuatorNoise actuator_noise;
  InitialState initial;
  SensorRates sensor_rates;
  SensorNoise noise;
  ControllerConfig controller;
  std::vector<Phase> phases;  ///< at least one; the first starts at 0

  std::string type() const override { return kType; }
  std::string variant() const override { return omni_mav::designName(design); }
  void write(FieldWriter& w) const override;

  static std::shared_ptr<const Config> read(FieldReader& section, const Scenario& run);
  /// Index of the phase in force at time t [s].
  int phaseAt(double t) const;
};

/// R = Rx(r) Ry(p) Rz(y) of angles in degrees (the Sec. V convention).
Eigen::Matrix3d rotationXyzDeg(const Eigen::Vector3d& rpy_deg);

inline const Config& configOf(const Scenario& s) { return s.vehicleAs<Config>(); }

/// The true plant's parameters (deviations applied).
Params trueParameters(const Config& c);

/// Sets parameters from NAME=VALUE texts (the keys of a scenario's vehicle.params, with their
/// checks): the model probes' --param, for design studies. Throws std::invalid_argument naming
/// the text and the fix.
void overrideParams(Params& p, const std::vector<std::string>& name_is_value);

}  // namespace aerocosim::omni_mav

namespace aerocosim {

template <>
struct TextValue<omni_mav::Design> {
  static bool parse(const std::string& s, omni_mav::Design& out) { return omni_mav::parseDesign(s, out); }
  static std::string print(omni_mav::Design d) { return omni_mav::designName(d); }
  static const char* allowed() { return "PJD1, PJD2"; }
};

template <>
struct TextValue<omni_mav::NoiseReading> {
  static bool parse(const std::string& s, omni_mav::NoiseReading& out) {
    if (s == "per_step")
      out = omni_mav::NoiseReading::PerStep;
    else if (s == "white")
      out = omni_mav::NoiseReading::White;
    else
      return false;
    return true;
  }
  static std::string print(omni_mav::NoiseReading r) {
    return r == omni_mav::NoiseReading::PerStep ? "per_step" : "white";
  }
  static const char* allowed() { return "per_step, white"; }
};

}  // namespace aerocosim
