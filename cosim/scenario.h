#pragma once
/// @file
/// A scenario: everything a run needs (vehicle, case, deviations, noise, rates, controller,
/// trajectory, duration, seed). Loaded from YAML with every key validated; written back
/// "resolved" (all defaults filled in) so every process of a run reads the same text.

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/pvtol_arm/pvtol_arm_params.h"

namespace aerocosim {

/// Bad scenario input; the message names the file, the key and the fix.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

struct Rates {
  double plant_hz = 1000.0;
  double position_hz = 30.0;
  double attitude_hz = 500.0;
  double joint_hz = 500.0;
  double controller_hz = 500.0;
};

struct IntegratorConfig {
  std::string method = "erk8";  ///< "erk8" (ARKODE ERK, Fehlberg 13-7-8, fixed step) or "cvode" (BDF)
  double rtol = 1e-10;          ///< cvode only
  double atol = 1e-12;          ///< cvode only
};

/// Outer loop (98) per flat output: every root of the error polynomial at -pole_radps
/// (see controller/outer_loop.h; its degree is the channel's relative degree, +1 with the integral).
struct ChannelGains {
  double pole_radps = 5.0;   ///< all closed-loop poles placed at -pole_radps
  bool integral = true;      ///< add the integral term of Sec. VIII-A (5 poles instead of 4)
};

struct ControllerConfig {
  /// rc_dfl (Prop. 2), rg_dfl (Prop. 1), ec_dfl (Prop. 4), eg_dfl (Prop. 3); default: the case's own
  std::string type = "rc_dfl";
  ChannelGains x_m{5.0, true};
  ChannelGains z_m{5.0, true};
  ChannelGains theta12{10.0, true};
  int64_t delay_ticks = 1;      ///< a command computed at tick k is applied from tick k + delay
  double thrust_guard_n = 0.5;  ///< |u_t| used in the decoupling inverse is kept above this (u_t -> 0)
  double compensator_Jr = 0.01; ///< [kg m^2] eg_dfl: inertia J_r of the dynamic compensator (54)
  double compensator_kr = 2.0;  ///< [Nm/rad] eg_dfl: stiffness k_r of the dynamic compensator (54)
};

/// A rest-to-rest move of one flat output, smooth to the 4th derivative (9th-order polynomial).
struct TrajectoryMove {
  std::string output = "x_m";  ///< x_m, z_m or theta12
  double t0_s = 0.0;
  double t1_s = 1.0;
  double delta = 0.0;          ///< [m or rad] change of the output over the move
};

/// A sine on one flat output, faded in and out smoothly (C^4 windows).
struct TrajectorySine {
  std::string output = "theta12";
  double t0_s = 0.0;
  double t1_s = 1.0;
  double amplitude = 0.0;      ///< [m or rad]
  double frequency_hz = 1.0;
  double fade_s = 0.5;
};

/// Composite trajectory of the flat outputs y = [x_m z_m theta12]: start + moves + sines.
struct TrajectoryConfig {
  Eigen::Vector3d start{0.0, -1.0, 0.0};
  std::vector<TrajectoryMove> moves;
  std::vector<TrajectorySine> sines;
};

struct LockstepConfig {
  double timeout_s = 20.0;         ///< wall time a participant may take before the run fails
  int64_t logger_period_ticks = 10; ///< the logger confirms what it has written every N ticks
  int64_t drop_one_in = 0;          ///< fault injection: every publisher drops 1 message in N (0 = off)
  int64_t receive_drop_one_in = 0;  ///< fault injection: every receiver loses 1 datagram in N (0 = off)
};

struct Scenario {
  std::string name = "unnamed";
  PvtolCase plant_case = PvtolCase::RC;
  uint64_t seed = 1;
  double duration_s = 10.0;
  PvtolArmParams vehicle;          ///< nominal parameters (Table III); the controller knows only these
  ActuatorLimits limits;
  Deviations deviations;
  Noise noise;
  Rates rates;
  IntegratorConfig integrator;
  ControllerConfig controller;
  TrajectoryConfig trajectory;
  LockstepConfig lockstep;

  double stepSeconds() const { return 1.0 / rates.plant_hz; }
  int64_t stepNanoseconds() const;
  int64_t numTicks() const;
};

/// The case whose model the controller's law is derived for (rc_dfl -> RC, ...).
PvtolCase controllerCase(const Scenario& s);
/// Whether the reference is of the system CoM p_c (RG, EG laws) rather than of P_M.
bool referenceIsCenterOfMass(const Scenario& s);

/// Reads and validates a scenario file; throws ScenarioError naming file, key and fix.
Scenario loadScenarioFile(const std::string& path);
/// Same from text; `origin` names the source in error messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& origin);
/// The resolved scenario: every key with its value, parseable by parseScenario.
std::string dumpScenario(const Scenario& s);

}  // namespace aerocosim
