#pragma once
/// @file
/// `aerocosim rerun-controller`: the run's controller, built again from the run's own
/// scenario.yaml (optionally changed by --set), is fed the run's logged ticks and measurements
/// over a private memq:// bus, as the real ControllerComponent in lockstep; its commands are
/// compared with the logged ones. A regression check after changing a law: identical means the
/// change did not touch this run.

#include <cstdint>
#include <string>
#include <vector>

#include "tools/run/scenario_overrides.h"

namespace aerocosim {

/// One output channel of the controller, logged against rerun.
struct ChannelComparison {
  std::string channel;
  int64_t logged = 0, rerun = 0;      ///< messages
  int64_t first_differing_tick = -1;  ///< header tick of the first message that differs (or is missing); -1: none
  bool identical() const { return logged == rerun && first_differing_tick < 0; }
};

struct RerunComparison {
  std::vector<std::string> input_names;          ///< run_meta_t.input_names, e.g. "u_t[N]"
  int64_t compared_below_tick = -1;              ///< outputs stamped before this tick (the log's last) are compared
  ChannelComparison commands;                    ///< ACTUATOR_CMD
  std::vector<double> max_abs_difference;        ///< per command entry, over the messages both have
  std::vector<ChannelComparison> other_outputs;  ///< REFERENCE, EVENT_CONTROLLER... (what else it published)
  bool identical() const;
};

/// Reruns the controller of RUN_DIR and compares. Throws std::invalid_argument for input that
/// cannot be used (no run directory, no scenario.yaml, a bad override, a log without RUN_META
/// or of another run id) and std::runtime_error when the rerun stops (a lockstep error).
RerunComparison rerunController(const std::string& run_dir, const std::vector<Override>& overrides);

/// The comparison as text: one line per command entry (max abs difference), the first
/// differing tick, the other outputs, the verdict.
std::string describe(const RerunComparison& c);

/// The command: exit 0 identical, 1 different, 2 bad input or a rerun that could not be made.
int rerunControllerCommand(const std::string& run_dir, const std::vector<Override>& overrides);

}  // namespace aerocosim
