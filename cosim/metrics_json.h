#pragma once
/// @file
/// Reading analyze's metrics (JSON) in tables: a number that may be missing, a run's name that
/// fits a column.

#include <string>

#include <nlohmann/json.hpp>

namespace aerocosim {

/// metrics[a][b] (or metrics[a] without b) as a number; 0 where the run has no such metric
/// (another vehicle's, or a task the run did not do).
inline double metricOr0(const nlohmann::json& metrics, const char* a, const char* b = nullptr) {
  const auto it = metrics.find(a);
  if (it == metrics.end()) return 0.0;
  if (!b) return it->is_number() ? it->get<double>() : 0.0;
  const auto jt = it->find(b);
  return jt != it->end() && jt->is_number() ? jt->get<double>() : 0.0;
}

/// A run directory's name cut to 28 characters from the left ("..." + its end).
inline std::string shortRunName(const std::string& dir) {
  return dir.size() > 28 ? "..." + dir.substr(dir.size() - 25) : dir;
}

}  // namespace aerocosim
