#include "cosim/process_loop.h"

#include "cosim/bus.h"
#include "cosim/progress.h"

#include <csignal>

namespace aerocosim {

std::atomic<bool> g_stop_requested{false};
std::atomic<int> g_stop_signal{0};

namespace {
void onStopSignal(int signo) {
  g_stop_signal = signo;
  g_stop_requested = true;
}
}  // namespace

void installStopSignalHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

bool runProcessLoop(lcm::LCM& lcm, const Driven& component) {
  while (!component.done()) {
    if (g_stop_requested) return false;
    aerocosim::handleTimeout(lcm, 5);
    component.poll();
    heartbeat();
  }
  return true;
}

bool runInProcessLoop(Transport& bus, const std::vector<Driven>& components) {
  for (;;) {
    if (g_stop_requested) return false;
    while (aerocosim::handleTimeout(bus, 0) > 0) {
    }
    bool all_done = true;
    for (const auto& c : components) {
      c.poll();
      all_done = all_done && c.done();
    }
    if (all_done) return true;
  }
}

}  // namespace aerocosim
