#pragma once
/// @file
/// `aerocosim replay`: publishes a run's log back onto an LCM bus (for lcm-spy, or to drive a
/// component from logged data) with the log's timing, scaled. The log's time stamps are sim
/// time (logger/), so speed 1 replays at the run's simulated pace. Safe by default: the bus is
/// the host-local multicast (ttl=0), and a URL that could reach beyond this host's link is
/// refused unless asked for.

#include <cstdint>
#include <string>

#include <lcm/lcm-cpp.hpp>

namespace aerocosim {

struct ReplayOptions {
  std::string run_dir;        ///< a run directory (its log.lcm) or a .lcm file
  double speed = 1.0;         ///< times the logged pace; 0: as fast as possible
  std::string channels;       ///< regular expression a whole channel name must match; "" = all
  std::string lcm_url;        ///< "" = cosim's host-local default (ttl=0)
  bool allow_routed = false;  ///< accept a udpm ttl above 1 (multicast that routers may forward)
  int foxglove_port = 0;      ///< also serve the replay to Foxglove on this port (0: no)
};

/// Why `url` may not carry a replay ("" when it may): memq:// (no other process would hear
/// it), udpm with a ttl above 1 (unless allow_routed), tcpq to a host other than loopback,
/// a provider this check does not know. A udpm ttl of 1 is allowed (this link's hosts).
std::string replayUrlProblem(const std::string& url, bool allow_routed);

/// The log of a run directory (DIR/log.lcm) or the .lcm file given; "" when there is none.
std::string replaySourceLog(const std::string& run_dir_or_log);

struct ReplayCounts {
  int64_t published = 0;  ///< events sent
  int64_t left_out = 0;   ///< events whose channel the pattern did not match
  double log_span_s = 0;  ///< time-stamp span of the events sent [s]
  bool stopped = false;   ///< ended early by SIGINT / SIGTERM
};

/// Publishes the events of the log at `log_path` on `lcm`, byte for byte, pacing event i to
/// (t_i - t_0) / speed after the first (speed 0: no waiting). Throws std::runtime_error
/// naming the file when it cannot be read, std::invalid_argument for a bad pattern.
ReplayCounts replayLog(const std::string& log_path, lcm::LCM& lcm, double speed, const std::string& channels);

/// The command: checks the URL, opens it, replays, reports on stderr. Exit code 0 done, 1 the
/// log could not be read or nothing matched, 2 bad input (URL, pattern, speed), 130/143 stopped.
int replayCommand(const ReplayOptions& options);

}  // namespace aerocosim
