#include "cosim/bus.h"

#include <cstdio>
#include <cstring>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/done_t.hpp"
#include "aerocosim/event_t.hpp"
#include "aerocosim/health_t.hpp"
#include "aerocosim/hello_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/realtime_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/resend_t.hpp"
#include "aerocosim/run_meta_t.hpp"
#include "aerocosim/tick_t.hpp"

#include "cosim/channels.h"
#include "cosim/verbosity.h"

namespace aerocosim {
namespace {

// One load and a byte swap (GCC does not fuse the byte-by-byte loop; every message's header
// is read this way by each of its receivers).
int64_t readBigEndian64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) v = __builtin_bswap64(v);
  return static_cast<int64_t>(v);
}

int32_t readBigEndian32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) v = __builtin_bswap32(v);
  return static_cast<int32_t>(v);
}

// ---- handler failures (see bus.h): kept while inside liblcm's dispatch, rethrown outside it.
thread_local int t_dispatch_depth = 0;
thread_local std::exception_ptr t_handler_failure;

struct DispatchScope {
  DispatchScope() { ++t_dispatch_depth; }
  ~DispatchScope() { --t_dispatch_depth; }
  DispatchScope(const DispatchScope&) = delete;
  DispatchScope& operator=(const DispatchScope&) = delete;
};

void keepHandlerFailure() {
  if (!t_handler_failure) t_handler_failure = std::current_exception();
}

/// Called by the public entry points: outside a dispatch it is safe to throw.
void rethrowIfOutsideDispatch() {
  if (t_dispatch_depth == 0) rethrowHandlerFailure();
}

// ---- the aerocosim types and the channels that carry them.
struct KnownType {
  int64_t hash;
  bool (*decodes)(const void*, std::size_t);
};
template <typename Msg>
KnownType known() {
  return {Msg::getHash(), &decodesAs<Msg>};
}

/// The runtime's own types, then the vehicles' (registered before any bus is used).
std::vector<KnownType>& knownTypes() {
  static std::vector<KnownType> types = {known<tick_t>(),   known<plant_state_t>(),  known<run_meta_t>(),
                                         known<health_t>(), known<actuator_cmd_t>(), known<event_t>(),
                                         known<done_t>(),   known<hello_t>(),        known<resend_t>()};
  return types;
}
/// Vehicle channels -> their type.
std::vector<std::pair<std::string, KnownType>>& vehicleChannels() {
  static std::vector<std::pair<std::string, KnownType>> channels;
  return channels;
}

bool isKnownFingerprint(int64_t hash) {
  for (const auto& t : knownTypes())
    if (t.hash == hash) return true;
  return false;
}

