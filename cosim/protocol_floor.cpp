#include "cosim/protocol_floor.h"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

#include "aerocosim/done_t.hpp"

#include "cosim/channels.h"
#include "cosim/run_log.h"

namespace aerocosim {

std::unique_ptr<RecordedOutputs> RecordedOutputs::fromEnvironment(const std::string& participant) {
  const char* path = std::getenv("AEROCOSIM_PROTOCOL_FLOOR");
  if (!path || !*path) return nullptr;
  return std::make_unique<RecordedOutputs>(path, participant);
}

RecordedOutputs::RecordedOutputs(const std::string& log_path, const std::string& participant) {
  const auto isProtocol = [](const std::string& ch) {
    return channels::startsWith(ch, channels::kDonePrefix) || channels::startsWith(ch, channels::kHealthPrefix) ||
           channels::isTimingDependent(ch);
  };
  std::set<std::string> mine;
  const std::string done = channels::forParticipant(channels::kDonePrefix, participant);
  if (participant == "plant") mine.insert(channels::kPlantState);
  for (int pass = 0; pass < 2; ++pass) {  // 1: which channels are this participant's; 2: their messages
    RunLog log(log_path);
    while (const RunLog::Event* e = log.next()) {
      if (pass == 0 && participant != "plant" && e->channel == done) {
        done_t d;
        if (!decodeChecked(e->data, e->datalen, d)) throw std::runtime_error(log_path + ": undecodable " + done);
        for (const auto& ch : d.channel)
          if (!isProtocol(ch)) mine.insert(ch);
      }
      if (pass == 1 && mine.count(e->channel)) {
        RawHeader h;
        if (!peekHeader(e->data, static_cast<std::size_t>(e->datalen), h)) continue;
        messages_.push_back({h.tick, e->channel, std::string(reinterpret_cast<const char*>(e->data), e->datalen)});
      }
    }
  }
  if (messages_.empty())
    throw std::runtime_error("AEROCOSIM_PROTOCOL_FLOOR: " + log_path + " holds no messages of the " + participant);
  std::stable_sort(messages_.begin(), messages_.end(),
                   [](const Recorded& a, const Recorded& b) { return a.tick < b.tick; });
}

void RecordedOutputs::publishAt(int64_t tick, int64_t sim_time_ns, Publisher& out) const {
  auto it = std::lower_bound(messages_.begin(), messages_.end(), tick,
                             [](const Recorded& r, int64_t t) { return r.tick < t; });
  for (; it != messages_.end() && it->tick == tick; ++it)
    out.publishEncoded(it->channel, it->bytes.data(), it->bytes.size(), tick, sim_time_ns);
}

}  // namespace aerocosim
