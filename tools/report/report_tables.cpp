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
    if (!seen.insert(name).second) return;
    rows.emplace_back(name, unit);
    where.emplace(name, p);
  };
  for (const auto& m : metrics) {
    if (m.contains("headline"))
      for (std::size_t i = 0; i < m["headline"].size(); ++i)
        add(m["headline"][i]["name"].get<std::string>(), m["headline"][i]["unit"].get<std::string>(),
            ptr("/headline/" + std::to_string(i) + "/value"));
    for (const char* kind : {"rms_error", "max_error"}) {
      if (!m.contains(kind)) continue;
      const std::string prefix = std::string(kind).substr(0, 3) + "_";
      for (const auto& [k, v] : m[kind].items())
        if (!seen.count(prefix + k)) add(prefix + k, unitOfOutput(k), ptr(std::string("/") + kind + "/" + k));
    }
    if (m.contains("peak_rate"))
      for (const auto& [k, v] : m["peak_rate"].items()) add("peak_rate_" + k, "rad/s", ptr("/peak_rate/" + k));
    if (m.contains("link_velocity_amplification"))
      add("link_velocity_amplification", "-", ptr("/link_velocity_amplification"));
    if (m.contains("peak_spring_deflection")) add("peak_spring_deflection", "rad", ptr("/peak_spring_deflection"));
    if (m.contains("peak_elastic_energy")) add("peak_elastic_energy", "J", ptr("/peak_elastic_energy"));
    if (m.contains("throw")) {
      add("throw_distance_m", "m", ptr("/throw_distance_m"));
      add("planned_throw_distance_m", "m", ptr("/throw/planned_distance_past_ee_m"));
    }
  }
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
    for (const auto& m : metrics) r.values.push_back(numberAt(m, where.at(name)));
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