/// Variable-length arrays are sized by a count the decoder trusts (it resizes before reading
/// the elements): refuse counts the bytes cannot hold before decoding, so a forged count of
/// 2^31 costs nothing. Every string takes at least 5 bytes, every double / int64 8.
bool plausibleCounts(int64_t hash, const uint8_t* p, std::size_t size) {
  const std::size_t body = kMinMessageBytes;  // fingerprint + header
  if (hash == tick_t::getHash()) {
    if (size < body + 1 + 4) return false;
    const int32_t n = readBigEndian32(p + body + 1);
    return n >= 0 && static_cast<std::size_t>(n) * 13 <= size;
  }
  if (hash == done_t::getHash()) {
    if (size < body + 4) return false;
    const int32_t len = readBigEndian32(p + body);
    if (len < 1 || static_cast<std::size_t>(len) > size - body - 4) return false;
    const std::size_t at = body + 4 + static_cast<std::size_t>(len);
    if (size < at + 4) return false;
    const int32_t n = readBigEndian32(p + at);
    return n >= 0 && static_cast<std::size_t>(n) * 13 <= size;
  }
  if (hash == plant_state_t::getHash()) {
    // nq, q[nq], nv, v[nv], nu, u_cmd[nu], u_applied[nu], saturated[nu], 4 energies,
    // input_power[nu], work[nu], internal_work, n_extra, extra[n_extra]
    std::size_t at = body;
    auto count = [&](int32_t& n) {
      if (size < at + 4) return false;
      n = readBigEndian32(p + at);
      at += 4;
      return n >= 0 && static_cast<std::size_t>(n) <= size;
    };
    int32_t nq, nv, nu, ne;
    if (!count(nq)) return false;
    at += 8 * static_cast<std::size_t>(nq);
    if (!count(nv)) return false;
    at += 8 * static_cast<std::size_t>(nv);
    if (!count(nu)) return false;
    at += 33 * static_cast<std::size_t>(nu) + 4 * 8 + 8;
    if (!count(ne)) return false;
    return at + 8 * static_cast<std::size_t>(ne) <= size;
  }
  if (hash == actuator_cmd_t::getHash()) {
    if (size < body + 4) return false;
    const int32_t n = readBigEndian32(p + body);
    return n >= 0 && body + 4 + 8 * static_cast<std::size_t>(n) <= size;
  }
  if (hash == run_meta_t::getHash()) {
    // scenario_yaml, scenario_hash, seed, revision, vehicle, case_name, step_s, n_ticks, then
    // four counted arrays of strings: walk the strings (each a length and its bytes).
    std::size_t at = body;
    auto string = [&] {
      if (size < at + 4) return false;
      const int32_t len = readBigEndian32(p + at);
      if (len < 1 || static_cast<std::size_t>(len) > size - at - 4) return false;
      at += 4 + static_cast<std::size_t>(len);
      return true;
    };
    auto skip = [&](std::size_t bytes) {
      at += bytes;
      return at <= size;
    };
    if (!string() || !skip(16) || !string() || !string() || !string() || !skip(16)) return false;
    for (int array = 0; array < 4; ++array) {
      if (size < at + 4) return false;
      const int32_t n = readBigEndian32(p + at);
      at += 4;
      if (n < 0 || static_cast<std::size_t>(n) * 5 > size - at) return false;
      for (int32_t i = 0; i < n; ++i)
        if (!string()) return false;
    }
    return true;
  }
  return true;
}

}  // namespace

const char* rejectName(Reject why) {
  switch (why) {
    case Reject::TooShort:
      return "too short";
    case Reject::WrongFingerprint:
      return "wrong fingerprint";
    case Reject::WrongType:
      return "wrong type";
    case Reject::Undecodable:
      return "undecodable";
    case Reject::SeqOutOfReach:
      return "seq out of reach";
  }
  return "?";
}

std::optional<Reject> checkMessage(const void* data, std::size_t size, int64_t hash,
                                   bool (*decodes)(const void*, std::size_t)) {
  // liblcm 1.3.1 can hand on a length computed from a channel name that ran past the datagram
  // (an unterminated name): it wraps to ~4 GB. Such a length is as wrong as a short one.
  if (size < kMinMessageBytes || size > static_cast<std::size_t>(INT32_MAX)) return Reject::TooShort;
  const auto* p = static_cast<const uint8_t*>(data);
  const int64_t fingerprint = readBigEndian64(p);
  if (fingerprint != hash) return isKnownFingerprint(fingerprint) ? Reject::WrongType : Reject::WrongFingerprint;
  if (!plausibleCounts(hash, p, size) || (decodes && !decodes(data, size))) return Reject::Undecodable;
  return std::nullopt;
}

void registerChannelType(const std::string& channel, int64_t hash, bool (*decodes)(const void*, std::size_t)) {
  for (const auto& [name, type] : vehicleChannels())
    if (name == channel) {
      if (type.hash != hash) throw std::logic_error("channel " + channel + " registered with two types");
      return;
    }
  vehicleChannels().emplace_back(channel, KnownType{hash, decodes});
  if (!isKnownFingerprint(hash)) knownTypes().push_back(KnownType{hash, decodes});
}

