#pragma once
/// @file
/// Offline analysis of a run's LCM log. The vehicle-free part (control effort, time in
/// saturation, work and energy balance, lost messages, real-time factor, messages per
/// channel) is computed here from the generic messages; the vehicle's LogAnalyzer adds its
/// own metrics (tracking errors, ...) to the same JSON.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cosim/run_log.h"
#include "cosim/verdict.h"

namespace aerocosim {

struct RunMetrics {
  nlohmann::json json;          ///< every metric, keyed as in summary.json
  std::string vehicle_summary;  ///< the vehicle's lines for a terminal
  std::string log_note;         ///< what the log reader skipped (other runs, duplicates), "" if nothing
};

/// Reads DIR/log.lcm for one run (`run_id`, by default the first the log holds; "log" in the
/// result says which and what was skipped); throws std::runtime_error naming the file if it is
/// missing or unreadable, AmbiguousLog if the run cannot be told apart.
/// `limits`: when the vehicle counts as lost ("verdict", cosim/verdict.h).
RunMetrics analyzeRun(const std::string& run_dir, std::optional<int64_t> run_id = std::nullopt,
                      const VerdictLimits& limits = {});
/// The metrics as JSON (summary.json, `analyze --json`).
inline const nlohmann::json& toJson(const RunMetrics& m) { return m.json; }
/// A few lines for a terminal.
std::string humanSummary(const RunMetrics& m);
/// "metric tracking failed: why; ..." for the metrics in "failed_metrics", "" if none failed.
std::string failedMetricsText(const nlohmann::json& metrics);

/// A name of run_meta_t without its unit: "u_t[N]" -> "u_t".
std::string withoutUnit(const std::string& name);

/// Where a run directory keeps its log.
std::string logPathOf(const std::string& run_dir);
/// The run's log, open for reading one run; throws std::runtime_error naming it if it is missing
/// or unreadable, AmbiguousLog if the run cannot be told apart.
std::unique_ptr<RunLog> openRunLog(const std::string& run_dir, std::optional<int64_t> run_id = std::nullopt);
/// What the reader left out, for summaries: {"run_id", "runs_in_log", "skipped": {...}}.
nlohmann::json selectionJson(const RunLog& log);

}  // namespace aerocosim
