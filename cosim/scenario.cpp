#include "cosim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace aerocosim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Allowed values of a field.
struct Check {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;  ///< value must be > lo (not >=)
  std::vector<std::string> choices;

  static Check positive() { Check c; c.lo = 0.0; c.lo_open = true; return c; }
  static Check nonNegative() { Check c; c.lo = 0.0; return c; }
  static Check range(double lo, double hi) { Check c; c.lo = lo; c.hi = hi; return c; }
  static Check oneOf(std::vector<std::string> v) { Check c; c.choices = std::move(v); return c; }
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// Reads fields from a YAML map, validating each and rejecting keys nobody asked for.
class Reader {
 public:
  Reader(YAML::Node node, std::string path, const std::string& origin)
      : node_(std::move(node)), path_(std::move(path)), origin_(origin) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(path_.empty() ? "top level" : path_, "must be a mapping of keys");
  }

  template <typename T>
  void field(const char* key, T& value, const Check& check = {}) {
    known_.push_back(key);
    const YAML::Node v = node_ ? node_[key] : YAML::Node();
    if (!v || v.IsNull()) return;  // keep the default
    read(v, keyPath(key), value, check);
  }

  template <typename S>
  void section(const char* key, S& s) {
    known_.push_back(key);
    Reader sub(node_ ? node_[key] : YAML::Node(), keyPath(key), origin_);
    visitFields(sub, s);
    sub.finish();
  }

  template <typename S>
  void list(const char* key, std::vector<S>& items) {
    known_.push_back(key);
    const YAML::Node v = node_ ? node_[key] : YAML::Node();
    if (!v || v.IsNull()) return;
    if (!v.IsSequence()) fail(keyPath(key), "must be a list");
    items.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      S item;
      Reader sub(v[i], keyPath(key) + "[" + std::to_string(i) + "]", origin_);
      visitFields(sub, item);
      sub.finish();
      items.push_back(item);
    }
  }

  void finish() {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      bool found = false;
      for (const auto& n : known_) found = found || n == k;
      if (!found) fail(keyPath(k), "unknown key; known keys here: " + join(known_));
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(origin_ + ": " + key + ": " + what);
  }

 private:
  std::string keyPath(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  void checkNumber(const std::string& key, double x, const Check& c) const {
    if (!std::isfinite(x)) fail(key, "must be a finite number");
    const bool below = c.lo_open ? !(x > c.lo) : x < c.lo;
    if (below || x > c.hi) {
      std::ostringstream msg;
      msg << "value " << x << " is out of range; it must be " << (c.lo_open ? "> " : ">= ") << c.lo;
      if (c.hi < kInf) msg << " and <= " << c.hi;
      fail(key, msg.str());
    }
  }
  template <typename T>
  T scalar(const YAML::Node& v, const std::string& key, const char* what) const {
    if (!v.IsScalar()) fail(key, std::string("must be ") + what);
    try {
      return v.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "'" + v.Scalar() + "' is not " + what);
    }
  }
  void read(const YAML::Node& v, const std::string& key, double& out, const Check& c) const {
    out = scalar<double>(v, key, "a number");
    checkNumber(key, out, c);
  }
  void read(const YAML::Node& v, const std::string& key, int64_t& out, const Check& c) const {
    out = scalar<int64_t>(v, key, "an integer");
    checkNumber(key, static_cast<double>(out), c);
  }
  void read(const YAML::Node& v, const std::string& key, uint64_t& out, const Check&) const {
    if (v.IsScalar() && !v.Scalar().empty() && v.Scalar()[0] == '-') fail(key, "must be a non-negative integer");
    out = scalar<uint64_t>(v, key, "a non-negative integer");
  }
  void read(const YAML::Node& v, const std::string& key, bool& out, const Check&) const {
    out = scalar<bool>(v, key, "true or false");
  }
  void read(const YAML::Node& v, const std::string& key, std::string& out, const Check& c) const {
    out = scalar<std::string>(v, key, "a string");
    if (!c.choices.empty()) {
      bool ok = false;
      for (const auto& ch : c.choices) ok = ok || ch == out;
      if (!ok) fail(key, "'" + out + "' is not allowed; use one of: " + join(c.choices));
    }
  }
  void read(const YAML::Node& v, const std::string& key, PvtolCase& out, const Check&) const {
    const std::string s = scalar<std::string>(v, key, "a case name");
    if (!parseCase(s, out)) fail(key, "'" + s + "' is not a case; use one of: RC, RG, EC, EG");
  }
  template <int N>
  void read(const YAML::Node& v, const std::string& key, Eigen::Matrix<double, N, 1>& out, const Check& c) const {
    if (!v.IsSequence() || v.size() != static_cast<std::size_t>(N))
      fail(key, "must be a list of " + std::to_string(N) + " numbers, e.g. [" + (N == 2 ? "0, 0.2" : "0, -1, 0") + "]");
    for (int i = 0; i < N; ++i) read(v[i], key + "[" + std::to_string(i) + "]", out[i], c);
  }

  YAML::Node node_;
  std::string path_;
  const std::string& origin_;
  std::vector<std::string> known_;
};

