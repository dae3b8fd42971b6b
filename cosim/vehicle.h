#pragma once
/// @file
/// The vehicle seam (docs/architecture.md, docs/vehicles.md). The runtime
/// knows no vehicle: a vehicle package (vehicles/<type>/) implements these interfaces and
/// registers itself (cosim/vehicle_registry.h); the generic hosts then
///  - read and validate its scenario section (VehicleConfig),
///  - integrate its first-order plant model (PlantModel, plant/ with integrators/),
///  - sample its measurement map (MeasurementMap, sensors/),
///  - run its control laws (ControllerCore, controller/),
///  - analyse its logs (LogAnalyzer, tools/),
///  - tabulate its logs for export and reports (LogTabulator, cosim/log_tabulator.h).
/// In the spirit of Drake's System / Integrator split: the model computes derivatives, the
/// host owns the solver, the bus and the clock.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/tick_t.hpp"

#include "cosim/log_tabulator.h"
#include "cosim/named_state.h"
#include "cosim/yaml_fields.h"

namespace aerocosim {

struct Scenario;
class Publisher;
class Inbox;

/// A vehicle's validated scenario section, opaque to the runtime.
class VehicleConfig {
 public:
  virtual ~VehicleConfig() = default;
  /// The registry key (`vehicle.type`), e.g. "pvtol_arm".
  virtual std::string type() const = 0;
  /// What summaries call the run: a PVTOL case ("RC"), an omni design ("PJD2").
  virtual std::string variant() const = 0;
  /// Writes the section's fields back, every default filled in (`type` is written by the runtime).
  virtual void write(FieldWriter& w) const = 0;
};

/// A first-order plant model x' = f(x, u), u held over each plant step. The host integrates
/// it, applies the limits, and publishes fillState() every step.
class PlantModel {
 public:
  virtual ~PlantModel() = default;
  virtual int stateSize() const = 0;
  virtual int inputSize() const = 0;
  /// x(0) and the input held until the first command arrives.
  virtual void initialState(double* x, double* u) const = 0;
  /// x' = f(t, x, u). Called by the integrator: must not allocate.
  virtual void derivatives(double t, const double* x, const double* u, double* xdot) const = 0;
  /// The actuators' hard limits: u_applied from u_cmd, saturated[j] = 1 where they differ.
  /// Commands that are not finite are the host's business (never passed here).
  virtual void applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const = 0;
  /// After each step at time t: throws std::runtime_error naming the quantity if the state
  /// diverged; may project the state back onto its manifold or advance states that are not
  /// integrated (seeded noise); returns true if it changed x (the integrator restarts).
  virtual bool afterStep(double t, double* x) = 0;
  /// The truth message of state x under the held input (configuration, velocities, energies).
  virtual void fillState(const double* x, const double* u_applied, plant_state_t& m) const = 0;
  /// Names with units, e.g. "u_t[N]", for the run metadata.
  virtual std::vector<std::string> inputNames() const = 0;
  virtual std::vector<std::string> configurationNames() const = 0;
  virtual std::vector<std::string> velocityNames() const = 0;
  /// Names of plant_state_t.extra (vehicle diagnostics such as spring deflection).
  virtual std::vector<std::string> extraNames() const = 0;
  /// What the model did in afterStep (a grasp, the end of an impact): the plant host publishes
  /// each as an event on EVENT_PLANT at that tick. Default: nothing ever happens.
  struct Event {
    std::string kind, detail;
    double value = 0.0;
  };
  virtual std::vector<Event> takeEvents() { return {}; }
};

/// The sensors' measurement map: samples the truth at its own rates, with its seeded noise,
/// and publishes the vehicle's sensor messages.
class MeasurementMap {
 public:
  virtual ~MeasurementMap() = default;
  /// The fastest sensor [Hz]: the sensor host acts every plant_hz / fastest ticks.
  virtual double fastestRateHz() const = 0;
  /// At a sensor tick, with the truth of that tick.
  virtual void sample(const plant_state_t& truth, int64_t tick, int64_t sim_time_ns, Publisher& out) = 0;
};

/// What a controller core may do at a tick besides publishing.
struct ControllerContext {
  Publisher& out;
  /// Raises an event (EVENT_<controller>): kind, detail, value.
  std::function<void(const std::string&, const std::string&, double)> event;
};

/// A vehicle's control laws behind the controller host: subscribes to its measurement
/// channels, and at each controller tick publishes ACTUATOR_CMD (and references).
class ControllerCore {
 public:
  virtual ~ControllerCore() = default;
  virtual void subscribe(Inbox& inbox) = 0;
  virtual void act(const tick_t& tick, ControllerContext& ctx) = 0;
};

/// The vehicle part of `aerocosim analyze`: sees every logged message in log order and adds
/// its metrics (tracking errors, ...) to the run's JSON summary. Among them, for tables over
/// many runs (sweep): "headline", an array of {"name", "unit", "value"} in display order, and
/// "tracking_error_m", the one number that tells a stable run from an unstable one; for reports
/// that set runs side by side, "details" (optional, the same form): the vehicle's further figures.
/// A metric that cannot be computed is null and named in "failed_metrics" (reference_coverage.h).
class LogAnalyzer {
 public:
  virtual ~LogAnalyzer() = default;
  /// Each PLANT_STATE, decoded once by the generic analysis (and checked against RUN_META).
  virtual void onPlantState(const plant_state_t& state) = 0;
  /// Every other logged message, raw.
  virtual void onMessage(const std::string& channel, const void* data, int size) = 0;
  virtual void finish(nlohmann::json& metrics) = 0;
  /// A few lines for a terminal from the finished metrics.
  virtual std::string humanSummary(const nlohmann::json& metrics) const = 0;
};

/// The first stage of a controller split over two processes (controller.processes: split,
/// docs/controller_processes.md): the PVTOL's reference (trajectory or throw plan) feeding its
/// DFL law, the omni MAV's kinematic pose loop feeding its dynamic loop.
struct ControllerStage {
  std::string name;      ///< its participant name and executable (aerocosim-<name>): "reference", "outer"
  std::string rate_key;  ///< the key of `rates:` it runs at: "reference_hz", "outer_hz"
  /// The tick of its first action; it acts every period from there. A stage that needs
  /// measurements acts at tick 1, where the barrier first covers the sensors' samples of tick 0,
  /// so the law's first command (tick 2) comes as early as a single controller's.
  int64_t first_tick = 0;
};

/// A vehicle package's entry point.
class Vehicle {
 public:
  virtual ~Vehicle() = default;
  virtual std::string type() const = 0;
  virtual std::string description() const = 0;
  /// Declares its own channels and their message types to the bus checks (registerChannel<Msg>).
  virtual void declareChannels() const = 0;
  /// Reads and validates `vehicle:`; `run` holds the vehicle-free settings read before it
  /// (rates, duration) for the checks that involve both.
  virtual std::shared_ptr<const VehicleConfig> read(FieldReader& section, const Scenario& run) const = 0;
  virtual std::unique_ptr<PlantModel> makePlant(const Scenario& s) const = 0;
  virtual std::unique_ptr<MeasurementMap> makeSensors(const Scenario& s) const = 0;
  /// The controller (split: the law alone, fed by the stage's messages).
  virtual std::unique_ptr<ControllerCore> makeController(const Scenario& s) const = 0;
  /// Split controllers: what the first stage is (nullopt: the vehicle has none), and its core.
  virtual std::optional<ControllerStage> controllerStage() const { return std::nullopt; }
  virtual std::unique_ptr<ControllerCore> makeControllerStage(const Scenario& s) const {
    (void)s;
    return nullptr;
  }
  virtual std::unique_ptr<LogAnalyzer> makeAnalyzer(const Scenario& s) const = 0;
  virtual std::unique_ptr<LogTabulator> makeTabulator(const Scenario& s) const = 0;
  /// For a person watching the bus (lcm-spy): the typed message with named fields the plant
  /// publishes every plant_hz / named_hz ticks (cosim/named_state.h), subscribed on `inbox` to
  /// what its errors need (the reference, the set-point). nullptr: the vehicle has none.
  virtual std::unique_ptr<NamedState> makeNamedState(const Scenario& s, Inbox& inbox) const {
    (void)s, (void)inbox;
    return nullptr;
  }
};

}  // namespace aerocosim
