#include "cosim/progress.h"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>

namespace aerocosim {
namespace {

Heartbeat* g_beat = nullptr;

struct Stall {
  std::string component;
  int64_t tick = -1;
  double seconds = -1.0;  ///< < 0: for ever, busy
};

/// AEROCOSIM_TEST_STALL, parsed once; an unreadable value is an error (a test that means to
/// inject a fault must not pass because the fault never happened).
const Stall& injectedStall() {
  static const Stall stall = [] {
    Stall s;
    const char* env = std::getenv("AEROCOSIM_TEST_STALL");
    if (!env || !*env) return s;
    const std::string v = env;
    const auto at = v.find('@');
    const auto colon = v.find(':', at == std::string::npos ? 0 : at);
    try {
      if (at == std::string::npos || at == 0) throw std::invalid_argument("no component@tick");
      s.component = v.substr(0, at);
      std::size_t used = 0;
      const std::string tick = v.substr(at + 1, colon == std::string::npos ? std::string::npos : colon - at - 1);
      s.tick = std::stoll(tick, &used);
      if (used != tick.size() || s.tick < 0) throw std::invalid_argument("tick");
      if (colon != std::string::npos) {
        const std::string secs = v.substr(colon + 1);
        s.seconds = std::stod(secs, &used);
        if (used != secs.size() || !(s.seconds >= 0.0)) throw std::invalid_argument("seconds");
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "AEROCOSIM_TEST_STALL='%s': expected <component>@<tick> or <component>@<tick>:<seconds>\n",
                   env);
      std::exit(2);
    }
    return s;
  }();
  return stall;
}

}  // namespace

Heartbeat* mapHeartbeat(int fd) {
  void* p = ::mmap(nullptr, sizeof(Heartbeat), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) throw std::runtime_error(std::string("cannot map the heartbeat file: ") + std::strerror(errno));
  return static_cast<Heartbeat*>(p);
}

HeartbeatFile makeHeartbeatFile() {
  HeartbeatFile f;
  f.fd = ::memfd_create("aerocosim-heartbeat", MFD_CLOEXEC);
  if (f.fd < 0 || ::ftruncate(f.fd, sizeof(Heartbeat)) != 0) {
    const std::string why = std::strerror(errno);
    if (f.fd >= 0) ::close(f.fd);
    throw std::runtime_error("cannot make a heartbeat file: " + why);
  }
  f.beat = new (mapHeartbeat(f.fd)) Heartbeat();
  return f;
}

void closeHeartbeatFile(HeartbeatFile& f) {
  if (f.beat) ::munmap(f.beat, sizeof(Heartbeat));
  if (f.fd >= 0) ::close(f.fd);
  f = HeartbeatFile{};
}

void setHeartbeatFd(int fd) {
  if (fd < 0) return;
  struct stat st;
  if (::fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(sizeof(Heartbeat)))
    throw std::runtime_error("--heartbeat-fd " + std::to_string(fd) + " is not a heartbeat file from `aerocosim run`");
  g_beat = mapHeartbeat(fd);
}

void noteProgress(int64_t tick) {
  if (g_beat) g_beat->tick.store(tick, std::memory_order_relaxed);
}

void noteFatalError(const std::string& what) {
  if (!g_beat) return;
  const std::size_t n = std::min(what.size(), sizeof(g_beat->error) - 1);
  std::memcpy(g_beat->error, what.data(), n);
  g_beat->error[n] = '\0';
}

void heartbeat() {
  if (g_beat) g_beat->rounds.fetch_add(1, std::memory_order_relaxed);
}

void stallIfInjected(const std::string& component, int64_t tick) {
  const Stall& s = injectedStall();
  // Once, at the first tick the component acts at from the given one on: in lockstep that is
  // the tick itself; in real time a participant that fell behind skips ticks, and a stall that
  // waited for an exact one could silently never happen.
  static bool fired = false;
  if (fired || tick < s.tick || s.tick < 0 || s.component != component) return;
  fired = true;
  if (s.seconds < 0.0) {
    std::fprintf(stderr, "%s: AEROCOSIM_TEST_STALL: busy-looping for ever at tick %lld\n", component.c_str(),
                 static_cast<long long>(tick));
    volatile uint64_t spins = 0;
    for (;;) spins = spins + 1;
  }
  std::fprintf(stderr, "%s: AEROCOSIM_TEST_STALL: blocking %.3f s at tick %lld\n", component.c_str(), s.seconds,
               static_cast<long long>(tick));
  std::this_thread::sleep_for(std::chrono::duration<double>(s.seconds));
}

}  // namespace aerocosim
