#include "cosim/transport.h"

#include <cstring>
#include <stdexcept>

namespace aerocosim {

ChannelId Transport::channelId(const std::string& name) {
  const auto it = ids_.find(name);
  if (it != ids_.end()) return it->second;
  const auto id = static_cast<ChannelId>(names_.size());
  names_.push_back(name);
  ids_.emplace(name, id);
  onNewChannel(id);
  return id;
}

ChannelId Transport::findChannel(const std::string& name) const {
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

// ------------------------------------------------------------------ in one process

bool DirectTransport::matches(const Sub& s, ChannelId id) const {
  return s.pattern ? std::regex_match(channelName(id), s.regex) : s.channel == id;
}

void DirectTransport::onNewChannel(ChannelId id) {
  by_channel_.emplace_back();
  for (std::size_t i = 0; i < subs_.size(); ++i)
    if (subs_[i].active && matches(subs_[i], id)) by_channel_[static_cast<std::size_t>(id)].push_back(static_cast<int>(i));
}

int DirectTransport::subscribe(ChannelId channel, Handler handler, void* context) {
  Sub s;
  s.handler = handler;
  s.context = context;
  s.active = true;
  s.channel = channel;
  subs_.push_back(std::move(s));
  const int handle = static_cast<int>(subs_.size()) - 1;
  by_channel_[static_cast<std::size_t>(channel)].push_back(handle);
  return handle;
}

int DirectTransport::subscribePattern(const std::string& regex, Handler handler, void* context) {
  Sub s;
  s.handler = handler;
  s.context = context;
  s.active = true;
  s.pattern = true;
  s.regex = std::regex(regex, std::regex::ECMAScript | std::regex::optimize);
  subs_.push_back(std::move(s));
  const int handle = static_cast<int>(subs_.size()) - 1;
  for (std::size_t id = 0; id < by_channel_.size(); ++id)
    if (matches(subs_.back(), static_cast<ChannelId>(id))) by_channel_[id].push_back(handle);
  return handle;
}

void DirectTransport::unsubscribe(int handle) {
  if (handle < 0 || handle >= static_cast<int>(subs_.size())) return;
  subs_[static_cast<std::size_t>(handle)].active = false;
  for (auto& list : by_channel_)
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i] == handle) list.erase(list.begin() + static_cast<std::ptrdiff_t>(i--));
}

bool DirectTransport::publish(ChannelId channel, const void* data, std::size_t size) {
  if (count_ == ring_.size()) {  // full: grow, keeping the queue's order (rare: start-up)
    std::vector<Slot> bigger(ring_.size() < 16 ? 64 : 2 * ring_.size());
    for (std::size_t i = 0; i < count_; ++i) bigger[i] = std::move(ring_[(head_ + i) % ring_.size()]);
    ring_.swap(bigger);
    head_ = 0;
  }
  Slot& s = ring_[(head_ + count_) % ring_.size()];
  s.channel = channel;
  if (s.bytes.size() < size) s.bytes.resize(size);
  if (size > 0) std::memcpy(s.bytes.data(), data, size);
  s.size = size;
  s.encoded_here = false;
  ++count_;
  ++published_;
  return true;
}

int DirectTransport::handleTimeout(int) {
  if (count_ == 0) return 0;
  // The message stays at the head of the queue while its subscribers run: what they publish
  // goes behind it, and a growth of the ring moves the slot's vector, not its bytes.
  const Slot& s = ring_[head_];
  const ChannelId channel = s.channel;
  const lcm::ReceiveBuffer rb{const_cast<char*>(s.bytes.data()), static_cast<uint32_t>(s.size), 0};
  struct Pop {  // even if a handler throws
    DirectTransport& t;
    bool was_encoded_here;
    ~Pop() {
      t.head_ = (t.head_ + 1) % t.ring_.size();
      --t.count_;
      t.dispatching_encoded_here_ = was_encoded_here;
    }
  } pop{*this, dispatching_encoded_here_};
  dispatching_encoded_here_ = s.encoded_here;
  // Indexed afresh each time: a handler may subscribe or intern a channel (vectors grow).
  const auto c = static_cast<std::size_t>(channel);
  for (std::size_t i = 0; i < by_channel_[c].size(); ++i) {
    const Sub& sub = subs_[static_cast<std::size_t>(by_channel_[c][i])];
    if (sub.active) sub.handler(sub.context, channel, &rb);
  }
  return 1;
}

}  // namespace aerocosim
