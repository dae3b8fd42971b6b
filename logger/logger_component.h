#pragma once
/// @file
/// The logger: records every channel (all but the start-up hellos) to an LCM event log,
/// time-stamped with each message's sim time, so lcm-logplayer replays it at sim speed.
/// It takes part in the lockstep, so the run cannot end before everything is written.
/// Messages are written when a barrier covers them: the log holds exactly what was
/// published before the final tick, whatever the transport's timing (deterministic logs).
/// In real time (no barriers) every message is written as it arrives, until the plant's last word.

#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "cosim/lockstep.h"
#include "cosim/scenario.h"
#include "logger/log_writer.h"

namespace aerocosim {

class LoggerComponent : public LockstepParticipant {
 public:
  /// Writes to log_path (created; an existing file is an error, nothing is overwritten).
  LoggerComponent(BusRef bus, const Scenario& scenario, const std::string& log_path, RunMode mode = {});
  int64_t eventsWritten() const { return events_; }

 private:
  /// A message waiting for a barrier to cover it; the pool's buffers keep their capacity.
  struct Held {
    ChannelId channel = -1;
    int64_t seq = 0;
    int64_t utime = 0;
    std::vector<char> bytes;
    std::size_t size = 0;
  };
  void onTick(const tick_t& tick) override { writeCovered(); }
  void onFinal(const tick_t& tick) override;
  void onEnd() override { closeLog(); }
  void closeLog();
  /// At least every 0.2 s of wall time.
  void flushIfDue();
  void onRawMessage(ChannelId channel, const lcm::ReceiveBuffer* rbuf) override;
  /// Writes, in arrival order, the held messages the tick's barrier covers.
  void writeCovered();
  void write(const Held& h);

  std::vector<Held> held_;  ///< [0, n_held_) wait, in arrival order; the rest are spare buffers
  std::size_t n_held_ = 0;
  std::vector<int8_t> skip_;  ///< by channel id: 1 timing chatter (never logged), 0 logged, -1 not looked up
  std::string path_;
  std::unique_ptr<LogWriter> log_;
  WallClock::time_point last_flush_ = WallClock::now();
  int64_t events_ = 0;
};

}  // namespace aerocosim
