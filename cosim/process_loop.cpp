#include "cosim/process_loop.h"

#include <poll.h>
#include <sys/prctl.h>

#include <algorithm>
#include <csignal>

#include "cosim/bus.h"
#include "cosim/progress.h"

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

bool runProcessLoop(Transport& bus, const Driven& component, bool drain) {
  while (!component.done()) {
    if (g_stop_requested) return false;
    if (aerocosim::handleTimeout(bus, 5) > 0 && drain)
      while (aerocosim::handleTimeout(bus, 0) > 0) {
      }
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

namespace {

/// The kernel may defer a timed wake-up by the thread's timer slack (50 us by default): a
/// paced loop asks for none.
void noTimerSlack() { prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL); }

constexpr auto kLongestWait = std::chrono::milliseconds(5);  // signals and timers are looked at this often

}  // namespace

bool runPacedProcessLoop(Transport& bus, const Driven& component, const std::function<WallClock::time_point()>& due) {
  noTimerSlack();
  const int fd = bus.waitFd();
  while (!component.done()) {
    if (g_stop_requested) return false;
    const auto now = WallClock::now();
    const auto next = due();
    const auto wake = next - kSpinBefore;
    if (now < wake) {  // wait for a message, or until the spin begins
      const auto wait =
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::min<WallClock::duration>(wake - now, kLongestWait));
      const timespec ts{0, static_cast<long>(wait.count())};
      pollfd p{fd, POLLIN, 0};
      if (fd < 0) {  // nothing to wait on: look every 0.1 ms
        sleepUntil(std::min(wake, now + std::chrono::microseconds(100)));
        aerocosim::handleTimeout(bus, 0);
      } else if (ppoll(&p, 1, &ts, nullptr) > 0) {
        aerocosim::handleTimeout(bus, 0);
      }
    } else if (now < next) {  // spinning: take what arrives, without blocking
      aerocosim::handleTimeout(bus, 0);
    }
    component.poll();
    heartbeat();
  }
  return true;
}

bool runPacedInProcessLoop(Transport& bus, const std::vector<Driven>& components,
                           const std::function<WallClock::time_point()>& due) {
  noTimerSlack();
  for (;;) {
    if (g_stop_requested) return false;
    // What each one publishes is delivered before the next one polls: the plant's tick reaches
    // the sensor and the controller, and their answers reach the plant, before its next tick
    // (also when it catches up after a stall).
    bool all_done = true;
    int delivered = 0;
    for (const auto& c : components) {
      c.poll();
      all_done = all_done && c.done();
      while (aerocosim::handleTimeout(bus, 0) > 0) ++delivered;
    }
    if (all_done) return true;
    // Nothing was left to deliver: nothing happens before the plant's next tick (participants'
    // timers are coarser than a few milliseconds).
    if (delivered == 0) sleepUntil(std::min(due(), WallClock::now() + kLongestWait));
  }
}

}  // namespace aerocosim
