#include "cosim/subscription_table.h"

#include "cosim/lcm_channel_filter.h"

namespace aerocosim {

bool SubscriptionTable::matches(const Subscription& s, const std::string& name, ChannelId id) const {
  if (!s.active) return false;
  if (!s.pattern) return s.channel == id;
  if (s.literal_prefix) return name.compare(0, s.prefix.size(), s.prefix) == 0;
  return std::regex_match(name, s.regex);
}

int SubscriptionTable::add(const Transport& t, ChannelId channel, Transport::Handler handler, void* context) {
  Subscription s;
  s.handler = handler;
  s.context = context;
  s.active = true;
  s.channel = channel;
  subs_.push_back(std::move(s));
  const int handle = static_cast<int>(subs_.size()) - 1;
  if (by_channel_.size() < t.channelCount()) by_channel_.resize(t.channelCount());
  by_channel_[static_cast<std::size_t>(channel)].push_back(handle);
  return handle;
}

int SubscriptionTable::addPattern(const Transport& t, const std::string& regex, Transport::Handler handler,
                                  void* context) {
  Subscription s;
  s.handler = handler;
  s.context = context;
  s.active = true;
  s.pattern = true;
  s.literal_prefix = literalPrefixOf(regex, s.prefix);
  if (!s.literal_prefix) s.regex = std::regex(regex, std::regex::ECMAScript | std::regex::optimize);
  subs_.push_back(std::move(s));
  const int handle = static_cast<int>(subs_.size()) - 1;
  if (by_channel_.size() < t.channelCount()) by_channel_.resize(t.channelCount());
  for (std::size_t id = 0; id < by_channel_.size(); ++id)
    if (matches(subs_.back(), t.channelName(static_cast<ChannelId>(id)), static_cast<ChannelId>(id)))
      by_channel_[id].push_back(handle);
  return handle;
}

void SubscriptionTable::remove(int handle) {
  if (handle < 0 || handle >= static_cast<int>(subs_.size()) || !subs_[static_cast<std::size_t>(handle)].active) return;
  subs_[static_cast<std::size_t>(handle)].active = false;
  for (auto& list : by_channel_)
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i] == handle) list.erase(list.begin() + static_cast<std::ptrdiff_t>(i--));
}

void SubscriptionTable::onNewChannel(const Transport& t, ChannelId id) {
  if (by_channel_.size() <= static_cast<std::size_t>(id)) by_channel_.resize(static_cast<std::size_t>(id) + 1);
  auto& list = by_channel_[static_cast<std::size_t>(id)];
  for (std::size_t i = 0; i < subs_.size(); ++i)
    if (subs_[i].pattern && matches(subs_[i], t.channelName(id), id)) list.push_back(static_cast<int>(i));
}

bool SubscriptionTable::patternWants(const std::string& name) const {
  for (const auto& s : subs_)
    if (s.pattern && matches(s, name, -1)) return true;
  return false;
}

bool SubscriptionTable::deliver(ChannelId channel, const lcm::ReceiveBuffer& rb) const {
  const auto c = static_cast<std::size_t>(channel);
  if (c >= by_channel_.size() || by_channel_[c].empty()) return false;
  // Indexed afresh each time: a handler may subscribe or intern a channel (the vectors grow).
  for (std::size_t i = 0; i < by_channel_[c].size(); ++i) {
    const Subscription& sub = subs_[static_cast<std::size_t>(by_channel_[c][i])];
    if (sub.active) sub.handler(sub.context, channel, &rb);
  }
  return true;
}

}  // namespace aerocosim
