#pragma once
/// @file
/// The bus seam: a Publisher that stamps the time header and numbers each channel's
/// messages, and an Inbox that decodes subscriptions and tracks what has arrived.

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerocosim {

/// The time header as it sits at the start of every encoded aerocosim message.
struct RawHeader {
  int64_t sim_time_ns = 0;
  int64_t tick = 0;
  int64_t seq = 0;
  int64_t run_id = 0;
};
/// Reads the header from an encoded message (after its 8-byte type fingerprint).
bool peekHeader(const void* data, std::size_t size, RawHeader& out);

/// Last sequence number per channel (-1: nothing yet).
using SeqMap = std::map<std::string, int64_t>;

class Publisher {
 public:
  Publisher(lcm::LCM& lcm, int64_t run_id) : lcm_(lcm), run_id_(run_id) {}

  template <typename Msg>
  void publish(const std::string& channel, Msg& msg, int64_t tick, int64_t sim_time_ns) {
    int64_t& seq = last_seq_.try_emplace(channel, -1).first->second;
    msg.header.sim_time_ns = sim_time_ns;
    msg.header.tick = tick;
    msg.header.seq = ++seq;
    msg.header.run_id = run_id_;
    if (lcm_.publish(channel, &msg) != 0) throw std::runtime_error("LCM publish failed on channel " + channel);
  }
  const SeqMap& lastSeq() const { return last_seq_; }
  int64_t runId() const { return run_id_; }

 private:
  lcm::LCM& lcm_;
  int64_t run_id_;
  SeqMap last_seq_;
};

/// Subscriptions of one component. Every received message updates the channel's
/// sequence record (gaps count as lost) before the typed handler runs.
class Inbox {
 public:
  explicit Inbox(lcm::LCM& lcm) : lcm_(lcm) {}
  ~Inbox();
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  template <typename Msg>
  void on(const std::string& channel, std::function<void(const Msg&)> handler) {
    auto decode = [handler, channel](const lcm::ReceiveBuffer* rbuf) {
      Msg msg;
      if (msg.decode(rbuf->data, 0, rbuf->data_size) < 0)
        throw std::runtime_error("cannot decode a message on channel " + channel + " (type mismatch?)");
      handler(msg);
    };
    add(channel, std::move(decode));
  }
  /// Every channel (the logger): the raw bytes.
  void onAny(std::function<void(const std::string&, const lcm::ReceiveBuffer*)> handler);
  /// Called after each message, whatever its channel (participants re-check their barrier).
  void afterEach(std::function<void()> f) { after_each_ = std::move(f); }

  bool subscribesTo(const std::string& channel) const;
  int64_t lastSeq(const std::string& channel) const;
  int64_t lostMessages() const { return lost_; }
  /// The first gap seen, e.g. "PLANT_STATE: seq 41..41 missing" (empty if none).
  const std::string& firstGap() const { return first_gap_; }

 private:
  void add(const std::string& channel, std::function<void(const lcm::ReceiveBuffer*)> f);
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  lcm::LCM& lcm_;
  std::vector<lcm::Subscription*> subs_;
  std::map<std::string, std::function<void(const lcm::ReceiveBuffer*)>> typed_;
  std::function<void(const std::string&, const lcm::ReceiveBuffer*)> any_;
  std::function<void()> after_each_;
  SeqMap seen_;
  int64_t lost_ = 0;
  std::string first_gap_;
};

}  // namespace aerocosim
