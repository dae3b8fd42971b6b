#pragma once
/// @file
/// A scenario: the vehicle-free run configuration (name, seed, duration, rates, integrator,
/// lockstep) plus the vehicle's own section, read and validated by the vehicle package
/// named in `vehicle.type`. Loaded from YAML with every key validated; written back
/// "resolved" (all defaults filled in) so every process of a run reads the same text.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/integration_method.h"
#include "cosim/vehicle.h"
#include "cosim/yaml_fields.h"

namespace aerocosim {

struct Rates {
  double plant_hz = 1000.0;      ///< plant step = communication step
  double controller_hz = 500.0;  ///< the controller acts every plant_hz / controller_hz ticks
  /// controller.processes: split only (0 otherwise): the rate of the controller's first stage,
  /// the key its vehicle names (ControllerStage::rate_key): the reference process of the PVTOL
  /// (reference_hz), the omni MAV's outer loop (outer_hz). Resolved to controller_hz if not given.
  double reference_hz = 0.0;
  double outer_hz = 0.0;
};

/// How the controller runs (docs/controller_processes.md): one process (the law evaluates its
/// own reference), or split into the vehicle's first stage and the law, each a process.
enum class ControllerProcesses { Single, Split };

struct ControllerSetup {
  ControllerProcesses processes = ControllerProcesses::Single;
};

struct IntegratorConfig {
  /// fixed step: erk8 (Fehlberg 13-7-8), erk4 (Zonneveld 5-3-4 = classical RK4), rk6 (Butcher
  /// 7-stage); or cvode (BDF); integrators/ode_integrator.h
  IntegrationMethod method = IntegrationMethod::Erk8;
  double rtol = 1e-10;  ///< cvode only
  double atol = 1e-12;  ///< cvode only
};

struct LockstepConfig {
  double timeout_s = 20.0;  ///< wall time a participant may take before the run fails
  /// Wall time a process may go without progress (no heartbeat from its loop: a busy loop, a
  /// blocked call) before the launcher stops the run naming it; must be below timeout_s.
  double hang_after_s = 10.0;
  int64_t logger_period_ticks = 10;  ///< the logger confirms what it has written every N ticks
  int64_t drop_one_in = 0;           ///< fault injection: every publisher drops 1 message in N (0 = off)
  int64_t receive_drop_one_in = 0;   ///< fault injection: every receiver loses 1 datagram in N (0 = off)
};

/// What the plant does with a command that is not finite or not of the model's input size:
/// hold keeps the last valid command (counted, one fault event), stop ends the run at the next
/// tick with a fault event, the log complete up to there and the run marked failed.
enum class BadCommandPolicy { Hold, Stop };

/// The plant host's policies (any vehicle).
struct PlantPolicy {
  BadCommandPolicy on_bad_command = BadCommandPolicy::Hold;
};

template <>
struct TextValue<IntegrationMethod> {
  static bool parse(const std::string& s, IntegrationMethod& out) { return parseIntegrationMethod(s, out); }
  static std::string print(IntegrationMethod m) { return methodName(m); }
  static const char* allowed() { return "erk8, erk4, rk6, cvode"; }
};

template <>
struct TextValue<ControllerProcesses> {
  static bool parse(const std::string& s, ControllerProcesses& out) {
    if (s == "single")
      out = ControllerProcesses::Single;
    else if (s == "split")
      out = ControllerProcesses::Split;
    else
      return false;
    return true;
  }
  static std::string print(ControllerProcesses p) { return p == ControllerProcesses::Split ? "split" : "single"; }
  static const char* allowed() { return "single, split"; }
};

template <>
struct TextValue<BadCommandPolicy> {
  static bool parse(const std::string& s, BadCommandPolicy& out) {
    if (s == "hold")
      out = BadCommandPolicy::Hold;
    else if (s == "stop")
      out = BadCommandPolicy::Stop;
    else
      return false;
    return true;
  }
  static std::string print(BadCommandPolicy p) { return p == BadCommandPolicy::Stop ? "stop" : "hold"; }
  static const char* allowed() { return "hold, stop"; }
};

struct Scenario {
  std::string name = "unnamed";
  uint64_t seed = 1;
  /// Unique per launch (set by `aerocosim run`), so twin launches on one bus keep apart;
  /// 0: not assigned (then the id is the hash of the scenario, see run_identity.h).
  int64_t run_id = 0;
  double duration_s = 10.0;
  Rates rates;
  int64_t controller_delay_ticks = 1;  ///< a command computed at tick k is applied from tick k + delay
  IntegratorConfig integrator;
  LockstepConfig lockstep;
  PlantPolicy plant;
  /// Written in the resolved text only when split (a single run's text is what it always was).
  ControllerSetup controller;
  std::shared_ptr<const VehicleConfig> vehicle;  ///< never null after parsing

  double stepSeconds() const { return 1.0 / rates.plant_hz; }
  /// Plant ticks between two controller actions (a whole number >= 1: the scenario checks it).
  int64_t controllerPeriodTicks() const;
  int64_t stepNanoseconds() const;
  bool splitController() const { return controller.processes == ControllerProcesses::Split; }
  /// Split: the first stage's name ("reference", "outer"; its participant and executable), its
  /// rate and its period in plant ticks. Single: "", 0, 0.
  std::string stageName() const;
  double stageRateHz() const;
  int64_t stagePeriodTicks() const;
  int64_t stageFirstTick() const;
  /// Who the plant waits for: sensor, the stage (split), controller, logger.
  std::vector<std::string> participants() const;
  int64_t numTicks() const;
  /// The vehicle package of this scenario (from the registry).
  const Vehicle& vehiclePackage() const;
  /// The vehicle section as its own type; throws std::logic_error if it is another vehicle's.
  template <typename C>
  const C& vehicleAs() const {
    const auto* c = dynamic_cast<const C*>(vehicle.get());
    if (!c) throw std::logic_error("scenario " + name + ": the vehicle section is not of the expected vehicle");
    return *c;
  }
};

/// Reads and validates a scenario file; throws ScenarioError naming file, key and fix.
Scenario loadScenarioFile(const std::string& path);
/// Same from text; `origin` names the source in error messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& origin);
/// The resolved scenario: every key with its value, parseable by parseScenario.
/// with_run_id false leaves the launch's run id out (the scenario as such, for hashes).
/// every_key: also the keys left out at their defaults (a single controller's `controller:` and
/// stage rates), for `--set` and sweep axes to find; never what a run writes or hashes.
std::string dumpScenario(const Scenario& s, bool with_run_id = true, bool every_key = false);

}  // namespace aerocosim
