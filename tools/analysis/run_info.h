#pragma once
/// @file
/// `aerocosim info RUN_DIR` (like `ros2 bag info`): what a run directory holds without
/// analysing it: vehicle and variant, scenario, seed, run id, duration (expected and logged),
/// status, channels with their types, message counts and rates, the log's size, provenance.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "cosim/provenance.h"

namespace aerocosim {

/// Provenance as summary.json and `info --json` write it.
nlohmann::json toJson(const Provenance& p);

/// The argument is not a run directory (missing, or no log.lcm in it).
class NotARunDirectory : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads DIR/log.lcm (and DIR/summary.json when there is one) as far as it can. The result's
/// "status" is complete, failed, stopped (from summary.json) or truncated (the log ends before
/// RUN_META's last tick, or in the middle of an event); "problems" lists what is wrong. Throws
/// NotARunDirectory, or std::runtime_error naming the file when nothing of it can be read as
/// an aerocosim log (no RUN_META). A log holding several runs is read for one (`run_id`, by
/// default the first): "runs_in_log" lists them all and "problems" what was skipped.
nlohmann::json runInfo(const std::string& run_dir, std::optional<int64_t> run_id = std::nullopt);

/// The info as lines for a terminal.
std::string humanRunInfo(const nlohmann::json& info);

/// The command: 0 complete, 1 not complete or unreadable (what could be read is printed),
/// 2 not a run directory.
int infoCommand(const std::string& run_dir, bool json, std::optional<int64_t> run_id = std::nullopt);

}  // namespace aerocosim
