#include "cosim/channels.h"

#include <cctype>

namespace aerocosim::channels {

std::string forParticipant(const std::string& prefix, const std::string& participant) {
  std::string s = prefix;
  for (unsigned char c : participant) s += static_cast<char>(std::toupper(c));
  return s;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

bool isTimingDependent(const std::string& channel) {
  return startsWith(channel, kHelloPrefix) || startsWith(channel, kResendPrefix) || channel == kLcmSelfTest;
}

bool isWallClock(const std::string& channel) {
  return channel == kHealth || startsWith(channel, kHealthPrefix) || channel == kRealtime;
}

}  // namespace aerocosim::channels
