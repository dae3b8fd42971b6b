#pragma once
/// @file
/// `aerocosim export RUN --format mcap --out run.mcap`: every message of a run as JSON in an
/// MCAP file (docs/export.md), one topic per channel, stamped with its simulation time, each
/// channel with the JSON Schema of its type (field names, the .lcm comments with their units);
/// PLANT_STATE's arrays named by RUN_META (q.x_m, v.theta12_dot, u_applied.u_t, ...).

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace aerocosim {

struct McapExportOptions {
  std::string channels_regex;     ///< keep the channels whose name matches; "" keeps all
  std::optional<int64_t> run_id;  ///< the run of a log that holds several (default: the first)
};

struct McapExportResult {
  std::map<std::string, int64_t> messages;  ///< channel -> messages written
  std::map<std::string, int64_t> left_out;  ///< channel -> messages of no aerocosim type or undecodable
  int64_t total() const;
};

/// Writes `out_path` (it must not exist: std::invalid_argument) from DIR/log.lcm. Throws
/// std::runtime_error naming the file for a log that is missing or unreadable (nothing is
/// written), and IncompleteLog after writing everything of a log that ends before the run's last
/// tick or is damaged.
McapExportResult exportRunMcap(const std::string& run_dir, const std::string& out_path,
                               const McapExportOptions& options = {});

}  // namespace aerocosim
