#pragma once
/// @file
/// The logger: records every channel (all but the start-up hellos) to an LCM event log,
/// time-stamped with each message's sim time, so lcm-logplayer replays it at sim speed.
/// It takes part in the lockstep, so the run cannot end before everything is written.
/// Messages are written when a barrier covers them: the log holds exactly what was
/// published before the final tick, whatever the transport's timing (deterministic logs).

#include <lcm/lcm-cpp.hpp>

#include <deque>
#include <memory>
#include <string>

#include "cosim/lockstep.h"
#include "cosim/scenario.h"

namespace aerocosim {

class LoggerComponent : public LockstepParticipant {
 public:
  /// Writes to log_path (created; an existing file is an error, nothing is overwritten).
  LoggerComponent(lcm::LCM& lcm, const Scenario& scenario, const std::string& log_path);
  int64_t eventsWritten() const { return events_; }

 private:
  struct Held {
    std::string channel;
    int64_t seq;
    int64_t utime;
    std::string bytes;
  };
  void onTick(const tick_t& tick) override { writeCovered(tick); }
  void onFinal(const tick_t& tick) override;
  void onRawMessage(const std::string& channel, const lcm::ReceiveBuffer* rbuf) override;
  /// Writes, in arrival order, the held messages the tick's barrier covers.
  void writeCovered(const tick_t& tick);
  void write(const Held& h);

  std::deque<Held> held_;
  std::string path_;
  std::unique_ptr<lcm::LogFile> log_;
  WallClock::time_point last_flush_ = WallClock::now();
  int64_t events_ = 0;
};

}  // namespace aerocosim
