#include "cosim/direct_transport.h"

#include <cstring>

namespace aerocosim {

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
  table_.deliver(channel, rb);
  return 1;
}

}  // namespace aerocosim
