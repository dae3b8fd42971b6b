#include "logger/logger_component.h"

#include <sys/stat.h>

#include "cosim/channels.h"
#include "cosim/run_identity.h"

namespace aerocosim {

LoggerComponent::LoggerComponent(lcm::LCM& lcm, const Scenario& scenario, const std::string& log_path)
    : LockstepParticipant(lcm, "logger", Schedule{scenario.lockstep.logger_period_ticks, 0},
                          runIdOf(dumpScenario(scenario)), scenario.lockstep, Listen::Everything),
      path_(log_path) {
  struct stat st;
  if (::stat(log_path.c_str(), &st) == 0)
    throw std::runtime_error("logger: " + log_path + " already exists; choose another --out directory");
  log_ = std::make_unique<lcm::LogFile>(log_path, "w");
  if (!log_->good()) throw std::runtime_error("logger: cannot create " + log_path);
}

void LoggerComponent::onRawMessage(const std::string& channel, const lcm::ReceiveBuffer* rbuf) {
  if (!log_ || channels::startsWith(channel, channels::kHelloPrefix) || channel == channels::kLcmSelfTest) return;
  RawHeader h;
  lcm::LogEvent ev;
  ev.eventnum = events_;
  ev.timestamp = peekHeader(rbuf->data, rbuf->data_size, h) ? h.sim_time_ns / 1000 : 0;  // [us]
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(rbuf->data_size);
  ev.data = rbuf->data;
  if (log_->writeEvent(&ev) != 0) throw std::runtime_error("logger: write failed on " + path_ + " (disk full?)");
  ++events_;
}

void LoggerComponent::onFinal(const tick_t&) {
  log_.reset();  // flush and close before answering the final tick
}

}  // namespace aerocosim