/// Writes the same fields back, in the same order.
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}
  template <typename T>
  void field(const char* key, const T& value, const Check& = {}) {
    out_ << YAML::Key << key << YAML::Value;
    write(value);
  }
  template <typename S>
  void section(const char* key, S& s) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    visitFields(*this, s);
    out_ << YAML::EndMap;
  }
  template <typename S>
  void list(const char* key, std::vector<S>& items) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (auto& item : items) {
      out_ << YAML::BeginMap;
      visitFields(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  void write(double x) { out_ << x; }
  void write(int64_t x) { out_ << x; }
  void write(uint64_t x) { out_ << x; }
  void write(bool x) { out_ << x; }
  void write(const std::string& x) { out_ << x; }
  void write(PvtolCase c) { out_ << caseName(c); }
  template <int N>
  void write(const Eigen::Matrix<double, N, 1>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < N; ++i) out_ << v[i];
    out_ << YAML::EndSeq;
  }
  YAML::Emitter& out_;
};

// ---- the one list of scenario fields, shared by Reader and Writer ----

template <typename V> void visitFields(V& v, PvtolArmParams& p) {
  v.field("m1", p.m1, Check::positive());
  v.field("mm", p.mm, Check::positive());
  v.field("m2", p.m2, Check::positive());
  v.field("J1", p.J1, Check::positive());
  v.field("Jm", p.Jm, Check::positive());
  v.field("J2", p.J2, Check::positive());
  v.field("d1", p.d1);
  v.field("d2", p.d2);
  v.field("de", p.de);
  v.field("dG", p.dG);
  v.field("ke", p.ke, Check::positive());
  v.field("g", p.g, Check::positive());
}
template <typename V> void visitFields(V& v, ActuatorLimits& l) {
  v.field("thrust_min_n", l.ut_min, Check::nonNegative());
  v.field("thrust_max_n", l.ut_max, Check::positive());
  v.field("pvtol_torque_max_nm", l.ur_max, Check::positive());
  v.field("motor_torque_max_nm", l.tau_max, Check::positive());
}
template <typename V> void visitFields(V& v, Deviations& d) {
  v.field("enabled", d.enabled);
  v.field("mass_pct", d.mass_pct, Check::range(0.0, 50.0));
  v.field("inertia_pct", d.inertia_pct, Check::range(0.0, 50.0));
  v.field("d2_m", d.d2_m, Check::range(0.0, 0.1));
  v.field("dG_m", d.dG_m, Check::range(0.0, 0.1));
  v.field("stiffness_pct", d.stiffness_pct, Check::range(0.0, 50.0));
}
template <typename V> void visitFields(V& v, Noise& n) {
  v.field("enabled", n.enabled);
  v.field("position_3sigma_m", n.position_m, Check::nonNegative());
  v.field("velocity_3sigma_mps", n.velocity_mps, Check::nonNegative());
  v.field("theta1_3sigma_rad", n.theta1_rad, Check::nonNegative());
  v.field("theta1_dot_3sigma_radps", n.theta1_dot_radps, Check::nonNegative());
  v.field("joint_3sigma_rad", n.joint_rad, Check::nonNegative());
  v.field("joint_dot_3sigma_radps", n.joint_dot_radps, Check::nonNegative());
}
template <typename V> void visitFields(V& v, Rates& r) {
  v.field("plant_hz", r.plant_hz, Check::range(10.0, 100000.0));
  v.field("position_hz", r.position_hz, Check::positive());
  v.field("attitude_hz", r.attitude_hz, Check::positive());
  v.field("joint_hz", r.joint_hz, Check::positive());
  v.field("controller_hz", r.controller_hz, Check::positive());
}
template <typename V> void visitFields(V& v, IntegratorConfig& c) {
  v.field("method", c.method, Check::oneOf({"erk8", "cvode"}));
  v.field("rtol", c.rtol, Check::positive());
  v.field("atol", c.atol, Check::positive());
}
template <typename V> void visitFields(V& v, ChannelGains& g) {
  v.field("pole_radps", g.pole_radps, Check::positive());
  v.field("integral", g.integral);
}
template <typename V> void visitFields(V& v, ControllerConfig& c) {
  v.field("type", c.type, Check::oneOf({"rc_dfl", "rg_dfl", "ec_dfl", "eg_dfl"}));
  v.section("x_m", c.x_m);
  v.section("z_m", c.z_m);
  v.section("theta12", c.theta12);
  v.field("delay_ticks", c.delay_ticks, Check::range(0, 1000));
  v.field("thrust_guard_n", c.thrust_guard_n, Check::positive());
  v.field("compensator_Jr", c.compensator_Jr, Check::positive());
  v.field("compensator_kr", c.compensator_kr, Check::positive());
}
template <typename V> void visitFields(V& v, TrajectoryMove& m) {
  v.field("output", m.output, Check::oneOf({"x_m", "z_m", "theta12"}));
  v.field("t0_s", m.t0_s, Check::nonNegative());
  v.field("t1_s", m.t1_s, Check::nonNegative());
  v.field("delta", m.delta);
}
template <typename V> void visitFields(V& v, TrajectorySine& s) {
  v.field("output", s.output, Check::oneOf({"x_m", "z_m", "theta12"}));
  v.field("t0_s", s.t0_s, Check::nonNegative());
  v.field("t1_s", s.t1_s, Check::nonNegative());
  v.field("amplitude", s.amplitude);
  v.field("frequency_hz", s.frequency_hz, Check::positive());
  v.field("fade_s", s.fade_s, Check::positive());
}
template <typename V> void visitFields(V& v, TrajectoryConfig& t) {
  v.field("start", t.start);
  v.list("moves", t.moves);
  v.list("sines", t.sines);
}
template <typename V> void visitFields(V& v, LockstepConfig& l) {
  v.field("timeout_s", l.timeout_s, Check::positive());
  v.field("logger_period_ticks", l.logger_period_ticks, Check::range(1, 100000));
  v.field("drop_one_in", l.drop_one_in, Check::range(0, 1000000000));
  v.field("receive_drop_one_in", l.receive_drop_one_in, Check::range(0, 1000000000));
}
template <typename V> void visitFields(V& v, Scenario& s) {
  v.field("name", s.name);
  v.field("case", s.plant_case);
  v.field("seed", s.seed);
  v.field("duration_s", s.duration_s, Check::positive());
  v.section("vehicle", s.vehicle);
  v.section("limits", s.limits);
  v.section("deviations", s.deviations);
  v.section("noise", s.noise);
  v.section("rates", s.rates);
  v.section("integrator", s.integrator);
  v.section("controller", s.controller);
  v.section("trajectory", s.trajectory);
  v.section("lockstep", s.lockstep);
}

