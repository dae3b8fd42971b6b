#include "logger/logger_component.h"

#include <sys/stat.h>

#include <cstdio>
#include <map>

#include "cosim/channels.h"

namespace aerocosim {

LoggerComponent::LoggerComponent(lcm::LCM& lcm, const Scenario& scenario, const std::string& log_path)
    : LockstepParticipant(lcm, "logger", Schedule{scenario.lockstep.logger_period_ticks, 0}, scenario,
                          Listen::Everything),
      path_(log_path) {
  struct stat st;
  if (::stat(log_path.c_str(), &st) == 0)
    throw std::runtime_error("logger: " + log_path + " already exists; choose another --out directory");
  log_ = std::make_unique<lcm::LogFile>(log_path, "w");
  if (!log_->good()) throw std::runtime_error("logger: cannot create " + log_path);
}

void LoggerComponent::onRawMessage(const std::string& channel, const lcm::ReceiveBuffer* rbuf) {
  if (!log_ || channels::isTimingDependent(channel)) return;
  RawHeader h;
  if (!peekHeader(rbuf->data, rbuf->data_size, h)) return;
  held_.push_back(Held{channel, h.seq, h.sim_time_ns / 1000,
                       std::string(static_cast<const char*>(rbuf->data), rbuf->data_size)});
}

void LoggerComponent::write(const Held& h) {
  lcm::LogEvent ev;
  ev.eventnum = events_;
  ev.timestamp = h.utime;  // [us] sim time: lcm-logplayer replays at sim speed
  ev.channel = h.channel;
  ev.datalen = static_cast<int32_t>(h.bytes.size());
  ev.data = const_cast<char*>(h.bytes.data());
  if (log_->writeEvent(&ev) != 0) throw std::runtime_error("logger: write failed on " + path_ + " (disk full?)");
  ++events_;
}

void LoggerComponent::writeCovered(const tick_t& tick) {
  std::map<std::string, int64_t> barrier;
  for (int i = 0; i < tick.n_channels; ++i) barrier[tick.channel[i]] = tick.last_seq[i];
  std::deque<Held> later;
  for (auto& h : held_) {
    const auto it = barrier.find(h.channel);
    if (it != barrier.end() && h.seq <= it->second)
      write(h);
    else
      later.push_back(std::move(h));
  }
  held_.swap(later);
  // What a barrier covers reaches the disk within 0.2 s of wall time: a logger killed by
  // SIGKILL (or a crash of the machine's power) loses at most that much of the run.
  if (WallClock::now() - last_flush_ > std::chrono::milliseconds(200)) {
    std::fflush(log_->getFilePtr());
    last_flush_ = WallClock::now();
  }
}

void LoggerComponent::onFinal(const tick_t& tick) {
  writeCovered(tick);
  for (const auto& h : held_)  // the final tick itself; what came after it stays out
    if (h.channel == channels::kTick && h.seq == tick.header.seq) write(h);
  held_.clear();
  log_.reset();  // flush and close before answering the final tick
}

}  // namespace aerocosim