bool expectedTypeOf(const std::string& channel, int64_t& hash, bool (*&decodes)(const void*, std::size_t)) {
  namespace c = channels;
  auto set = [&](const KnownType& t) {
    hash = t.hash;
    decodes = t.decodes;
    return true;
  };
  if (channel == c::kTick) return set(known<tick_t>());
  if (channel == c::kPlantState) return set(known<plant_state_t>());
  if (channel == c::kRunMeta) return set(known<run_meta_t>());
  if (channel == c::kHealth) return set(known<health_t>());
  if (channel == c::kActuatorCmd) return set(known<actuator_cmd_t>());
  if (channel == c::kRealtime) return set(known<realtime_t>());
  for (const auto& [name, type] : vehicleChannels())
    if (channel == name) return set(type);
  if (c::startsWith(channel, c::kEventPrefix)) return set(known<event_t>());
  if (c::startsWith(channel, c::kHealthPrefix)) return set(known<health_t>());
  if (c::startsWith(channel, c::kDonePrefix)) return set(known<done_t>());
  if (c::startsWith(channel, c::kHelloPrefix)) return set(known<hello_t>());
  if (c::startsWith(channel, c::kResendPrefix)) return set(known<resend_t>());
  return false;
}

void rethrowHandlerFailure() {
  if (!t_handler_failure) return;
  std::exception_ptr e = t_handler_failure;
  t_handler_failure = nullptr;
  std::rethrow_exception(e);
}

int handleTimeout(lcm::LCM& lcm, int timeout_ms) {
  rethrowHandlerFailure();
  const int status = lcm.handleTimeout(timeout_ms);
  rethrowHandlerFailure();
  return status;
}

int handleTimeout(Transport& bus, int timeout_ms) {
  rethrowHandlerFailure();
  const int status = bus.handleTimeout(timeout_ms);
  rethrowHandlerFailure();
  return status;
}

bool peekHeader(const void* data, std::size_t size, RawHeader& out) {
  if (size < 8 + 32) return false;
  const auto* p = static_cast<const uint8_t*>(data) + 8;
  out.sim_time_ns = readBigEndian64(p);
  out.tick = readBigEndian64(p + 8);
  out.seq = readBigEndian64(p + 16);
  out.run_id = readBigEndian64(p + 24);
  return true;
}

// ------------------------------------------------------------------ Publisher

Publisher::Publisher(BusRef bus, std::string name, int64_t run_id)
    : bus_(bus),
      channel_(*bus),
      name_(std::move(name)),
      resend_channel_(bus->channelId(channels::forParticipant(channels::kResendPrefix, name_))),
      run_id_(run_id),
      direct_(dynamic_cast<DirectTransport*>(&*bus)) {
  resend_sub_ = bus_->subscribePattern(channels::kResendPrefix + ".*", &Publisher::onResendRequest, this);
}

Publisher::~Publisher() {
  if (resend_sub_ >= 0) bus_->unsubscribe(resend_sub_);
}

Publisher::Outgoing& Publisher::outgoing(ChannelId channel) {
  const auto c = static_cast<std::size_t>(channel);
  if (c >= out_.size()) out_.resize(c + 1);
  Outgoing& o = out_[c];
  if (!o.known) {
    o.known = true;
    o.timing = channels::isTimingDependent(bus_->channelName(channel));
  }
  return o;
}

void Publisher::addByName(ChannelId channel) {
  const std::string& name = bus_->channelName(channel);
  const auto at = std::lower_bound(by_name_.begin(), by_name_.end(), name,
                                   [&](ChannelId id, const std::string& n) { return bus_->channelName(id) < n; });
  by_name_.insert(at, channel);
}

SeqMap Publisher::lastSeq() const {
  SeqMap m;
  for (ChannelId id : by_name_) m[bus_->channelName(id)] = out_[static_cast<std::size_t>(id)].seq;
  return m;
}

bool Publisher::transmit(ChannelId channel, const void* data, std::size_t size, bool encoded_here) {
  if (encoded_here && direct_) return direct_->publishEncodedHere(channel, data, size);
  // A refused send (nftables on the output hook, ENOBUFS, a full socket) is a lost message:
  // tried again a few times, then left to the repair path (the bytes stay in the history).
  for (int attempt = 0; attempt < kSendAttempts; ++attempt) {
    if (bus_->publish(channel, data, size)) return true;
    ++refused_attempts_;
  }
  if (failed_sends_++ == 0)
    logWarning(
        "aerocosim: %s: the system refused to send on %s (%d tries); treated as a lost message and "
        "repaired by resends; further refusals are counted\n",
        name_.c_str(), bus_->channelName(channel).c_str(), kSendAttempts);
  return false;
}

