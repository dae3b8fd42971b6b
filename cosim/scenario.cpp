#include "cosim/scenario.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cosim/vehicle_registry.h"

namespace aerocosim {

std::string joinWords(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// ---- the vehicle-free fields, shared by FieldReader and FieldWriter ----

template <typename V>
void visitFields(V& v, Rates& r) {
  v.field("plant_hz", r.plant_hz, Check::range(10.0, 100000.0));
  v.field("controller_hz", r.controller_hz, Check::positive());
  v.fieldUnless("reference_hz", r.reference_hz, 0.0, Check::nonNegative());
  v.fieldUnless("outer_hz", r.outer_hz, 0.0, Check::nonNegative());
}
template <typename V>
void visitFields(V& v, ControllerSetup& c) {
  v.field("processes", c.processes);
}
template <typename V>
void visitFields(V& v, IntegratorConfig& c) {
  v.field("method", c.method);
  v.field("rtol", c.rtol, Check::positive());
  v.field("atol", c.atol, Check::positive());
}
template <typename V>
void visitFields(V& v, LockstepConfig& l) {
  v.field("timeout_s", l.timeout_s, Check::positive());
  v.field("hang_after_s", l.hang_after_s, Check::range(0.2, 3600.0));
  v.field("logger_period_ticks", l.logger_period_ticks, Check::range(1, 100000));
  v.field("drop_one_in", l.drop_one_in, Check::range(0, 1000000000));
  v.field("receive_drop_one_in", l.receive_drop_one_in, Check::range(0, 1000000000));
}
template <typename V>
void visitFields(V& v, PlantPolicy& p) {
  v.field("on_bad_command", p.on_bad_command);
}
/// The run configuration, without the vehicle section (read separately, by its package).
template <typename V>
void visitRunFields(V& v, Scenario& s, bool with_run_id) {
  v.field("name", s.name);
  v.field("seed", s.seed);
  if (with_run_id) v.field("run_id", s.run_id, Check::nonNegative());
  v.field("duration_s", s.duration_s, Check::positive());  // bounded in validateRun
  v.section("rates", s.rates);
  v.field("controller_delay_ticks", s.controller_delay_ticks, Check::range(0, 1000));
  v.section("integrator", s.integrator);
  v.section("lockstep", s.lockstep);
  v.section("plant", s.plant);
  v.sectionIf(s.splitController(), "controller", s.controller);
}

namespace {

/// Longest run accepted [s]: a day of simulated time (a log of ~100 GB at 1 kHz).
constexpr double kMaxDurationS = 86400.0;
/// Largest scenario file accepted: real ones are a few kB; anything bigger is a mistake, and
/// reading it whole would take memory and time without end.
constexpr std::size_t kMaxScenarioBytes = 1 << 20;

void validateRun(const Scenario& s, const FieldReader& r) {
  for (unsigned char c : s.name)
    if (c < 0x20 || c == 0x7f) {
      char byte[8];
      std::snprintf(byte, sizeof(byte), "0x%02x", c);
      r.fail("name", std::string("holds the control character ") + byte +
                         "; a name is printable text (it names run directories and reports)");
    }
  if (s.seed > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
    r.fail("seed", "value " + std::to_string(s.seed) +
                       " is 2^63 or more; logs keep the seed as a signed 64-bit integer: give one below 2^63");
  if (s.duration_s > kMaxDurationS)
    r.fail("duration_s", "value " + std::to_string(s.duration_s) + " s is more than a day of simulated time (" +
                             std::to_string(kMaxDurationS) + " s); split the study into shorter runs");
  if (s.lockstep.timeout_s > 3600.0)
    r.fail("lockstep.timeout_s", "must be at most 3600 s (a stalled run should fail within the hour)");
  if (s.lockstep.hang_after_s >= s.lockstep.timeout_s)
    r.fail("lockstep.hang_after_s", "must be below lockstep.timeout_s (" + std::to_string(s.lockstep.timeout_s) +
                                        " s): a hung process is named before the others time out waiting for it");
  if (std::fabs(1e9 / s.rates.plant_hz - std::round(1e9 / s.rates.plant_hz)) > 1e-6)
    r.fail("rates.plant_hz", "the step must be a whole number of nanoseconds, e.g. 1000 or 2000");
  if (s.rates.controller_hz > s.rates.plant_hz) r.fail("rates.controller_hz", "cannot exceed rates.plant_hz");
  const double ctrl_period = s.rates.plant_hz / s.rates.controller_hz;
  if (std::fabs(ctrl_period - std::round(ctrl_period)) > 1e-9)
    r.fail("rates.controller_hz", "must divide rates.plant_hz (the controller acts on whole ticks)");
}

/// The rate of `rates:` a split controller's stage runs at (its ControllerStage::rate_key).
template <typename R>
auto& stageRateOf(R& rates, const ControllerStage& stage) {
  return stage.rate_key == "outer_hz" ? rates.outer_hz : rates.reference_hz;
}

/// controller.processes and the stage rates, once the vehicle is known: split needs a vehicle
/// with a first stage, and only that stage's rate key (filled in with controller_hz if absent).
void validateControllerSetup(Scenario& s, const Vehicle& vehicle, const FieldReader& r) {
  const std::optional<ControllerStage> stage = vehicle.controllerStage();
  for (const auto& [key, value] : {std::pair<std::string, double*>{"reference_hz", &s.rates.reference_hz},
                                   std::pair<std::string, double*>{"outer_hz", &s.rates.outer_hz}}) {
    const bool is_stage_key = s.splitController() && stage && stage->rate_key == key;
    if (*value != 0.0 && !is_stage_key) {
      if (!s.splitController())
        r.fail("rates." + key, "is the rate of a split controller's first stage; it needs controller.processes: split");
      r.fail("rates." + key, "is not a rate of " + vehicle.type() + "'s split controller" +
                                 (stage ? " (its " + stage->name + " runs at rates." + stage->rate_key + ")" : ""));
    }
  }
  if (!s.splitController()) return;
  if (!stage)
    r.fail("controller.processes",
           "split: the vehicle " + vehicle.type() +
               " has no controller in stages (split is for pvtol_arm and omni_mav); use single");
  double& hz = stageRateOf(s.rates, *stage);
  if (hz == 0.0) hz = s.rates.controller_hz;
  const std::string key = "rates." + stage->rate_key;
  if (hz > s.rates.plant_hz) r.fail(key, "cannot exceed rates.plant_hz");
  const double period = s.rates.plant_hz / hz;
  if (std::fabs(period - std::round(period)) > 1e-9)
    r.fail(key, "must divide rates.plant_hz (the " + stage->name + " acts on whole ticks), e.g. 25, 50, 100, 250, 500");
}

std::string knownTypes() {
  const auto types = vehicleTypes();
  return types.empty() ? "none (the program registered no vehicle)" : joinWords(types);
}

}  // namespace

int64_t Scenario::stepNanoseconds() const { return static_cast<int64_t>(std::llround(1e9 / rates.plant_hz)); }
int64_t Scenario::controllerPeriodTicks() const {
  return std::max<int64_t>(1, std::llround(rates.plant_hz / rates.controller_hz));
}

namespace {

/// A split scenario's stage (validateControllerSetup made sure its vehicle has one); nullopt: single.
std::optional<ControllerStage> stageOf(const Scenario& s) {
  return s.splitController() ? s.vehiclePackage().controllerStage() : std::nullopt;
}

}  // namespace

std::string Scenario::stageName() const {
  const auto stage = stageOf(*this);
  return stage ? stage->name : "";
}
double Scenario::stageRateHz() const {
  const auto stage = stageOf(*this);
  return stage ? stageRateOf(rates, *stage) : 0.0;
}
int64_t Scenario::stagePeriodTicks() const {
  const double hz = stageRateHz();
  return hz > 0.0 ? std::max<int64_t>(1, std::llround(rates.plant_hz / hz)) : 0;
}
int64_t Scenario::stageFirstTick() const {
  const auto stage = stageOf(*this);
  return stage ? stage->first_tick : 0;
}
std::vector<std::string> Scenario::participants() const {
  std::vector<std::string> p = {"sensor"};
  if (splitController()) p.push_back(stageName());
  p.insert(p.end(), {"controller", "logger"});
  return p;
}

int64_t Scenario::numTicks() const { return static_cast<int64_t>(std::llround(duration_s * rates.plant_hz)); }

const Vehicle& Scenario::vehiclePackage() const {
  const Vehicle* v = vehicle ? findVehicle(vehicle->type()) : nullptr;
  if (!v) throw std::logic_error("scenario " + name + ": vehicle type not registered");
  return *v;
}

Scenario parseScenario(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin + ": not valid YAML: " + e.what());
  }
  if (!root || root.IsNull())
    throw ScenarioError(origin +
                        ": the scenario is empty (no keys); start from one in scenarios/, e.g. "
                        "scenarios/rc_tracking.yaml");
  Scenario s;
  FieldReader top(root, "", origin);
  visitRunFields(top, s, true);
  validateRun(s, top);
  top.known("vehicle");
  FieldReader section = top.child("vehicle");
  if (!section.node() || section.node().IsNull() || !section.node()["type"])
    top.fail("vehicle.type", "missing; every scenario names its vehicle, one of: " + knownTypes());
  std::string type;
  section.field("type", type);
  const Vehicle* vehicle = findVehicle(type);
  if (!vehicle) section.failAt("type", "'" + type + "' is not a vehicle of this build; use one of: " + knownTypes());
  s.vehicle = vehicle->read(section, s);
  section.finish();
  validateControllerSetup(s, *vehicle, top);
  top.finish();
  return s;
}

Scenario loadScenarioFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError(path + ": is a directory, not a scenario file (give the path of a .yaml file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file (check the path)");
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes)
      throw ScenarioError(path + ": larger than " + std::to_string(kMaxScenarioBytes >> 20) +
                          " MB; a scenario is a few kB of YAML (is this the right file?)");
  }
  return parseScenario(text, path);
}

std::string dumpScenario(const Scenario& s, bool with_run_id, bool every_key) {
  Scenario copy = s;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  FieldWriter w(out, every_key);
  visitRunFields(w, copy, with_run_id && s.run_id != 0);
  out << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << s.vehicle->type();
  s.vehicle->write(w);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace aerocosim
