#include "tools/report/report_tables.h"

#include <cmath>
#include <limits>
#include <set>

namespace aerocosim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double numberAt(const nlohmann::json& j, const nlohmann::json::json_pointer& p) {
  if (!j.contains(p)) return kNaN;
  const auto& v = j.at(p);
  return v.is_number() ? v.get<double>() : kNaN;
}

/// Whether a run's "headline" or "details" has an entry called `name`.
bool hasNamed(const nlohmann::json& m, const std::string& name) {
  for (const char* list : {"headline", "details"})
    if (m.contains(list))
      for (const auto& e : m[list])
        if (e["name"] == name) return true;
  return false;
}

/// The value of the entry called `name` in a run's "headline" or "details"; NaN if it has none
/// or it failed (null).
double namedNumber(const nlohmann::json& m, const std::string& name) {
  for (const char* list : {"headline", "details"})
    if (m.contains(list))
      for (const auto& e : m[list])
        if (e["name"] == name) return e["value"].is_number() ? e["value"].get<double>() : kNaN;
  return kNaN;
}

/// The unit of a tracking figure by what it is of: angles in rad, the rest positions in m.
std::string unitOfOutput(const std::string& output) { return output.rfind("theta", 0) == 0 ? "rad" : "m"; }

/// Where the sampled mode appears: folded into [0, Nyquist].
double folded(double f, double fs) {
  const double r = std::fmod(f, fs);
  return std::min(r, fs - r);
}

}  // namespace

std::vector<MetricRow> sideBySide(const std::vector<nlohmann::json>& metrics,
                                  const std::map<std::string, std::string>& input_units) {
  using ptr = nlohmann::json::json_pointer;
  std::vector<std::pair<std::string, std::string>> rows;  // (name, unit) in order
  std::map<std::string, ptr> where;
  std::set<std::string> seen;
  auto add = [&](const std::string& name, const std::string& unit, const ptr& p) {
    if (!p.empty()) where.emplace(name, p);  // also for a row the vehicle named: where else it is
    if (!seen.insert(name).second) return;
    rows.emplace_back(name, unit);
  };
  // The vehicle's rows: a run's "headline", then its "details" (each {"name", "unit", "value"}),
  // found by name in every run (a run that lands its throw has one more headline entry).
  std::set<std::string> by_name;
  auto named = [&](const char* list) {
    for (const auto& m : metrics)
      if (m.contains(list))
        for (const auto& e : m[list]) {
          const std::string name = e["name"].get<std::string>();
          if (!seen.count(name)) by_name.insert(name);
          add(name, e["unit"].get<std::string>(), ptr());
        }
  };
  named("headline");
  for (const auto& m : metrics) {
    for (const char* kind : {"rms_error", "max_error"}) {
      if (!m.contains(kind)) continue;
      const std::string prefix = std::string(kind).substr(0, 3) + "_";
      for (const auto& [k, v] : m[kind].items())
        add(prefix + k, unitOfOutput(k), ptr(std::string("/") + kind + "/" + k));
    }
  }
  named("details");
  for (const auto& m : metrics) {
    if (!m.contains("effort")) continue;
    for (const auto& [k, v] : m["effort"].items()) {
      const auto u = input_units.find(k);
      const std::string unit = u == input_units.end() || u->second == "-" ? "s" : u->second + "^2 s";
      add("effort_" + k, unit, ptr("/effort/" + k));
    }
    for (const auto& [k, v] : m["saturation_s"].items()) add("saturated_" + k, "s", ptr("/saturation_s/" + k));
    for (const auto& [k, v] : m["work"].items()) add("work_" + k, "J", ptr("/work/" + k));
  }
  add("energy_change", "J", ptr("/energy_change"));
  add("energy_balance_error", "J", ptr("/energy_balance_error"));
  add("duration", "s", ptr("/duration_s"));
  add("lost_messages", "-", ptr("/lost_messages"));
  add("real_time_factor", "-", ptr("/real_time_factor"));
  std::vector<MetricRow> out;
  for (const auto& [name, unit] : rows) {
    MetricRow r{name, unit, {}};
    for (const auto& m : metrics) {
      const auto w = where.find(name);
      const bool named = by_name.count(name) && hasNamed(m, name);
      r.values.push_back(named ? namedNumber(m, name) : w != where.end() ? numberAt(m, w->second) : kNaN);
    }
    out.push_back(r);
  }
  return out;
}

std::vector<AliasingRow> aliasingCheck(const RunSeries& run) {
  std::vector<AliasingRow> out;
  const Scenario& s = *run.scenario;
  for (const auto& mode : run.tabulator->modes()) {
    auto verdict = [&](double f, double nyquist) {
      if (f >= nyquist) return std::string("ALIASED");
      if (f >= 0.5 * nyquist) return std::string("near Nyquist");
      return std::string("resolved");
    };
    for (const auto& sensor : run.tabulator->sensorChannels()) {
      const double nyquist = sensor.rate_hz / 2;
      out.push_back({mode.name, mode.frequency_hz, sensor.channel, sensor.rate_hz, nyquist,
                     folded(mode.frequency_hz, sensor.rate_hz), kNaN, kNaN, verdict(mode.frequency_hz, nyquist)});
    }
    // The controller samples at its own rate and acts `controller_delay_ticks` plant steps
    // later: a pure delay tau lags the mode by 360 f tau degrees.
    const double rate = s.rates.controller_hz, delay = s.controller_delay_ticks * s.stepSeconds();
    const double lag = 360.0 * mode.frequency_hz * delay;
    std::string v = verdict(mode.frequency_hz, rate / 2);
    if (v == "resolved" && lag > 30.0) v = "delay lags it by more than 30 deg";
    out.push_back(
        {mode.name, mode.frequency_hz, "controller", rate, rate / 2, folded(mode.frequency_hz, rate), delay, lag, v});
  }
  return out;
}

}  // namespace aerocosim
