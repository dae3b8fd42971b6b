#pragma once
/// @file
/// The bus seam: a Publisher that stamps the time header, numbers each channel's messages
/// and keeps a history to answer resend requests, and an Inbox that delivers each channel's
/// messages exactly once and in order (duplicates dropped, gaps held back and repaired).
///
/// Hostile or stray traffic: anyone on the host can publish on an LCM URL. The Inbox checks
/// every message before it is sequence-tracked or delivered (length, type fingerprint, a full
/// decode) and drops, counts and reports once what fails. No exception ever crosses liblcm's
/// dispatch: with udpm that leaks the dispatched receive buffer and liblcm 1.3.1 later aborts
/// (`ringbuffer.c:212: lcm_ringbuf_dealloc: Assertion rec == ring->head || rec == ring->tail`
/// when the LCM object is destroyed with messages queued, or `lcm.c: lcm_handle: Assertion
/// !lcm->in_handle` at the next handle()). A handler's exception is kept and rethrown outside
/// the dispatch (handleTimeout() below, or the next Inbox / Publisher call made outside it).

#include <lcm/lcm-cpp.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <optional>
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

/// Bytes of the type fingerprint and the time header that lead every aerocosim message.
constexpr std::size_t kMinMessageBytes = 8 + 32;

/// Why the Inbox refused a message.
enum class Reject {
  TooShort,          ///< under kMinMessageBytes (or a length liblcm got wrong)
  WrongFingerprint,  ///< the first 8 bytes are no aerocosim type's hash
  WrongType,         ///< another aerocosim type's fingerprint (valid header, wrong type)
  Undecodable,       ///< right fingerprint, but the bytes do not decode (exactly) as the type
  SeqOutOfReach,     ///< negative seq, or further ahead than any publisher's history reaches
};
constexpr std::size_t kRejectReasons = 5;
/// "too short", "wrong fingerprint"...
const char* rejectName(Reject why);

/// Checks raw bytes as a message of the type with fingerprint `hash`, decoded by `decodes`
/// (true when the bytes decode to exactly their length). nullopt: acceptable.
std::optional<Reject> checkMessage(const void* data, std::size_t size, int64_t hash,
                                   bool (*decodes)(const void*, std::size_t));
/// The message type an aerocosim channel carries, for raw listeners (onAny): its fingerprint
/// and decoder. False for channels that are not ours (LCM_SELF_TEST, other tools' channels).
bool expectedTypeOf(const std::string& channel, int64_t& hash, bool (*&decodes)(const void*, std::size_t));

/// Decodes a whole message of type Msg; false if it does not decode to exactly `size` bytes.
template <typename Msg>
bool decodesAs(const void* data, std::size_t size) {
  if (size > static_cast<std::size_t>(INT32_MAX)) return false;
  try {
    Msg msg;
    return msg.decode(data, 0, static_cast<int>(size)) == static_cast<int>(size);
  } catch (const std::exception&) {  // e.g. an absurd array count: bad_alloc / length_error
    return false;
  }
}

/// A vehicle's channel and its message type, so the checks know them too (a vehicle package
/// declares its channels when it is registered; before any bus is used).
void registerChannelType(const std::string& channel, int64_t hash, bool (*decodes)(const void*, std::size_t));
template <typename Msg>
void registerChannel(const std::string& channel) {
  registerChannelType(channel, Msg::getHash(), &decodesAs<Msg>);
}

/// lcm.handleTimeout(), then rethrows what a bus handler raised meanwhile (see the file note).
int handleTimeout(lcm::LCM& lcm, int timeout_ms);
/// Rethrows (once) the first exception a bus handler raised on this thread and kept.
void rethrowHandlerFailure();

