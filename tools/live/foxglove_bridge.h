#pragma once
/// @file
/// `aerocosim foxglove`: serves the messages on an LCM bus to Foxglove (and any client of the
/// Foxglove WebSocket protocol, v1) as JSON, live. Each channel is advertised with the JSON
/// Schema of its type (tools/interchange/message_json.h: field names, units from the .lcm
/// comments; PLANT_STATE named by the run's RUN_META), each message stamped with its simulation
/// time, and the simulation time is the clock (the protocol's `time` capability). A new run on
/// the bus (another RUN_META) is a new set of channels: the old ones are unadvertised, so the
/// traces of two runs are never joined; messages of another run than the one being served are
/// counted and dropped. Boost.Beast speaks WebSocket; the server listens on loopback only.

#include <string>

namespace aerocosim {

struct FoxgloveBridgeOptions {
  int port = 8765;
  std::string lcm_url;  ///< "" = the runtime's default
  /// Stop after this many seconds without a message on the bus, once one came (0: never):
  /// `run --foxglove` and `replay --foxglove` end with their run.
  double idle_stop_s = 0;
  /// A network namespace (/run/netns/NAME) whose bus to serve, the WebSocket staying in this
  /// process's own: `run --netns --foxglove` (a browser on the host reaches the bridge).
  std::string lcm_netns;
};

/// Runs the bridge until SIGINT / SIGTERM (exit 0, a summary on stderr), or the idle stop.
/// Exit 2: the port cannot be listened on, or the URL (or the namespace) cannot be opened.
int foxgloveBridgeCommand(const FoxgloveBridgeOptions& options);

/// `run --foxglove PORT` and `replay --foxglove PORT`: `aerocosim foxglove` as a child process
/// serving `url` (in the namespace `netns_path` if given), started before the run and ending
/// with it (its idle stop, 2 s after the run's last message).
class FoxgloveCompanion {
 public:
  /// Starts the bridge and waits until it listens; throws std::runtime_error naming the port
  /// when it cannot (the port is taken, the URL does not open).
  FoxgloveCompanion(int port, const std::string& url, const std::string& netns_path = "");
  /// Waits for the bridge's idle stop (a few seconds at most), then stops it.
  ~FoxgloveCompanion();
  FoxgloveCompanion(const FoxgloveCompanion&) = delete;
  FoxgloveCompanion& operator=(const FoxgloveCompanion&) = delete;

 private:
  int pid_ = -1;
};

}  // namespace aerocosim
