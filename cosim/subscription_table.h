#pragma once
/// @file
/// Who gets a channel's messages, for a transport that dispatches itself (DirectTransport in one
/// process, UdpmTransport between processes): subscriptions to one channel or to an LCM-style
/// pattern (a whole-name regular expression; "PREFIX.*" is matched without the regex), kept per
/// channel id so a message is handed out by indexing, in subscription order, as liblcm does.

#include <cstddef>
#include <regex>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "cosim/transport.h"

namespace aerocosim {

class SubscriptionTable {
 public:
  struct Subscription {
    Transport::Handler handler = nullptr;
    void* context = nullptr;
    bool active = false;
    bool pattern = false;
    bool literal_prefix = false;  ///< a pattern "PREFIX.*" (no regex characters in PREFIX)
    std::string prefix;
    std::regex regex;
    ChannelId channel = -1;  ///< not a pattern: its channel
  };

  /// A subscription to one channel (interned on `t`); returns its handle.
  int add(const Transport& t, ChannelId channel, Transport::Handler handler, void* context);
  /// A subscription to every channel, interned or to come, whose whole name matches `regex`.
  int addPattern(const Transport& t, const std::string& regex, Transport::Handler handler, void* context);
  /// Ends a subscription (an unknown or ended handle is ignored).
  void remove(int handle);
  /// A channel was interned on `t`: the patterns that match it subscribe to it.
  void onNewChannel(const Transport& t, ChannelId id);

  /// Whether some active pattern matches a name (one not interned yet: worth interning?).
  bool patternWants(const std::string& name) const;
  /// Hands a message to the channel's subscribers; false if it has none.
  bool deliver(ChannelId channel, const lcm::ReceiveBuffer& rb) const;
  const std::vector<Subscription>& subscriptions() const { return subs_; }

 private:
  bool matches(const Subscription& s, const std::string& name, ChannelId id) const;

  std::vector<Subscription> subs_;
  std::vector<std::vector<int>> by_channel_;  ///< channel id -> subscriptions, in subscription order
};

}  // namespace aerocosim
