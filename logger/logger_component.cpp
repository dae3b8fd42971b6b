#include "logger/logger_component.h"

#include <sys/stat.h>

#include <cstring>

#include "cosim/channels.h"

namespace aerocosim {

LoggerComponent::LoggerComponent(BusRef bus, const Scenario& scenario, const std::string& log_path, RunMode mode)
    : LockstepParticipant(bus, "logger", Schedule{scenario.lockstep.logger_period_ticks, 0}, scenario,
                          Listen::Everything, mode),
      path_(log_path) {
  struct stat st;
  if (::stat(log_path.c_str(), &st) == 0)
    throw std::runtime_error("logger: " + log_path + " already exists; choose another --out directory");
  log_ = std::make_unique<LogWriter>(log_path);
}

void LoggerComponent::onRawMessage(ChannelId channel, const lcm::ReceiveBuffer* rbuf) {
  if (!log_) return;
  const auto c = static_cast<std::size_t>(channel);
  if (c >= skip_.size()) skip_.resize(c + 1, -1);
  if (skip_[c] < 0) skip_[c] = channels::isTimingDependent(inbox().bus().channelName(channel)) ? 1 : 0;
  if (skip_[c]) return;
  RawHeader h;
  if (!peekHeader(rbuf->data, rbuf->data_size, h)) return;
  if (realtime()) {  // as it arrives: nothing to wait for
    log_->write(h.sim_time_ns / 1000, inbox().bus().channelName(channel), rbuf->data, rbuf->data_size);
    ++events_;
    return;
  }
  if (n_held_ == held_.size()) held_.emplace_back();
  Held& e = held_[n_held_++];
  e.channel = channel;
  e.seq = h.seq;
  e.utime = h.sim_time_ns / 1000;
  if (e.bytes.size() < rbuf->data_size) e.bytes.resize(rbuf->data_size);
  std::memcpy(e.bytes.data(), rbuf->data, rbuf->data_size);
  e.size = rbuf->data_size;
}

void LoggerComponent::write(const Held& h) {
  // [us] sim time as the time stamp: lcm-logplayer replays at sim speed.
  log_->write(h.utime, inbox().bus().channelName(h.channel), h.bytes.data(), h.size);
  ++events_;
}

void LoggerComponent::writeCovered() {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n_held_; ++i) {
    if (held_[i].seq <= covered(held_[i].channel))
      write(held_[i]);
    else
      std::swap(held_[kept++], held_[i]);  // still waiting: moves up, in order
  }
  n_held_ = kept;
  flushIfDue();
}

void LoggerComponent::flushIfDue() {
  // What a barrier covers reaches the disk within 0.2 s of wall time: a logger killed by
  // SIGKILL (or a crash of the machine's power) loses at most that much of the run.
  if (log_ && WallClock::now() - last_flush_ > std::chrono::milliseconds(200)) {
    log_->flush();
    last_flush_ = WallClock::now();
  }
}

void LoggerComponent::onFinal(const tick_t& tick) {
  if (realtime()) return;  // what was sent on the final tick is still coming: closed in onEnd()
  writeCovered();
  const ChannelId tick_channel = inbox().bus().channelId(channels::kTick);
  for (std::size_t i = 0; i < n_held_; ++i)  // the final tick itself; what came after it stays out
    if (held_[i].channel == tick_channel && held_[i].seq == tick.header.seq) write(held_[i]);
  n_held_ = 0;
  closeLog();  // before answering the final tick
}

void LoggerComponent::closeLog() {
  if (!log_) return;
  log_->close();
  log_.reset();
}

}  // namespace aerocosim