void Publisher::send(ChannelId channel, const char* data, std::size_t size, bool encoded_here) {
  rethrowIfOutsideDispatch();
  const bool dropped = drop_one_in_ > 0 && ++first_transmissions_ % drop_one_in_ == 0;
  if (!dropped) transmit(channel, data, size, encoded_here);
}

void Publisher::publishEncoded(const std::string& name, const void* data, std::size_t size, int64_t tick,
                               int64_t sim_time_ns) {
  if (size < kMinMessageBytes) throw std::runtime_error("publishEncoded: a message of " + name + " without a header");
  const ChannelId channel = channel_(name);
  Outgoing& o = outgoing(channel);
  char* bytes = buffer(o, size);
  std::memcpy(bytes, data, size);
  auto put = [&](std::size_t at, int64_t v) {
    for (int i = 7; i >= 0; --i)
      bytes[at + 7 - static_cast<std::size_t>(i)] = static_cast<char>((static_cast<uint64_t>(v) >> (8 * i)) & 0xff);
  };
  put(8, sim_time_ns);
  put(16, tick);
  put(24, o.seq + 1);
  put(32, run_id_);
  ++o.seq;
  noteFirst(channel, o);
  send(channel, bytes, size, /*encoded_here=*/false);  // a recorded log's bytes: checked as any
}

void Publisher::requestResend(const std::string& channel, int64_t first, int64_t last) {
  rethrowIfOutsideDispatch();
  resend_t r;
  r.header = {};
  r.header.run_id = run_id_;
  r.requester = name_;
  r.channel = channel;
  r.first_seq = first;
  r.last_seq = last;
  ++resend_requests_;
  std::string bytes(static_cast<std::size_t>(r.getEncodedSize()), '\0');
  if (r.encode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) return;  // cannot happen: sized above
  transmit(resend_channel_, bytes.data(), bytes.size());
}

void Publisher::republishLatest(const std::string& channel) { republishLatest(channel_(channel)); }

void Publisher::republishLatest(ChannelId channel) {
  rethrowIfOutsideDispatch();
  const auto c = static_cast<std::size_t>(channel);
  if (c >= out_.size() || out_[c].kept() == 0) return;
  const Outgoing& o = out_[c];
  transmit(channel, o.history.data(o.seq), o.history.size(o.seq));
}

void Publisher::onResendRequest(void* self, ChannelId, const lcm::ReceiveBuffer* rbuf) {
  auto* me = static_cast<Publisher*>(self);
  if (t_handler_failure) return;  // a handler failed: nothing more until it is rethrown
  DispatchScope scope;
  try {
    me->serveResendRequest(rbuf);
  } catch (...) {  // never through liblcm (bus.h)
    keepHandlerFailure();
  }
}

void Publisher::serveResendRequest(const lcm::ReceiveBuffer* rbuf) {
  if (checkMessage(rbuf->data, rbuf->data_size, resend_t::getHash(), &decodesAs<resend_t>)) {
    RawHeader h;  // garbage: counted only when it claims to be of our run (others' are not ours to count)
    if (rbuf->data_size <= static_cast<uint32_t>(INT32_MAX) && peekHeader(rbuf->data, rbuf->data_size, h) &&
        h.run_id == run_id_)
      ++rejected_requests_;
    return;
  }
  resend_t r;
  if (r.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0 || r.header.run_id != run_id_) return;
  const ChannelId channel = bus_->channelId(r.channel);
  const auto c = static_cast<std::size_t>(channel);
  if (c >= out_.size() || out_[c].kept() == 0) return;  // not ours
  Outgoing& o = out_[c];
  const int64_t newest = o.seq, oldest = newest - o.kept() + 1;
  const int64_t last = r.last_seq < 0 ? newest : std::min(r.last_seq, newest);
  for (int64_t s = std::max(r.first_seq, oldest); s <= last; ++s) {
    transmit(channel, o.history.data(s), o.history.size(s));
    ++resends_served_;
  }
}

