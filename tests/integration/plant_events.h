#pragma once
/// @file
/// The plant's events in a run's log, for the integration tests of grasping and throwing.

#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "aerocosim/event_t.hpp"

namespace aerocosim::testing {

/// The plant's events in a run's log (grasp, impact_end, release, landing, ...), in order.
inline std::vector<event_t> plantEvents(const std::string& run_dir) {
  lcm::LogFile log(run_dir + "/log.lcm", "r");
  std::vector<event_t> out;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ev->channel != "EVENT_PLANT") continue;
    event_t e;
    if (e.decode(ev->data, 0, ev->datalen) >= 0) out.push_back(e);
  }
  return out;
}

}  // namespace aerocosim::testing
