#pragma once
/// @file
/// The shared body of the process executables (aerocosim-plant, -sensor, -controller,
/// -logger): options, scenario, the bus, and errors reported with the process' name.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cosim/realtime.h"
#include "cosim/scenario.h"
#include "cosim/transport.h"

namespace aerocosim {

struct ProcessOptions {
  std::string scenario_path;
  std::string lcm_url;
  std::string log_path;                   ///< logger only
  std::vector<std::string> participants;  ///< plant only: who must say hello
  bool progress = false;                  ///< plant only: print sim time and speed on stderr
  double pace = 0.0;                      ///< plant only: at most this many times real time (0: free)
  double realtime = 0.0;                  ///< real time at this speed (cosim/realtime.h; 0: lockstep)
  int rt_priority = 0;                    ///< real time: SCHED_FIFO at this priority (0: the default scheduler)
  int heartbeat_fd = -1;                  ///< where the loop beats for the launcher (-1: nowhere)
  double named_hz = 0.0;                  ///< plant only: the vehicle's named state at this rate (0: never)
};

/// A command-line number that must be finite and >= 0 (CLI11's NonNegativeNumber lets NaN through).
inline CLI::Validator finiteNonNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0.0;
        try {
          std::size_t used = 0;
          x = std::stod(text, &used);
          if (used != text.size()) return "'" + text + "' is not a number";
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        if (!std::isfinite(x) || x < 0.0) return "'" + text + "' must be a finite number >= 0";
        return "";
      },
      "NUMBER>=0");
}

/// The default LCM URL of multi-process runs: multicast that stays on this host.
inline const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304";

inline RunMode runModeOf(const ProcessOptions& o) { return RunMode{o.realtime}; }

using ProcessBody = std::function<void(Transport& bus, const Scenario& scenario, const ProcessOptions& options)>;

/// Parses the options, loads the scenario, opens the bus and runs body; returns the exit code.
/// A udpm:// URL is spoken by cosim/udpm_transport.h (AEROCOSIM_UDPM=liblcm in the environment:
/// by liblcm's own udpm provider, to compare); any other URL by liblcm. Without --scenario the
/// run comes from the environment `aerocosim run --controller-cmd` sets (AEROCOSIM_SCENARIO,
/// AEROCOSIM_LCM_URL, AEROCOSIM_REALTIME), so any process built on this takes a component's
/// place as it is. `options`: a component's own command-line options, added to the common ones.
int processMain(int argc, char** argv, const std::string& process_name, const ProcessBody& body,
                const std::function<void(CLI::App&)>& options = nullptr);

}  // namespace aerocosim
