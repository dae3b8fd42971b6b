#pragma once
/// @file
/// Progress as the launcher sees it, and the test hook that takes it away.
///
/// `aerocosim run` gives each process a small shared memory file (`--heartbeat-fd`, a memfd):
/// the process loop counts its rounds there and the components store the tick they are working
/// on (plain stores, no system call). A process that is alive but makes no progress (a busy
/// loop, a call that blocks) stops counting, and the launcher, which reads the counts, stops
/// the run once `lockstep.hang_after_s` has passed without a round, naming the process and the
/// tick it is stuck at. A component waiting for others still loops, so only the one that holds up the run
/// is named. Work inside one tick that legitimately takes long must stay below the threshold.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

namespace aerocosim {

/// What the shared file holds (lock-free atomics: the same object in both processes).
struct Heartbeat {
  std::atomic<int64_t> rounds{0};  ///< process-loop rounds so far
  std::atomic<int64_t> tick{-1};   ///< the tick the component is working on
  /// The error that ended the process, for the launcher to say (read after the process exited).
  char error[512] = {};
};
static_assert(std::atomic<int64_t>::is_always_lock_free, "heartbeats need lock-free 64-bit atomics");

/// The launcher's side: a shared memory file of one Heartbeat (its fd to pass on, and its map).
struct HeartbeatFile {
  int fd = -1;
  Heartbeat* beat = nullptr;
};
/// Throws std::runtime_error if the system cannot make one.
HeartbeatFile makeHeartbeatFile();
void closeHeartbeatFile(HeartbeatFile& f);

/// The process' side: maps the file the launcher passed (-1, the default: no heartbeat, as in
/// in-process runs). Throws std::runtime_error if fd is not such a file.
void setHeartbeatFd(int fd);
/// The tick this process is working on (the components call it as they act).
void noteProgress(int64_t tick);
/// The error that ends this process, for the launcher's report (cut to fit).
void noteFatalError(const std::string& what);
/// Called by the process loop each round.
void heartbeat();

/// Fault injection, for tests only: with AEROCOSIM_TEST_STALL=<component>@<tick> in the
/// environment, that component busy-loops for ever when it acts at that tick (a hang);
/// with AEROCOSIM_TEST_STALL=<component>@<tick>:<seconds> it blocks that long and goes on
/// (slow but legitimate work). Says so on stderr. Does nothing without the variable.
void stallIfInjected(const std::string& component, int64_t tick);

}  // namespace aerocosim
