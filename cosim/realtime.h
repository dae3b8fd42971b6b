#pragma once
/// @file
/// Real-time mode (docs/realtime.md; docs/architecture.md, execution modes): the plant paces its ticks
/// to the wall clock, at `speed` times real time, and the other components run free (no
/// barrier, no done_t): they act when the plant's TICK of one of their ticks arrives, on the
/// newest inputs they have. The plant applies the newest command that has arrived when its tick
/// comes, holds the last one otherwise and counts the miss. Runs are not deterministic.
///
/// Here: the mode as the processes are told it, the pacer (sleep, then a short spin, to an
/// absolute wall time) and the plant's timing figures (tick jitter percentiles, deadline misses)
/// that travel on REALTIME (realtime_t).

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "aerocosim/realtime_t.hpp"

namespace aerocosim {

/// How a run is clocked: lockstep (realtime_speed 0, the default) or real time at a speed.
struct RunMode {
  double realtime_speed = 0.0;  ///< sim seconds per wall second; 0: lockstep
  bool realtime() const { return realtime_speed > 0.0; }
};

using RealtimeClock = std::chrono::steady_clock;

/// Puts the calling process under SCHED_FIFO at `priority` (1..99) with its memory locked
/// (no page fault on the tick path): what a real-time run asks for with --rt-priority. Needs
/// root or CAP_SYS_NICE; returns why not ("" on success), the run then goes on without.
std::string useRealtimeScheduling(int priority);

/// How long before a deadline the pacer stops sleeping and spins: the kernel's wake-up
/// latency under load is tens of microseconds, a spin this short costs little CPU.
constexpr auto kSpinBefore = std::chrono::microseconds(80);

/// Sleeps (clock_nanosleep, TIMER_ABSTIME on CLOCK_MONOTONIC, which steady_clock reads) until
/// kSpinBefore ahead of `when`, then spins to it. Returns at once if `when` has passed.
void sleepUntil(RealtimeClock::time_point when);

/// Lateness of tick starts, binned by the microsecond up to 20 ms (beyond: one overflow bin and
/// the exact maximum): percentiles without keeping every sample, no allocation per tick.
class JitterHistogram {
 public:
  JitterHistogram();
  void add(std::chrono::nanoseconds lateness);
  int64_t count() const { return count_; }
  /// The q-quantile (0..1) [us], to the microsecond (the bin's lower edge); 0 with no samples.
  double quantileUs(double q) const;
  double maxUs() const { return max_ns_ * 1e-3; }

 private:
  static constexpr int64_t kBins = 20000;  ///< 1 us each
  std::vector<int64_t> bins_;              ///< kBins + 1 (the last: overflow)
  int64_t count_ = 0, max_ns_ = 0;
};

/// Ticks run before the wall clock is anchored, as fast as they can and out of the jitter
/// figures: the first message on each channel sizes its resend history (4096 slots, cosim/bus.h)
/// and the first integration sets SUNDIALS up, one-time costs of tens of milliseconds that
/// fall on the first ticks of every component. From this tick on, tick k is due at
/// t_anchor + (k - kWarmupTicks) * step / speed.
constexpr int64_t kWarmupTicks = 20;

/// The plant's real-time bookkeeping: the schedule of its ticks, their lateness, and the
/// commands against their deadlines.
class RealtimeStats {
 public:
  /// step_s: the plant step; command_period_ticks: the controller's period (its commands are
  /// due every period ticks); delay_ticks: a command of tick k is due at tick k + delay.
  RealtimeStats(double speed, double step_s, int64_t command_period_ticks, int64_t delay_ticks);

  /// When tick k is due on the wall clock (during the warm-up: at once).
  RealtimeClock::time_point due(int64_t tick) const;
  /// Tick k has started now: its lateness is recorded (the warm-up's last tick anchors the clock).
  void tickStarted(int64_t tick);
  /// A valid command of tick `command_tick` arrived while the plant is at tick `plant_tick`
  /// (the input of ticks before plant_tick is already chosen): late if its due tick has passed.
  void commandArrived(int64_t command_tick, int64_t plant_tick);
  /// The plant chooses the input of tick k: counts a miss if a command was due and none that
  /// new has arrived (the last stays held). Misses count from the first command on: before
  /// it, the plant holds its initial input by design.
  void inputChosen(int64_t tick);
  /// The figures so far, as a message (its header is the publisher's).
  void fill(realtime_t& m) const;

 private:
  double speed_;
  std::chrono::nanoseconds period_;
  int64_t command_period_, delay_;
  RealtimeClock::time_point t0_;  ///< when tick 0 would have been due (set at the end of the warm-up)
  bool anchored_ = false;
  JitterHistogram jitter_;
  int64_t ticks_ = 0, overruns_ = 0, due_ = 0, misses_ = 0, late_ = 0, received_ = 0;
  int64_t newest_command_ = -1;  ///< the newest command tick received (-1: none yet)
};

}  // namespace aerocosim
