#pragma once
/// @file
/// The transport of a run whose components are all in one process: a publish copies the
/// encoded bytes into a queue (buffers reused, no allocation in steady state) and handle()
/// hands them to the subscribers by function call: no pipe, no wake-up, no syscall per message.
/// Delivery order is memq's (one FIFO queue, subscribers in subscription order), so the
/// payloads of a run are the same as over memq or udpm.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cosim/subscription_table.h"
#include "cosim/transport.h"

namespace aerocosim {

/// Not thread-safe: one thread drives it.
class DirectTransport final : public Transport {
 public:
  DirectTransport() = default;
  bool publish(ChannelId channel, const void* data, std::size_t size) override;
  /// The same for bytes that an lcm-gen encode of this process just produced (Publisher): they
  /// decode exactly as the type their fingerprint names, so a subscriber that only checks them
  /// (a raw listener: the logger) may skip its check's decode (dispatchingEncodedHere()).
  bool publishEncodedHere(ChannelId channel, const void* data, std::size_t size) {
    publish(channel, data, size);
    ring_[(head_ + count_ - 1) % ring_.size()].encoded_here = true;
    return true;
  }
  /// During a dispatch: whether the message was published by publishEncodedHere().
  bool dispatchingEncodedHere() const { return dispatching_encoded_here_; }
  int subscribe(ChannelId channel, Handler handler, void* context) override {
    return table_.add(*this, channel, handler, context);
  }
  int subscribePattern(const std::string& regex, Handler handler, void* context) override {
    return table_.addPattern(*this, regex, handler, context);
  }
  void unsubscribe(int handle) override { table_.remove(handle); }
  /// Dispatches the oldest waiting message (as memq's handle does): 1, or 0 if none waits.
  int handleTimeout(int timeout_ms) override;
  /// Messages published so far (for benchmarks: messages per sim second).
  int64_t published() const { return published_; }

 private:
  struct Slot {
    ChannelId channel = -1;
    std::vector<char> bytes;  ///< capacity kept between uses
    std::size_t size = 0;
    bool encoded_here = false;
  };
  void onNewChannel(ChannelId id) override { table_.onNewChannel(*this, id); }

  SubscriptionTable table_;
  std::vector<Slot> ring_;  ///< queue [head_, head_ + count_) modulo size
  std::size_t head_ = 0, count_ = 0;
  int64_t published_ = 0;
  bool dispatching_encoded_here_ = false;
};

}  // namespace aerocosim