/// The controller type derived for a case: its own DFL law.
std::string ownLaw(PvtolCase c) {
  std::string t = caseName(c) + "_dfl";
  t[0] = static_cast<char>(std::tolower(t[0]));
  t[1] = static_cast<char>(std::tolower(t[1]));
  return t;
}

/// Checks that involve several fields.
void validateTogether(const Scenario& s, const Reader& r) {
  if (isCoinciding(s.plant_case) && s.vehicle.d1.norm() != 0.0)
    r.fail("vehicle.d1", "must be [0, 0] for case " + caseName(s.plant_case) +
                             " (joint at the PVTOL CoM); use case " + (isElastic(s.plant_case) ? "EG" : "RG") +
                             " for an offset");
  if (isElastic(controllerCase(s)) != isElastic(s.plant_case))
    r.fail("controller.type", s.controller.type + " is for a" + (isElastic(controllerCase(s)) ? "n elastic" : " rigid") +
                                  " joint but case " + caseName(s.plant_case) + " is not; use " +
                                  (isElastic(s.plant_case) ? "ec_dfl or eg_dfl" : "rc_dfl or rg_dfl"));
  if (s.limits.ut_min >= s.limits.ut_max) r.fail("limits.thrust_min_n", "must be below limits.thrust_max_n");
  const double hover = s.vehicle.ms() * s.vehicle.g;
  if (hover >= s.limits.ut_max) r.fail("limits.thrust_max_n", "cannot hold the vehicle's weight; raise it above " + std::to_string(hover));
  if (std::fabs(1e9 / s.rates.plant_hz - std::round(1e9 / s.rates.plant_hz)) > 1e-6)
    r.fail("rates.plant_hz", "the step must be a whole number of nanoseconds, e.g. 1000 or 2000");
  const std::pair<const char*, double> sensorRates[] = {{"position_hz", s.rates.position_hz},
                                                        {"attitude_hz", s.rates.attitude_hz},
                                                        {"joint_hz", s.rates.joint_hz},
                                                        {"controller_hz", s.rates.controller_hz}};
  for (const auto& [key, hz] : sensorRates)
    if (hz > s.rates.plant_hz) r.fail(std::string("rates.") + key, "cannot exceed rates.plant_hz");
  const double ctrl_period = s.rates.plant_hz / s.rates.controller_hz;
  if (std::fabs(ctrl_period - std::round(ctrl_period)) > 1e-9)
    r.fail("rates.controller_hz", "must divide rates.plant_hz (the controller acts on whole ticks)");
  for (std::size_t i = 0; i < s.trajectory.moves.size(); ++i)
    if (s.trajectory.moves[i].t1_s <= s.trajectory.moves[i].t0_s)
      r.fail("trajectory.moves[" + std::to_string(i) + "].t1_s", "must be after t0_s");
  for (std::size_t i = 0; i < s.trajectory.sines.size(); ++i) {
    const auto& sn = s.trajectory.sines[i];
    if (sn.t1_s - sn.t0_s < 2.0 * sn.fade_s)
      r.fail("trajectory.sines[" + std::to_string(i) + "]", "t1_s - t0_s must be at least 2 * fade_s");
  }
}

}  // namespace

