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

#include <algorithm>
#include <array>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "aerocosim/resend_t.hpp"

#include "cosim/direct_transport.h"
#include "cosim/message_history.h"
#include "cosim/name_keeping_decode.h"
#include "cosim/transport.h"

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
  // Reused messages, one per recent size: a channel's messages keep their size, so each check
  // decodes into a message that held one like it, whose arrays and strings have the capacity
  // (no allocation per check, whichever channels of this type alternate).
  struct Scratch {
    Msg msg;
    std::size_t size = 0;
  };
  constexpr std::size_t kScratch = 8;
  thread_local std::array<Scratch, kScratch> scratch;
  thread_local std::size_t next = 0;
  Scratch* s = nullptr;
  for (auto& c : scratch)
    if (c.size == size) s = &c;
  if (!s) {
    s = &scratch[next++ % kScratch];
    s->size = size;
  }
  try {
    return s->msg.decode(data, 0, static_cast<int>(size)) == static_cast<int>(size);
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
int handleTimeout(Transport& bus, int timeout_ms);
/// Rethrows (once) the first exception a bus handler raised on this thread and kept.
void rethrowHandlerFailure();

/// The transport a component's Publisher and Inbox share: an lcm::LCM (wrapped in an
/// LcmTransport the BusRef owns, shared by its copies) or a Transport of the caller's (the
/// DirectTransport of an in-process run). Implicit from either, so components and tests
/// take `BusRef` and are handed whichever they have.
class BusRef {
 public:
  BusRef(lcm::LCM& lcm) : owned_(std::make_shared<LcmTransport>(lcm)), transport_(owned_.get()) {}  // NOLINT
  BusRef(Transport& transport) : transport_(&transport) {}                                          // NOLINT
  Transport& operator*() const { return *transport_; }
  Transport* operator->() const { return transport_; }

 private:
  std::shared_ptr<Transport> owned_;
  Transport* transport_;
};

/// A channel name -> its id on a transport, resolved once per name object: callers pass the
/// same `const std::string` constants message after message, so the cache is keyed by the
/// string's address and confirmed by one comparison with the name it stands for (no map of
/// names is searched per message).
class ChannelCache {
 public:
  explicit ChannelCache(Transport& t) : t_(t) {}
  ChannelId operator()(const std::string& name) {
    for (const auto& e : entries_)
      if (e.name == &name && name == t_.channelName(e.id)) return e.id;
    const ChannelId id = t_.channelId(name);
    if (entries_.size() < kEntries)
      entries_.push_back({&name, id});
    else
      entries_[next_++ % kEntries] = {&name, id};
    return id;
  }

 private:
  static constexpr std::size_t kEntries = 16;
  struct Entry {
    const std::string* name;
    ChannelId id;
  };
  Transport& t_;
  std::vector<Entry> entries_;
  std::size_t next_ = 0;
};

class Publisher {
 public:
  /// name: who publishes (used for the resend-request channel RESEND_<NAME>).
  Publisher(BusRef bus, std::string name, int64_t run_id);
  ~Publisher();
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  template <typename Msg>
  void publish(const std::string& channel, Msg& msg, int64_t tick, int64_t sim_time_ns) {
    publish(channel_(channel), msg, tick, sim_time_ns);
  }
  /// The same by channel id (Transport::channelId): what the runtime's own channels use.
  template <typename Msg>
  void publish(ChannelId channel, Msg& msg, int64_t tick, int64_t sim_time_ns) {
    Outgoing& o = outgoing(channel);
    msg.header.sim_time_ns = sim_time_ns;
    msg.header.tick = tick;
    msg.header.seq = o.seq + 1;
    msg.header.run_id = run_id_;
    const int size = msg.getEncodedSize();
    char* bytes = buffer(o, static_cast<std::size_t>(size));
    if (msg.encode(bytes, 0, size) < 0)
      throw std::runtime_error("cannot encode a message for channel " + bus_->channelName(channel));
    ++o.seq;
    noteFirst(channel, o);
    send(channel, bytes, static_cast<std::size_t>(size), /*encoded_here=*/true);
  }
  /// An already encoded message of this channel's type (cosim/protocol_floor.h): its header
  /// restamped (time, tick, this channel's next seq, our run id), then kept and sent as publish() does.
  void publishEncoded(const std::string& channel, const void* data, std::size_t size, int64_t tick,
                      int64_t sim_time_ns);
  /// Asks the publisher of `channel` to send seqs first..last again (last -1: to its latest).
  void requestResend(const std::string& channel, int64_t first, int64_t last);
  /// The message most recently published on a channel, again (same bytes, same seq).
  void republishLatest(const std::string& channel);
  void republishLatest(ChannelId channel);

  /// Fault injection: the n-th, 2n-th... first transmission is not sent (kept in the
  /// history, so a resend repairs it). 0 = off.
  void dropOneIn(int64_t n) { drop_one_in_ = n; }

  /// Last seq per channel published (by name; built on each call: for tests and reports).
  SeqMap lastSeq() const;
  /// Last seq on a channel (-1: none yet).
  int64_t lastSeq(ChannelId channel) const {
    const auto c = static_cast<std::size_t>(channel);
    return c < out_.size() ? out_[c].seq : -1;
  }
  /// The channels published so far, in name order (as a SeqMap iterates them); `version()`
  /// changes whenever a channel is added, so callers rebuild what they derive only then.
  const std::vector<ChannelId>& channelsByName() const { return by_name_; }
  int64_t version() const { return static_cast<int64_t>(by_name_.size()); }
  Transport& bus() const { return *bus_; }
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

  static constexpr int kSendAttempts = 3;        ///< tries per transmission before it counts as lost
  static constexpr std::size_t kHistory = 4096;  ///< messages kept per channel for resends

 private:
  /// One channel's numbering and history: the last kHistory messages, slot seq % kHistory.
  struct Outgoing {
    int64_t seq = -1;
    bool known = false;   ///< set up (timing looked up)
    bool timing = false;  ///< timing-dependent chatter: numbered, never kept
    MessageHistory history{kHistory};
    /// Messages kept (the newest is seq).
    int64_t kept() const { return timing || seq < 0 ? 0 : std::min<int64_t>(seq + 1, kHistory); }
  };
  /// Where the next message of a channel (seq o.seq + 1, `size` bytes) is encoded: its history
  /// slot, or for timing chatter a scratch buffer.
  char* buffer(Outgoing& o, std::size_t size) {
    if (!o.timing) return o.history.prepare(o.seq + 1, size);
    scratch_.resize(size);  // keeps its capacity: no allocation once warm
    return scratch_.data();
  }
  Outgoing& outgoing(ChannelId channel);
  /// Adds a channel's first message to the name-ordered list.
  void noteFirst(ChannelId channel, Outgoing& o) {
    if (o.seq == 0) addByName(channel);
  }
  void addByName(ChannelId channel);
  /// A first transmission (unless a drop is injected). encoded_here: the bytes are an lcm-gen
  /// encode of this process (DirectTransport::publishEncodedHere).
  void send(ChannelId channel, const char* data, std::size_t size, bool encoded_here);
  /// One transmission, retried up to kSendAttempts; false (and counted) if all were refused.
  bool transmit(ChannelId channel, const void* data, std::size_t size, bool encoded_here = false);
  static void onResendRequest(void* self, ChannelId channel, const lcm::ReceiveBuffer* rbuf);
  void serveResendRequest(const lcm::ReceiveBuffer* rbuf);

  BusRef bus_;
  ChannelCache channel_;
  std::string name_;
  ChannelId resend_channel_;
  int64_t run_id_;
  std::vector<Outgoing> out_;  ///< by channel id
  std::vector<ChannelId> by_name_;
  DirectTransport* direct_;  ///< the bus, if it is one process's (else null)
  std::string scratch_;      ///< encodes timing-dependent messages
  int resend_sub_ = -1;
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
/// A typed message is decoded once, on arrival (that decode is its check), into a message kept
/// by its subscription; held or gated, it waits decoded, and its handler gets that message.
/// On the direct transport a raw listener's check of a message that a Publisher of this process
/// encoded leaves out the decode, which cannot fail (DirectTransport::publishEncodedHere).
class Inbox {
 public:
  explicit Inbox(BusRef bus) : bus_(bus), channel_(*bus), direct_(dynamic_cast<const DirectTransport*>(&*bus)) {}
  ~Inbox();
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  template <typename Msg>
  void on(const std::string& channel, std::function<void(const Msg&)> handler) {
    add(channel, std::make_unique<Typed<Msg>>(std::move(handler)));
  }
  /// Every channel (the logger): the raw bytes, in per-channel order.
  void onAny(std::function<void(const std::string&, const lcm::ReceiveBuffer*)> handler);
  /// The same with the channel's id on bus() as well.
  using RawHandler = std::function<void(ChannelId, const std::string&, const lcm::ReceiveBuffer*)>;
  void onEvery(RawHandler handler);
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
    ungated_ = channel_(ungated_channel);
  }
  /// One more channel that is never gated: one that must be heard before any barrier
  /// (RUN_META, checked before tick 0 even when no tick ever comes).
  void ungate(const std::string& channel) { ungated_also_ = channel_(channel); }
  /// Delivers the held messages with seq <= covered[channel id] (channels beyond the array,
  /// or -1: none).
  void release(const std::vector<int64_t>& covered);

  bool subscribesTo(const std::string& channel) const;
  bool subscribesTo(ChannelId channel) const {
    return any_ || (static_cast<std::size_t>(channel) < in_.size() && in_[static_cast<std::size_t>(channel)].typed);
  }
  /// Last sequence number delivered in order on a channel (-1: none).
  int64_t lastSeq(const std::string& channel) const;
  int64_t lastSeq(ChannelId channel) const {
    return static_cast<std::size_t>(channel) < in_.size() ? in_[static_cast<std::size_t>(channel)].delivered : -1;
  }
  Transport& bus() const { return *bus_; }
  /// Messages that had to be requested again (repaired gaps).
  int64_t repairedGaps() const { return repaired_; }
  /// Channels with messages held back behind a gap, e.g. "SENSOR_JOINT: waiting for seq 41".
  std::string pendingGaps() const;
  /// Asks again for every gap still open (a resend can be lost too).
  void requestOpenGaps();
  bool hasOpenGaps() const;

 private:
  /// A typed subscription: its handler and the decoded messages waiting (held or gated).
  struct TypedBase {
    virtual ~TypedBase() = default;
    /// Decodes the bytes into a free message; its index, or -1 if they do not decode exactly.
    virtual int decode(const void* data, std::size_t size) = 0;
    /// Hands message `slot` to the handler, then frees it.
    virtual void deliver(int slot) = 0;
    virtual void free(int slot) = 0;
    virtual int64_t hash() const = 0;
  };
  template <typename Msg>
  struct Typed final : TypedBase {
    explicit Typed(std::function<void(const Msg&)> h) : handler(std::move(h)) {}
    int decode(const void* data, std::size_t size) override {
      int slot;
      if (!spare.empty()) {
        slot = spare.back();
        spare.pop_back();
      } else {
        slot = static_cast<int>(messages.size());
        messages.push_back(std::make_unique<Msg>());
      }
      bool ok = false;
      try {
        ok = decodeKeepingNames(*messages[static_cast<std::size_t>(slot)], data, static_cast<int>(size)) ==
             static_cast<int>(size);
      } catch (const std::exception&) {  // an absurd array count: bad_alloc / length_error
      }
      if (ok) return slot;
      spare.push_back(slot);
      return -1;
    }
    void deliver(int slot) override {
      struct Free {  // even if the handler throws
        Typed& t;
        int slot;
        ~Free() { t.spare.push_back(slot); }
      } free_after{*this, slot};
      handler(*messages[static_cast<std::size_t>(slot)]);
    }
    void free(int slot) override { spare.push_back(slot); }
    int64_t hash() const override { return Msg::getHash(); }
    std::function<void(const Msg&)> handler;
    std::vector<std::unique_ptr<Msg>> messages;
    std::vector<int> spare;
  };
  /// One channel's state, indexed by channel id.
  struct Incoming {
    std::unique_ptr<TypedBase> typed;
    int64_t delivered = -1;
    int8_t kind = -1;    ///< raw listener: -1 not looked up yet, 0 not an aerocosim channel, 1 checked
    int8_t timing = -1;  ///< channels::isTimingDependent (-1: not looked up yet)
    int8_t resend = -1;  ///< a RESEND_* channel (-1: not looked up yet)
    int64_t hash = 0;
    bool (*decodes)(const void*, std::size_t) = nullptr;
    std::map<int64_t, std::pair<int, std::string>> held;  ///< seq -> (slot, or raw bytes), ahead of a gap
  };
  /// A message waiting for its barrier (gated): decoded, in its subscription's slot.
  struct Gated {
    ChannelId channel;
    int64_t seq;
    int slot;
  };
  void add(const std::string& channel, std::unique_ptr<TypedBase> typed);
  Incoming& incoming(ChannelId channel);
  static void onMessage(void* self, ChannelId channel, const lcm::ReceiveBuffer* rbuf);
  void handle(ChannelId channel, const lcm::ReceiveBuffer* rbuf);
  void handleChecked(ChannelId channel, const lcm::ReceiveBuffer* rbuf);
  /// Hands on an accepted message: slot >= 0 its decoded message (typed), else the raw bytes.
  void deliver(ChannelId channel, Incoming& in, int slot, const lcm::ReceiveBuffer* rbuf, int64_t seq);
  /// The check of checkMessage() for this channel; on success `slot` is the decoded message
  /// of a typed channel (-1 for a raw listener). False (and counted, reported) if refused.
  bool accept(ChannelId channel, Incoming& in, const lcm::ReceiveBuffer* rbuf, int& slot);
  void reject(ChannelId channel, Reject why, std::size_t size);

  BusRef bus_;
  ChannelCache channel_;
  const DirectTransport* direct_;  ///< the bus, if it is one process's (else null)
  std::vector<int> subs_;
  std::vector<Incoming> in_;  ///< by channel id
  std::map<std::string, std::array<int64_t, kRejectReasons>> rejected_;
  std::array<bool, kRejectReasons> reported_{};
  RawHandler any_;
  std::function<void()> after_each_;
  std::function<void(const std::string&, int64_t, int64_t)> request_resend_;
  int64_t repaired_ = 0;
  int64_t run_id_ = -1, foreign_ = 0;
  int64_t lose_one_in_ = 0, received_ = 0;
  bool gated_ = false;
  ChannelId ungated_ = -1, ungated_also_ = -1;
  std::vector<Gated> waiting_;  ///< in arrival order (capacity kept)
  std::vector<Gated> later_;    ///< release()'s scratch
};

}  // namespace aerocosim