// ------------------------------------------------------------------ Inbox

Inbox::~Inbox() {
  for (int s : subs_) bus_->unsubscribe(s);
  // A handler failure nobody asked for (the owner stopped calling the bus): never silent.
  if (t_handler_failure && t_dispatch_depth == 0) {
    try {
      rethrowHandlerFailure();
    } catch (const std::exception& e) {
      logWarning("aerocosim: a message handler failed and the error was never reported: %s\n", e.what());
    } catch (...) {
      logWarning("aerocosim: a message handler failed and the error was never reported\n");
    }
  }
}

Inbox::Incoming& Inbox::incoming(ChannelId channel) {
  const auto c = static_cast<std::size_t>(channel);
  if (c >= in_.size()) in_.resize(c + 1);
  return in_[c];
}

void Inbox::add(const std::string& channel, std::unique_ptr<TypedBase> typed) {
  if (any_) throw std::logic_error("Inbox: onAny() and on() cannot be mixed");
  const ChannelId id = bus_->channelId(channel);
  Incoming& in = incoming(id);
  if (in.typed) throw std::logic_error("Inbox: channel subscribed twice: " + channel);
  in.typed = std::move(typed);
  subs_.push_back(bus_->subscribe(id, &Inbox::onMessage, this));
}

void Inbox::onAny(std::function<void(const std::string&, const lcm::ReceiveBuffer*)> handler) {
  onEvery([h = std::move(handler)](ChannelId, const std::string& ch, const lcm::ReceiveBuffer* rb) { h(ch, rb); });
}

void Inbox::onEvery(RawHandler handler) {
  for (const auto& in : in_)
    if (in.typed) throw std::logic_error("Inbox: onAny() and on() cannot be mixed");
  any_ = std::move(handler);
  subs_.push_back(bus_->subscribePattern(".*", &Inbox::onMessage, this));
}

bool Inbox::subscribesTo(const std::string& channel) const {
  rethrowIfOutsideDispatch();
  return subscribesTo(bus_->channelId(channel));
}

int64_t Inbox::lastSeq(const std::string& channel) const {
  rethrowIfOutsideDispatch();
  return lastSeq(bus_->channelId(channel));
}

int64_t Inbox::rejectedMessages() const {
  int64_t n = 0;
  for (const auto& [ch, counts] : rejected_)
    for (int64_t c : counts) n += c;
  return n;
}

int64_t Inbox::rejectedMessages(Reject why) const {
  int64_t n = 0;
  for (const auto& [ch, counts] : rejected_) n += counts[static_cast<std::size_t>(why)];
  return n;
}

int64_t Inbox::rejectedMessages(const std::string& channel, Reject why) const {
  const auto it = rejected_.find(channel);
  return it == rejected_.end() ? 0 : it->second[static_cast<std::size_t>(why)];
}

std::string Inbox::rejectionSummary() const {
  std::string s;
  for (const auto& [ch, counts] : rejected_) {
    std::string line;
    for (std::size_t i = 0; i < kRejectReasons; ++i)
      if (counts[i] > 0)
        line += (line.empty() ? "" : ", ") + std::to_string(counts[i]) + " " + rejectName(static_cast<Reject>(i));
    if (!line.empty()) s += (s.empty() ? "" : "; ") + ch + ": " + line;
  }
  return s;
}

void Inbox::reject(ChannelId channel, Reject why, std::size_t size) {
  const std::string& name = bus_->channelName(channel);
  auto& counts = rejected_.try_emplace(name).first->second;
  ++counts[static_cast<std::size_t>(why)];
  bool& reported = reported_[static_cast<std::size_t>(why)];
  if (reported) return;
  reported = true;
  const std::string length = size > static_cast<std::size_t>(INT32_MAX) ? std::string(
                                                                              "a wrapped length: its channel "
                                                                              "name was not terminated")
                                                                        : std::to_string(size) + " bytes";
  logWarning(
      "aerocosim: ignoring a malformed message on %s (%s, %s): not one of this run's messages; further "
      "ones are counted\n",
      name.c_str(), rejectName(why), length.c_str());
}