class Publisher {
 public:
  /// name: who publishes (used for the resend-request channel RESEND_<NAME>).
  Publisher(lcm::LCM& lcm, std::string name, int64_t run_id);
  ~Publisher();
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  template <typename Msg>
  void publish(const std::string& channel, Msg& msg, int64_t tick, int64_t sim_time_ns) {
    int64_t& seq = last_seq_.try_emplace(channel, -1).first->second;
    msg.header.sim_time_ns = sim_time_ns;
    msg.header.tick = tick;
    msg.header.seq = ++seq;
    msg.header.run_id = run_id_;
    std::string bytes(static_cast<std::size_t>(msg.getEncodedSize()), '\0');
    if (msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0)
      throw std::runtime_error("cannot encode a message for channel " + channel);
    send(channel, std::move(bytes));
  }
  /// Asks the publisher of `channel` to send seqs first..last again (last -1: to its latest).
  void requestResend(const std::string& channel, int64_t first, int64_t last);
  /// The message most recently published on a channel, again (same bytes, same seq).
  void republishLatest(const std::string& channel);

  /// Fault injection: the n-th, 2n-th... first transmission is not sent (kept in the
  /// history, so a resend repairs it). 0 = off.
  void dropOneIn(int64_t n) { drop_one_in_ = n; }

  const SeqMap& lastSeq() const { return last_seq_; }
  int64_t runId() const { return run_id_; }
  long resendsServed() const { return resends_served_; }
  /// Resend requests this publisher sent (requestResend).
  long resendRequests() const { return resend_requests_; }
  /// Sends the kernel (or liblcm) refused even after kSendAttempts tries: lost messages, which
  /// the history and the resend protocol repair like any other loss. Never an exception.
  long failedSends() const { return failed_sends_; }
  /// Tries that were refused, including those a retry then got through.
  long refusedSendAttempts() const { return refused_attempts_; }
  /// RESEND_* messages of our run id that were not a valid resend request (ignored).
  long rejectedResendRequests() const { return rejected_requests_; }

  static constexpr int kSendAttempts = 3;  ///< tries per transmission before it counts as lost
  static constexpr std::size_t kHistory = 4096;  ///< messages kept per channel for resends

