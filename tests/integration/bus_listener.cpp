/// @file
/// aerocosim-test-listener URL OUT.lcm: records every message heard on an LCM URL into a log
/// until SIGINT / SIGTERM. Unlike lcm-logger, its subscription queue is unbounded (liblcm's
/// default holds 30 messages and drops the rest while the handler lags, e.g. on a loaded host),
/// so a test can tell a replay's losses from the listener's.
#include <signal.h>

#include <atomic>
#include <cstdio>

#include <lcm/lcm-cpp.hpp>

namespace {
std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

struct Recorder {
  lcm::LogFile* log;
  long events = 0;
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    lcm::LogEvent ev;
    ev.eventnum = events++;
    ev.timestamp = rbuf->recv_utime;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(rbuf->data_size);
    ev.data = rbuf->data;
    log->writeEvent(&ev);
  }
};
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s LCM_URL OUT.lcm\n", argv[0]);
    return 2;
  }
  lcm::LCM lcm(argv[1]);
  lcm::LogFile log(argv[2], "w");
  if (!lcm.good() || !log.good()) {
    std::fprintf(stderr, "%s: cannot open %s or %s\n", argv[0], argv[1], argv[2]);
    return 1;
  }
  signal(SIGINT, onSignal);
  signal(SIGTERM, onSignal);
  Recorder recorder{&log};
  lcm.subscribe(".*", &Recorder::handle, &recorder)->setQueueCapacity(0);  // 0: unbounded
  std::fprintf(stderr, "listening\n");
  while (!g_stop) lcm.handleTimeout(50);
  std::fprintf(stderr, "%ld messages\n", recorder.events);
  return 0;
}