bool Inbox::accept(ChannelId channel, Incoming& in, const lcm::ReceiveBuffer* rbuf, int& slot) {
  slot = -1;
  if (rbuf->data_size > static_cast<uint32_t>(INT32_MAX)) {
    // liblcm 1.3.1 (_recv_short_message) takes the channel name with strlen() over its receive
    // buffer: a datagram whose name is not terminated inside it gets the name run on into stale
    // bytes and a length of (datagram size - name end) < 0, i.e. ~4 GB. Whatever the channel
    // (the name is garbage too), nothing may read those "bytes".
    reject(channel, Reject::TooShort, rbuf->data_size);
    return false;
  }
  if (in.typed) {
    // The checks before the decode, then the decode itself (into the message the handler gets).
    const auto why = checkMessage(rbuf->data, rbuf->data_size, in.typed->hash(), nullptr);
    if (!why) slot = in.typed->decode(rbuf->data, rbuf->data_size);
    if (!why && slot >= 0) return true;
    reject(channel, why ? *why : Reject::Undecodable, rbuf->data_size);
    return false;
  }
  if (!any_) return true;  // cannot happen: only subscribed channels arrive
  if (in.kind < 0) in.kind = expectedTypeOf(bus_->channelName(channel), in.hash, in.decodes) ? 1 : 0;
  if (in.kind == 0) return true;  // not an aerocosim channel
  // Bytes our own Publisher encoded in this process decode by construction: the check keeps
  // its length, fingerprint and count tests and leaves out only the decode (the same verdict).
  const bool encoded_here = direct_ && direct_->dispatchingEncodedHere();
  const auto why = checkMessage(rbuf->data, rbuf->data_size, in.hash, encoded_here ? nullptr : in.decodes);
  if (!why) return true;
  reject(channel, *why, rbuf->data_size);
  return false;
}

std::string Inbox::pendingGaps() const {
  rethrowIfOutsideDispatch();
  std::map<std::string, int64_t> open;  // in name order
  for (std::size_t c = 0; c < in_.size(); ++c)
    if (!in_[c].held.empty()) open[bus_->channelName(static_cast<ChannelId>(c))] = in_[c].delivered + 1;
  std::string s;
  for (const auto& [ch, seq] : open) s += (s.empty() ? "" : ", ") + ch + ": waiting for seq " + std::to_string(seq);
  return s;
}

bool Inbox::hasOpenGaps() const {
  rethrowIfOutsideDispatch();
  for (const auto& in : in_)
    if (!in.held.empty()) return true;
  return false;
}

void Inbox::requestOpenGaps() {
  rethrowIfOutsideDispatch();
  if (!request_resend_) return;
  for (std::size_t c = 0; c < in_.size(); ++c)
    if (!in_[c].held.empty())
      request_resend_(bus_->channelName(static_cast<ChannelId>(c)), in_[c].delivered + 1,
                      in_[c].held.begin()->first - 1);
}

void Inbox::release(const std::vector<int64_t>& covered) {
  later_.clear();
  for (const Gated& g : waiting_) {
    const auto c = static_cast<std::size_t>(g.channel);
    if (c >= covered.size() || g.seq > covered[c]) {
      later_.push_back(g);
      continue;
    }
    in_[c].typed->deliver(g.slot);
  }
  waiting_.swap(later_);
}

void Inbox::deliver(ChannelId channel, Incoming& in, int slot, const lcm::ReceiveBuffer* rbuf, int64_t seq) {
  if (gated_ && in.typed && channel != ungated_ && channel != ungated_also_ && seq >= 0) {
    waiting_.push_back(Gated{channel, seq, slot});
  } else if (in.typed) {
    in.typed->deliver(slot);
  } else if (any_) {
    any_(channel, bus_->channelName(channel), rbuf);
  }
  if (after_each_) after_each_();
}

