#pragma once
/// @file
/// Offline analysis of a run's LCM log. The vehicle-free part (control effort, time in
/// saturation, work and energy balance, lost messages, real-time factor, messages per
/// channel) is computed here from the generic messages; the vehicle's LogAnalyzer adds its
/// own metrics (tracking errors, ...) to the same JSON.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace lcm {
class LogFile;
}

namespace aerocosim {

struct RunMetrics {
  nlohmann::json json;          ///< every metric, keyed as in summary.json
  std::string vehicle_summary;  ///< the vehicle's lines for a terminal
};

/// Reads DIR/log.lcm; throws std::runtime_error naming the file if it is missing or unreadable.
RunMetrics analyzeRun(const std::string& run_dir);
/// The metrics as JSON (summary.json, `analyze --json`).
inline const nlohmann::json& toJson(const RunMetrics& m) { return m.json; }
/// A few lines for a terminal.
std::string humanSummary(const RunMetrics& m);

/// A name of run_meta_t without its unit: "u_t[N]" -> "u_t".
std::string withoutUnit(const std::string& name);

/// Where a run directory keeps its log.
std::string logPathOf(const std::string& run_dir);
/// The run's log, open for reading; throws std::runtime_error naming it if it is missing or unreadable.
std::unique_ptr<lcm::LogFile> openRunLog(const std::string& run_dir);

}  // namespace aerocosim