 private:
  void send(const std::string& channel, std::string bytes);
  /// One transmission, retried up to kSendAttempts; false (and counted) if all were refused.
  bool transmit(const std::string& channel, const void* data, std::size_t size);
  void onResendRequest(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void serveResendRequest(const lcm::ReceiveBuffer* rbuf);

  lcm::LCM& lcm_;
  std::string name_;
  int64_t run_id_;
  SeqMap last_seq_;
  std::map<std::string, std::deque<std::string>> history_;
  lcm::Subscription* resend_sub_ = nullptr;
  long resends_served_ = 0, resend_requests_ = 0, failed_sends_ = 0, refused_attempts_ = 0, rejected_requests_ = 0;
  int64_t drop_one_in_ = 0, first_transmissions_ = 0;
};

/// Subscriptions of one component. Messages of each tracked channel are delivered once, in
/// sequence order: a duplicate is dropped, one ahead of a gap is held back while the gap is
/// requested again from its publisher. Before any of that, a message must pass checkMessage()
/// as its channel's type (on<Msg>: Msg; onAny: expectedTypeOf(channel), where known): what
/// fails is counted per reason and channel, reported once per reason on stderr, and never
/// delivered, held or sequence-tracked (a garbage "seq" cannot open a gap). A raw listener
/// hears channels that expectedTypeOf() does not know (LCM_SELF_TEST, other tools') unchecked,
/// as before; a new runtime channel belongs in expectedTypeOf() (bus.cpp), a vehicle's channel
/// is declared by its package (registerChannel<Msg>).
class Inbox {
 public:
  explicit Inbox(lcm::LCM& lcm) : lcm_(lcm) {}
  ~Inbox();
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  template <typename Msg>
  void on(const std::string& channel, std::function<void(const Msg&)> handler) {
    auto decode = [handler](const lcm::ReceiveBuffer* rbuf) {
      Msg msg;
      // Checked on arrival (checkMessage), so this cannot fail; a message that still does
      // not decode is dropped rather than handed on half-filled.
      if (msg.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
      handler(msg);
    };
    add(channel, std::move(decode), Check{Msg::getHash(), &decodesAs<Msg>});
  }
  /// Every channel (the logger): the raw bytes, in per-channel order.
  void onAny(std::function<void(const std::string&, const lcm::ReceiveBuffer*)> handler);
  /// Called after each message, whatever its channel (participants re-check their barrier).
  void afterEach(std::function<void()> f) { after_each_ = std::move(f); }
  /// Messages of another run (another run id on the same LCM URL) are dropped and counted.
  void expectRun(int64_t run_id) { run_id_ = run_id; }
  /// Fault injection: lose the n-th, 2n-th... datagram received, as a full socket would. 0 = off.
  void loseOneIn(int64_t n) { lose_one_in_ = n; }
  int64_t foreignMessages() const { return foreign_; }
  /// Messages refused by the checks (see the class note): in all, for one reason, for one
  /// reason on one channel, and as one line ("TICK: 3 too short, 1 wrong type; ...", empty
  /// if none) for a component's report.
  int64_t rejectedMessages() const;
  int64_t rejectedMessages(Reject why) const;
  int64_t rejectedMessages(const std::string& channel, Reject why) const;
  std::string rejectionSummary() const;
  /// How to ask for missing messages (wired to the owner's Publisher::requestResend).
  void onGap(std::function<void(const std::string&, int64_t, int64_t)> f) { request_resend_ = std::move(f); }

  /// Gated delivery (lockstep participants): typed messages wait in arrival order until
  /// release() lets through those a barrier covers, so what a participant sees at a tick
  /// never depends on how fast the network was. The tick channel itself is never gated.
  void gate(const std::string& ungated_channel) {
    gated_ = true;
    ungated_ = ungated_channel;
  }
  /// Delivers the held messages with seq <= covered[channel] (channels absent: none).
  void release(const std::map<std::string, int64_t>& covered);

  bool subscribesTo(const std::string& channel) const;
  /// Last sequence number delivered in order on a channel (-1: none).
  int64_t lastSeq(const std::string& channel) const;
  /// Messages that had to be requested again (repaired gaps).
  int64_t repairedGaps() const { return repaired_; }
  /// Channels with messages held back behind a gap, e.g. "SENSOR_JOINT: waiting for seq 41".
  std::string pendingGaps() const;
  /// Asks again for every gap still open (a resend can be lost too).
  void requestOpenGaps();
  bool hasOpenGaps() const;

 private:
  struct Track {
    int64_t delivered = -1;
    std::map<int64_t, std::string> held;  ///< seq -> bytes, ahead of a gap
  };
  struct Check {
    int64_t hash = 0;
    bool (*decodes)(const void*, std::size_t) = nullptr;
  };
  void add(const std::string& channel, std::function<void(const lcm::ReceiveBuffer*)> f, Check check);
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void handleChecked(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void deliver(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  /// False (and counted, reported) if the message must not go further.
  bool accept(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void reject(const std::string& channel, Reject why, std::size_t size);

  lcm::LCM& lcm_;
  std::vector<lcm::Subscription*> subs_;
  std::map<std::string, std::function<void(const lcm::ReceiveBuffer*)>> typed_;
  std::map<std::string, Check> checks_;  ///< typed channels: their type
  std::map<std::string, std::array<int64_t, kRejectReasons>> rejected_;
  std::array<bool, kRejectReasons> reported_{};
  std::function<void(const std::string&, const lcm::ReceiveBuffer*)> any_;
  std::function<void()> after_each_;
  std::function<void(const std::string&, int64_t, int64_t)> request_resend_;
  std::map<std::string, Track> tracks_;
  int64_t repaired_ = 0;
  int64_t run_id_ = -1, foreign_ = 0;
  int64_t lose_one_in_ = 0, received_ = 0;
  bool gated_ = false;
  std::string ungated_;
  struct Gated {
    std::string channel;
    int64_t seq;
    std::string bytes;
  };
  std::deque<Gated> waiting_;
};

}  // namespace aerocosim
