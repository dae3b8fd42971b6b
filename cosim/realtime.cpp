#include "cosim/realtime.h"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace aerocosim {

std::string useRealtimeScheduling(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0)
    return std::string("SCHED_FIFO ") + std::to_string(priority) + ": " + std::strerror(errno);
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) return std::string("mlockall: ") + std::strerror(errno);
  return "";
}

void sleepUntil(RealtimeClock::time_point when) {
  static_assert(RealtimeClock::is_steady, "steady_clock reads CLOCK_MONOTONIC on Linux");
  const auto wake = when - kSpinBefore;
  if (RealtimeClock::now() < wake) {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wake.time_since_epoch()).count();
    timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
  while (RealtimeClock::now() < when) {
  }
}

// ---------------------------------------------------------------- jitter

JitterHistogram::JitterHistogram() : bins_(kBins + 1, 0) {}

void JitterHistogram::add(std::chrono::nanoseconds lateness) {
  const int64_t ns = std::max<int64_t>(0, lateness.count());
  ++bins_[static_cast<std::size_t>(std::min<int64_t>(ns / 1000, kBins))];
  ++count_;
  max_ns_ = std::max(max_ns_, ns);
}

double JitterHistogram::quantileUs(double q) const {
  if (count_ == 0) return 0.0;
  // The smallest bin whose cumulative count reaches ceil(q * n) samples.
  const auto need = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(q * static_cast<double>(count_))));
  int64_t seen = 0;
  for (int64_t b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen >= need) return static_cast<double>(b);
  }
  return maxUs();  // in the overflow bin: beyond 20 ms, the largest is the honest figure
}

// ---------------------------------------------------------------- the plant's figures

RealtimeStats::RealtimeStats(double speed, double step_s, int64_t command_period_ticks, int64_t delay_ticks)
    : speed_(speed),
      period_(std::chrono::nanoseconds(std::llround(step_s / speed * 1e9))),
      command_period_(std::max<int64_t>(1, command_period_ticks)),
      delay_(delay_ticks) {}

RealtimeClock::time_point RealtimeStats::due(int64_t tick) const {
  if (!anchored_) return RealtimeClock::time_point{};  // long past: at once
  return t0_ + std::chrono::duration_cast<RealtimeClock::duration>(period_ * tick);
}

void RealtimeStats::tickStarted(int64_t tick) {
  const auto now = RealtimeClock::now();
  if (!anchored_) {
    if (tick < kWarmupTicks) return;
    t0_ = now - std::chrono::duration_cast<RealtimeClock::duration>(period_ * tick);
    anchored_ = true;
  }
  const auto late = std::chrono::duration_cast<std::chrono::nanoseconds>(now - due(tick));
  jitter_.add(late);
  ++ticks_;
  if (late > period_) ++overruns_;
}

void RealtimeStats::commandArrived(int64_t command_tick, int64_t plant_tick) {
  ++received_;
  if (command_tick + delay_ < plant_tick) ++late_;
  newest_command_ = std::max(newest_command_, command_tick);
}

void RealtimeStats::inputChosen(int64_t tick) {
  if (newest_command_ < 0 || tick < delay_ || (tick - delay_) % command_period_ != 0) return;
  ++due_;
  if (newest_command_ < tick - delay_) ++misses_;
}

void RealtimeStats::fill(realtime_t& m) const {
  m.speed = speed_;
  m.period_s = std::chrono::duration<double>(period_).count();
  m.ticks = ticks_;
  m.jitter_p50_us = jitter_.quantileUs(0.50);
  m.jitter_p99_us = jitter_.quantileUs(0.99);
  m.jitter_max_us = jitter_.maxUs();
  m.overruns = overruns_;
  m.commands_received = received_;
  m.commands_due = due_;
  m.deadline_misses = misses_;
  m.late_commands = late_;
}

}  // namespace aerocosim
