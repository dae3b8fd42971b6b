#pragma once
/// @file
/// What the bus (cosim/bus.h) sends and receives through: raw bytes on named channels, behind
/// one seam:
///  - LcmTransport: an lcm::LCM (memq:// or file:// for tests, udpm:// by liblcm's own provider);
///    between processes the runtime speaks udpm itself (cosim/udpm_transport.h);
///  - DirectTransport (cosim/direct_transport.h): every component of a run in one process, by
///    function call.
/// Channels are interned: a name is resolved to a ChannelId once, and the hot paths (publish,
/// dispatch, sequence tracking) index arrays by id instead of searching maps of names.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <lcm/lcm-cpp.hpp>

namespace aerocosim {

using ChannelId = int32_t;

class Transport {
 public:
  /// A subscriber: called with the channel and the bytes (valid during the call only).
  using Handler = void (*)(void* context, ChannelId channel, const lcm::ReceiveBuffer* rbuf);

  virtual ~Transport() = default;
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  /// The id of a channel name on this transport (interned on first use; ids are dense from 0).
  ChannelId channelId(const std::string& name);
  /// The id if the name is interned already, else -1 (a view: the bytes of a datagram will do).
  ChannelId findChannel(std::string_view name) const;
  const std::string& channelName(ChannelId id) const { return *names_[static_cast<std::size_t>(id)]; }
  std::size_t channelCount() const { return names_.size(); }

  /// Sends bytes on a channel; false if the system refused (the caller counts and retries).
  virtual bool publish(ChannelId channel, const void* data, std::size_t size) = 0;
  /// Subscribes to one channel, or (pattern) to every channel whose whole name matches an
  /// LCM-style regular expression. Returns a handle for unsubscribe().
  virtual int subscribe(ChannelId channel, Handler handler, void* context) = 0;
  virtual int subscribePattern(const std::string& regex, Handler handler, void* context) = 0;
  virtual void unsubscribe(int handle) = 0;
  /// Dispatches waiting messages: > 0 some were handled, 0 none within timeout_ms, < 0 error.
  virtual int handleTimeout(int timeout_ms) = 0;
  /// A descriptor that turns readable when a message waits (for a loop that also waits for a
  /// clock, as the paced plant does); -1 if there is none (then call handleTimeout(0)).
  virtual int waitFd() { return -1; }

 protected:
  /// Called when a name is interned (DirectTransport matches it against its patterns).
  virtual void onNewChannel(ChannelId) {}

 private:
  std::vector<std::unique_ptr<const std::string>> names_;  ///< each name in place for good...
  std::unordered_map<std::string_view, ChannelId> ids_;    ///< ...so these views of them stay valid
};

/// Over an lcm::LCM (not owned).
class LcmTransport final : public Transport {
 public:
  explicit LcmTransport(lcm::LCM& lcm) : lcm_(lcm) {}
  ~LcmTransport() override;

  bool publish(ChannelId channel, const void* data, std::size_t size) override;
  int subscribe(ChannelId channel, Handler handler, void* context) override;
  int subscribePattern(const std::string& regex, Handler handler, void* context) override;
  void unsubscribe(int handle) override;
  int handleTimeout(int timeout_ms) override { return lcm_.handleTimeout(timeout_ms); }
  int waitFd() override { return lcm_.getFileno(); }
  lcm::LCM& lcm() { return lcm_; }
  /// A pattern subscriber hears any name on the bus; names are interned for good, so a flood of
  /// made-up ones is refused beyond this many channels (dropped and counted, never interned).
  static constexpr std::size_t kMaxChannels = 4096;
  int64_t refusedNewChannels() const { return refused_new_channels_; }

 private:
  struct Sub {
    LcmTransport* owner;
    ChannelId channel;  ///< -1: a pattern (the id is looked up from the name per message)
    Handler handler;
    void* context;
    lcm::Subscription* lcm_sub = nullptr;
  };
  static void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel, Sub* sub);
  int add(std::unique_ptr<Sub> sub, const std::string& lcm_channel);

  lcm::LCM& lcm_;
  std::vector<std::unique_ptr<Sub>> subs_;
  int64_t refused_new_channels_ = 0;
};

}  // namespace aerocosim