PvtolCase controllerCase(const Scenario& s) {
  const std::string& t = s.controller.type;
  if (t == "rg_dfl") return PvtolCase::RG;
  if (t == "ec_dfl") return PvtolCase::EC;
  if (t == "eg_dfl") return PvtolCase::EG;
  return PvtolCase::RC;
}

bool referenceIsCenterOfMass(const Scenario& s) { return !isCoinciding(controllerCase(s)); }

int64_t Scenario::stepNanoseconds() const { return static_cast<int64_t>(std::llround(1e9 / rates.plant_hz)); }
int64_t Scenario::numTicks() const { return static_cast<int64_t>(std::llround(duration_s * rates.plant_hz)); }

Scenario parseScenario(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin + ": not valid YAML: " + e.what());
  }
  Scenario s;
  Reader top(root, "", origin);
  // The case decides the vehicle's defaults (joint type, d1), so read it first.
  if (root.IsMap() && root["case"]) {
    Reader caseOnly(root, "", origin);
    caseOnly.field("case", s.plant_case);
  }
  s.vehicle = nominalParams(s.plant_case);
  s.controller.type = ownLaw(s.plant_case);  // unless the scenario names another
  visitFields(top, s);
  top.finish();
  s.vehicle.joint = isElastic(s.plant_case) ? JointType::Elastic : JointType::Rigid;
  validateTogether(s, top);
  return s;
}

Scenario loadScenarioFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file (check the path)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseScenario(ss.str(), path);
}

std::string dumpScenario(const Scenario& s) {
  Scenario copy = s;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  Writer w(out);
  visitFields(w, copy);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace aerocosim