void Inbox::onMessage(void* self, ChannelId channel, const lcm::ReceiveBuffer* rbuf) {
  static_cast<Inbox*>(self)->handle(channel, rbuf);
}

void Inbox::handle(ChannelId channel, const lcm::ReceiveBuffer* rbuf) {
  if (t_handler_failure) return;  // a handler failed: deliver nothing more until it is rethrown
  DispatchScope scope;
  try {
    handleChecked(channel, rbuf);
  } catch (...) {  // never through liblcm (bus.h)
    keepHandlerFailure();
  }
}

void Inbox::handleChecked(ChannelId channel, const lcm::ReceiveBuffer* rbuf) {
  if (lose_one_in_ > 0 && ++received_ % lose_one_in_ == 0) return;  // injected loss
  Incoming& in = incoming(channel);
  int slot = -1;
  if (!accept(channel, in, rbuf, slot)) return;  // before the run id and the seq mean anything
  struct FreeUnlessKept {                        // a decoded message not handed on (foreign, duplicate...) is freed
    Incoming& in;
    int slot;
    ~FreeUnlessKept() {
      if (slot >= 0) in.typed->free(slot);
    }
  } guard{in, slot};
  RawHeader h;
  const bool has_header = peekHeader(rbuf->data, rbuf->data_size, h);
  if (has_header && run_id_ >= 0 && h.run_id != run_id_) {  // another run on the same bus
    if (foreign_++ == 0)
      logWarning(
          "aerocosim: ignoring messages of another run (run id %lld) on this LCM URL; give concurrent "
          "runs their own --lcm-url\n",
          static_cast<long long>(h.run_id));
    return;
  }
  const std::string& name = bus_->channelName(channel);
  if (in.timing < 0) in.timing = channels::isTimingDependent(name) ? 1 : 0;
  if (in.timing || !has_header) {
    if (in.resend < 0) in.resend = channels::startsWith(name, channels::kResendPrefix) ? 1 : 0;
    if (!in.resend) {
      guard.slot = -1;  // handed on
      deliver(channel, in, slot, rbuf, -1);
    }
    return;
  }
  if (h.seq < 0 || h.seq > in.delivered + static_cast<int64_t>(Publisher::kHistory)) {
    // No publisher numbers below 0 or could repair a gap wider than its history.
    reject(channel, Reject::SeqOutOfReach, rbuf->data_size);
    return;
  }
  if (h.seq <= in.delivered) return;  // a duplicate (a resend someone else asked for)
  if (h.seq > in.delivered + 1) {     // ahead of a gap: hold it, ask for the gap once
    const bool first_report = in.held.empty() || in.held.begin()->first > h.seq;
    if (in.held.count(h.seq)) return;  // held already
    in.held.emplace(
        h.seq, std::make_pair(slot, slot >= 0 ? std::string()
                                              : std::string(static_cast<const char*>(rbuf->data), rbuf->data_size)));
    guard.slot = -1;  // kept
    if (first_report && request_resend_) {
      request_resend_(name, in.delivered + 1, in.held.begin()->first - 1);
      ++repaired_;
    }
    return;
  }
  in.delivered = h.seq;
  guard.slot = -1;  // handed on
  deliver(channel, in, slot, rbuf, h.seq);
  // Release what was held behind the gap, in order.
  for (;;) {
    Incoming& tr = in_[static_cast<std::size_t>(channel)];  // handlers may have added channels
    if (tr.held.empty() || tr.held.begin()->first != tr.delivered + 1) break;
    auto [held_slot, bytes] = std::move(tr.held.begin()->second);
    const int64_t seq = tr.held.begin()->first;
    tr.held.erase(tr.held.begin());
    tr.delivered = seq;
    lcm::ReceiveBuffer rb{const_cast<char*>(bytes.data()), static_cast<uint32_t>(bytes.size()), rbuf->recv_utime};
    deliver(channel, tr, held_slot, &rb, seq);
  }
}

}  // namespace aerocosim
