#pragma once
/// @file
/// The loops that drive components: one component per process over udpm, or all of them
/// in one process over memq. The components are the same classes in both.

#include <lcm/lcm-cpp.hpp>

#include "cosim/transport.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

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
bool runProcessLoop(lcm::LCM& lcm, const Driven& component);
/// All components on one in-process bus (a DirectTransport, or memq wrapped): drains the
/// queue, polls everyone, until all are done.
bool runInProcessLoop(Transport& bus, const std::vector<Driven>& components);

}  // namespace aerocosim
