#include "tools/log_compare.h"

#include <lcm/lcm-cpp.hpp>

#include <map>
#include <stdexcept>
#include <vector>

#include "cosim/channels.h"

namespace aerocosim {
namespace {

using Payloads = std::map<std::string, std::vector<std::string>>;

Payloads readPayloads(const std::string& path, const std::set<std::string>& ignore) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error(path + ": cannot open the log");
  Payloads p;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ignore.count(ev->channel) || channels::isTimingDependent(ev->channel)) continue;
    p[ev->channel].emplace_back(static_cast<const char*>(ev->data), static_cast<std::size_t>(ev->datalen));
  }
  return p;
}

}  // namespace

LogComparison compareLogs(const std::string& log_a, const std::string& log_b, const std::set<std::string>& ignore) {
  const Payloads a = readPayloads(log_a, ignore), b = readPayloads(log_b, ignore);
  LogComparison r;
  auto differ = [&](const std::string& what) {
    r.identical = false;
    r.first_difference = what;
    return r;
  };
  for (const auto& [ch, msgs] : a) {
    const auto it = b.find(ch);
    if (it == b.end()) return differ("channel " + ch + " only in " + log_a);
    if (it->second.size() != msgs.size())
      return differ("channel " + ch + ": " + std::to_string(msgs.size()) + " vs " + std::to_string(it->second.size()) +
                    " messages");
    for (std::size_t i = 0; i < msgs.size(); ++i) {
      if (msgs[i] != it->second[i]) return differ("channel " + ch + ": message " + std::to_string(i) + " differs");
      ++r.messages_compared;
    }
  }
  for (const auto& [ch, msgs] : b)
    if (!a.count(ch)) return differ("channel " + ch + " only in " + log_b);
  return r;
}

}  // namespace aerocosim
