#pragma once
/// @file
/// The loops that drive components: one component per process over udpm, or all of them
/// in one process on the direct transport. The components are the same classes in both.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "cosim/lockstep.h"
#include "cosim/transport.h"

namespace aerocosim {

/// Set by SIGINT/SIGTERM; the loops return when it is set.
extern std::atomic<bool> g_stop_requested;
/// The signal that set it (SIGINT or SIGTERM), 0 before.
extern std::atomic<int> g_stop_signal;
void installStopSignalHandlers();

/// Something the loops drive: poll() after messages, done() when it has finished.
struct Driven {
  std::string name;
  std::function<void()> poll;
  std::function<bool()> done;
};

/// One process: waits for messages (a few ms at most), polls, and beats (cosim/progress.h).
/// Returns false if stopped by a signal.
/// drain: take every message waiting before each poll (real-time participants: a backlog is
/// read at once, and only its newest tick acted on).
bool runProcessLoop(Transport& bus, const Driven& component, bool drain = false);
/// One paced process (the real-time plant): waits for messages until `due()` is near, spins the
/// last microseconds (cosim/realtime.h), then polls, so poll() runs on time and commands that
/// arrived meanwhile are in. Returns false if stopped by a signal.
bool runPacedProcessLoop(Transport& bus, const Driven& component, const std::function<WallClock::time_point()>& due);
/// All components on one in-process bus (a DirectTransport, or memq wrapped): drains the
/// queue, polls everyone, until all are done.
bool runInProcessLoop(Transport& bus, const std::vector<Driven>& components);
/// The same in real time: when nothing is left to deliver, sleeps until `due()` (the plant's
/// next tick).
bool runPacedInProcessLoop(Transport& bus, const std::vector<Driven>& components,
                           const std::function<WallClock::time_point()>& due);

}  // namespace aerocosim
