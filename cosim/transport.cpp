#include "cosim/transport.h"

#include <cstring>
#include <stdexcept>

namespace aerocosim {

ChannelId Transport::channelId(const std::string& name) {
  const auto it = ids_.find(name);
  if (it != ids_.end()) return it->second;
  const auto id = static_cast<ChannelId>(names_.size());
  names_.push_back(std::make_unique<const std::string>(name));
  ids_.emplace(std::string_view(*names_.back()), id);
  onNewChannel(id);
  return id;
}

ChannelId Transport::findChannel(std::string_view name) const {
  const auto it = ids_.find(name);
  return it == ids_.end() ? -1 : it->second;
}

// ------------------------------------------------------------------ over lcm::LCM

LcmTransport::~LcmTransport() {
  for (auto& s : subs_)
    if (s && s->lcm_sub) lcm_.unsubscribe(s->lcm_sub);
}

bool LcmTransport::publish(ChannelId channel, const void* data, std::size_t size) {
  return lcm_.publish(channelName(channel), data, static_cast<unsigned int>(size)) == 0;
}

void LcmTransport::onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel, Sub* sub) {
  ChannelId id = sub->channel;
  if (id < 0) {
    LcmTransport& t = *sub->owner;
    id = t.findChannel(channel);
    if (id < 0) {
      if (t.channelCount() >= kMaxChannels) {
        ++t.refused_new_channels_;
        return;
      }
      id = t.channelId(channel);
    }
  }
  sub->handler(sub->context, id, rbuf);
}

int LcmTransport::add(std::unique_ptr<Sub> sub, const std::string& lcm_channel) {
  sub->lcm_sub = lcm_.subscribeFunction(lcm_channel, &LcmTransport::onMessage, sub.get());
  subs_.push_back(std::move(sub));
  return static_cast<int>(subs_.size()) - 1;
}

int LcmTransport::subscribe(ChannelId channel, Handler handler, void* context) {
  // The exact name as an LCM regex: the aerocosim channel names hold no regex characters.
  return add(std::make_unique<Sub>(Sub{this, channel, handler, context}), channelName(channel));
}

int LcmTransport::subscribePattern(const std::string& regex, Handler handler, void* context) {
  return add(std::make_unique<Sub>(Sub{this, -1, handler, context}), regex);
}

void LcmTransport::unsubscribe(int handle) {
  if (handle < 0 || handle >= static_cast<int>(subs_.size()) || !subs_[handle]) return;
  lcm_.unsubscribe(subs_[handle]->lcm_sub);
  subs_[handle].reset();
}

}  // namespace aerocosim
