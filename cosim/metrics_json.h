#pragma once
/// @file
/// Reading analyze's metrics (JSON) in tables: a file that may be missing, a number that may be
/// missing, whether an input saturated, a run's name that fits a column.

#include <fstream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

namespace aerocosim {

/// metrics[a][b] (or metrics[a] without b) as a number; NaN (printed "nan") where the run has
/// no such metric (another vehicle's, a task the run did not do) or it failed (null): never a
/// zero that reads as a perfect result.
inline double metricOrNaN(const nlohmann::json& metrics, const char* a, const char* b = nullptr) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto it = metrics.find(a);
  if (it == metrics.end()) return kNaN;
  if (!b) return it->is_number() ? it->get<double>() : kNaN;
  if (!it->is_object()) return kNaN;
  const auto jt = it->find(b);
  return jt != it->end() && jt->is_number() ? jt->get<double>() : kNaN;
}

/// A JSON file's content; null when it is missing or not JSON (a run that wrote none).
inline nlohmann::json jsonFileOrNull(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

/// Whether no input of the run ever saturated (saturation_s all 0); false when the metrics do
/// not say (no saturation_s): a run is within its actuator limits only when it is known to be.
inline bool noInputSaturated(const nlohmann::json& metrics) {
  if (!metrics.contains("saturation_s")) return false;
  for (const auto& [input, seconds] : metrics["saturation_s"].items())
    if (!seconds.is_number() || seconds.get<double>() > 0.0) return false;
  return true;
}

/// A run directory's name cut to 28 characters from the left ("..." + its end).
inline std::string shortRunName(const std::string& dir) {
  return dir.size() > 28 ? "..." + dir.substr(dir.size() - 25) : dir;
}

}  // namespace aerocosim
