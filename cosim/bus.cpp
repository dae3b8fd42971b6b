#include "cosim/bus.h"

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/done_t.hpp"
#include "aerocosim/event_t.hpp"
#include "aerocosim/health_t.hpp"
#include "aerocosim/hello_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/resend_t.hpp"
#include "aerocosim/run_meta_t.hpp"
#include "aerocosim/tick_t.hpp"
#include "cosim/channels.h"

#include <cstdio>

namespace aerocosim {
namespace {

int64_t readBigEndian64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

int32_t readBigEndian32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | p[i];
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
  static std::vector<KnownType> types = {known<tick_t>(),   known<plant_state_t>(), known<run_meta_t>(),
                                         known<health_t>(), known<actuator_cmd_t>(), known<event_t>(),
                                         known<done_t>(),   known<hello_t>(),       known<resend_t>()};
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
  return true;
}

}  // namespace

const char* rejectName(Reject why) {
  switch (why) {
    case Reject::TooShort: return "too short";
    case Reject::WrongFingerprint: return "wrong fingerprint";
    case Reject::WrongType: return "wrong type";
    case Reject::Undecodable: return "undecodable";
    case Reject::SeqOutOfReach: return "seq out of reach";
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

Publisher::Publisher(lcm::LCM& lcm, std::string name, int64_t run_id)
    : lcm_(lcm), name_(std::move(name)), run_id_(run_id) {
  resend_sub_ = lcm_.subscribe(channels::kResendPrefix + ".*", &Publisher::onResendRequest, this);
}

Publisher::~Publisher() {
  if (resend_sub_) lcm_.unsubscribe(resend_sub_);
}

bool Publisher::transmit(const std::string& channel, const void* data, std::size_t size) {
  // A refused send (nftables on the output hook, ENOBUFS, a full socket) is a lost message:
  // tried again a few times, then left to the repair path (the bytes stay in the history).
  for (int attempt = 0; attempt < kSendAttempts; ++attempt) {
    if (lcm_.publish(channel, data, static_cast<unsigned int>(size)) == 0) return true;
    ++refused_attempts_;
  }
  if (failed_sends_++ == 0)
    std::fprintf(stderr,
                 "aerocosim: %s: the system refused to send on %s (%d tries); treated as a lost message and "
                 "repaired by resends; further refusals are counted\n",
                 name_.c_str(), channel.c_str(), kSendAttempts);
  return false;
}

void Publisher::send(const std::string& channel, std::string bytes) {
  rethrowIfOutsideDispatch();
  const bool dropped = drop_one_in_ > 0 && ++first_transmissions_ % drop_one_in_ == 0;
  if (!dropped) transmit(channel, bytes.data(), bytes.size());
  if (channels::isTimingDependent(channel)) return;
  auto& h = history_[channel];
  h.push_back(std::move(bytes));
  if (h.size() > kHistory) h.pop_front();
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
  transmit(channels::forParticipant(channels::kResendPrefix, name_), bytes.data(), bytes.size());
}

void Publisher::republishLatest(const std::string& channel) {
  rethrowIfOutsideDispatch();
  const auto it = history_.find(channel);
  if (it == history_.end() || it->second.empty()) return;
  const std::string& bytes = it->second.back();
  transmit(channel, bytes.data(), bytes.size());
}

void Publisher::onResendRequest(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  if (t_handler_failure) return;  // a handler failed: nothing more until it is rethrown
  DispatchScope scope;
  try {
    serveResendRequest(rbuf);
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
  const auto seq_it = last_seq_.find(r.channel);
  const auto hist_it = history_.find(r.channel);
  if (seq_it == last_seq_.end() || hist_it == history_.end()) return;  // not ours
  const auto& h = hist_it->second;
  const int64_t newest = seq_it->second, oldest = newest - static_cast<int64_t>(h.size()) + 1;
  const int64_t last = r.last_seq < 0 ? newest : std::min(r.last_seq, newest);
  for (int64_t s = std::max(r.first_seq, oldest); s <= last; ++s) {
    const std::string& bytes = h[static_cast<std::size_t>(s - oldest)];
    transmit(r.channel, bytes.data(), bytes.size());
    ++resends_served_;
  }
}

// ------------------------------------------------------------------ Inbox

Inbox::~Inbox() {
  for (auto* s : subs_) lcm_.unsubscribe(s);
  // A handler failure nobody asked for (the owner stopped calling the bus): never silent.
  if (t_handler_failure && t_dispatch_depth == 0) {
    try {
      rethrowHandlerFailure();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "aerocosim: a message handler failed and the error was never reported: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "aerocosim: a message handler failed and the error was never reported\n");
    }
  }
}

void Inbox::add(const std::string& channel, std::function<void(const lcm::ReceiveBuffer*)> f, Check check) {
  if (any_) throw std::logic_error("Inbox: onAny() and on() cannot be mixed");
  if (!typed_.emplace(channel, std::move(f)).second) throw std::logic_error("Inbox: channel subscribed twice: " + channel);
  checks_[channel] = check;
  subs_.push_back(lcm_.subscribe(channel, &Inbox::handle, this));
}

void Inbox::onAny(std::function<void(const std::string&, const lcm::ReceiveBuffer*)> handler) {
  if (!typed_.empty()) throw std::logic_error("Inbox: onAny() and on() cannot be mixed");
  any_ = std::move(handler);
  subs_.push_back(lcm_.subscribe(".*", &Inbox::handle, this));
}

bool Inbox::subscribesTo(const std::string& channel) const {
  rethrowIfOutsideDispatch();
  return any_ || typed_.count(channel) > 0;
}

int64_t Inbox::lastSeq(const std::string& channel) const {
  rethrowIfOutsideDispatch();
  const auto it = tracks_.find(channel);
  return it == tracks_.end() ? -1 : it->second.delivered;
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

void Inbox::reject(const std::string& channel, Reject why, std::size_t size) {
  auto& counts = rejected_.try_emplace(channel).first->second;
  ++counts[static_cast<std::size_t>(why)];
  bool& reported = reported_[static_cast<std::size_t>(why)];
  if (reported) return;
  reported = true;
  const std::string length = size > static_cast<std::size_t>(INT32_MAX) ? std::string("a wrapped length: its channel "
                                                                                    "name was not terminated")
                                                                       : std::to_string(size) + " bytes";
  std::fprintf(stderr,
               "aerocosim: ignoring a malformed message on %s (%s, %s): not one of this run's messages; further "
               "ones are counted\n",
               channel.c_str(), rejectName(why), length.c_str());
}

bool Inbox::accept(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (rbuf->data_size > static_cast<uint32_t>(INT32_MAX)) {
    // liblcm 1.3.1 (_recv_short_message) takes the channel name with strlen() over its receive
    // buffer: a datagram whose name is not terminated inside it gets the name run on into stale
    // bytes and a length of (datagram size - name end) < 0, i.e. ~4 GB. Whatever the channel
    // (the name is garbage too), nothing may read those "bytes".
    reject(channel, Reject::TooShort, rbuf->data_size);
    return false;
  }
  Check check;
  if (any_) {
    if (!expectedTypeOf(channel, check.hash, check.decodes)) return true;  // not an aerocosim channel
  } else {
    const auto it = checks_.find(channel);
    if (it == checks_.end()) return true;  // cannot happen: only subscribed channels arrive
    check = it->second;
  }
  const auto why = checkMessage(rbuf->data, rbuf->data_size, check.hash, check.decodes);
  if (!why) return true;
  reject(channel, *why, rbuf->data_size);
  return false;
}

std::string Inbox::pendingGaps() const {
  rethrowIfOutsideDispatch();
  std::string s;
  for (const auto& [ch, t] : tracks_)
    if (!t.held.empty()) s += (s.empty() ? "" : ", ") + ch + ": waiting for seq " + std::to_string(t.delivered + 1);
  return s;
}

bool Inbox::hasOpenGaps() const {
  rethrowIfOutsideDispatch();
  for (const auto& [ch, t] : tracks_)
    if (!t.held.empty()) return true;
  return false;
}

void Inbox::requestOpenGaps() {
  rethrowIfOutsideDispatch();
  if (!request_resend_) return;
  for (const auto& [ch, t] : tracks_)
    if (!t.held.empty()) request_resend_(ch, t.delivered + 1, t.held.begin()->first - 1);
}

void Inbox::release(const std::map<std::string, int64_t>& covered) {
  std::deque<Gated> later;
  for (auto& g : waiting_) {
    const auto it = covered.find(g.channel);
    if (it == covered.end() || g.seq > it->second) {
      later.push_back(std::move(g));
      continue;
    }
    const auto h = typed_.find(g.channel);
    lcm::ReceiveBuffer rb{const_cast<char*>(g.bytes.data()), static_cast<uint32_t>(g.bytes.size()), 0};
    if (h != typed_.end()) h->second(&rb);
  }
  waiting_.swap(later);
}

void Inbox::deliver(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  RawHeader h;
  if (gated_ && !any_ && channel != ungated_ && peekHeader(rbuf->data, rbuf->data_size, h)) {
    waiting_.push_back(Gated{channel, h.seq, std::string(static_cast<const char*>(rbuf->data), rbuf->data_size)});
    if (after_each_) after_each_();
    return;
  }
  if (any_) {
    any_(channel, rbuf);
  } else {
    const auto it = typed_.find(channel);
    if (it != typed_.end()) it->second(rbuf);
  }
  if (after_each_) after_each_();
}

void Inbox::handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (t_handler_failure) return;  // a handler failed: deliver nothing more until it is rethrown
  DispatchScope scope;
  try {
    handleChecked(rbuf, channel);
  } catch (...) {  // never through liblcm (bus.h)
    keepHandlerFailure();
  }
}

void Inbox::handleChecked(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (lose_one_in_ > 0 && ++received_ % lose_one_in_ == 0) return;  // injected loss
  if (!accept(rbuf, channel)) return;  // before the run id and the seq mean anything
  RawHeader h;
  const bool has_header = peekHeader(rbuf->data, rbuf->data_size, h);
  if (has_header && run_id_ >= 0 && h.run_id != run_id_) {  // another run on the same bus
    if (foreign_++ == 0)
      std::fprintf(stderr,
                   "aerocosim: ignoring messages of another run (run id %lld) on this LCM URL; give concurrent "
                   "runs their own --lcm-url\n",
                   static_cast<long long>(h.run_id));
    return;
  }
  if (channels::isTimingDependent(channel) || !has_header) {
    if (!channels::startsWith(channel, channels::kResendPrefix)) deliver(rbuf, channel);
    return;
  }
  Track& t = tracks_[channel];
  if (h.seq < 0 || h.seq > t.delivered + static_cast<int64_t>(Publisher::kHistory)) {
    // No publisher numbers below 0 or could repair a gap wider than its history.
    reject(channel, Reject::SeqOutOfReach, rbuf->data_size);
    return;
  }
  if (h.seq <= t.delivered) return;  // a duplicate (a resend someone else asked for)
  if (h.seq > t.delivered + 1) {     // ahead of a gap: hold it, ask for the gap once
    const bool first_report = t.held.empty() || t.held.begin()->first > h.seq;
    t.held.emplace(h.seq, std::string(static_cast<const char*>(rbuf->data), rbuf->data_size));
    if (first_report && request_resend_) {
      request_resend_(channel, t.delivered + 1, t.held.begin()->first - 1);
      ++repaired_;
    }
    return;
  }
  t.delivered = h.seq;
  deliver(rbuf, channel);
  // Release what was held behind the gap, in order.
  Track& tr = tracks_[channel];  // handlers may have added tracks
  while (!tr.held.empty() && tr.held.begin()->first == tr.delivered + 1) {
    const std::string bytes = std::move(tr.held.begin()->second);
    tr.held.erase(tr.held.begin());
    tr.delivered++;
    lcm::ReceiveBuffer rb{const_cast<char*>(bytes.data()), static_cast<uint32_t>(bytes.size()), rbuf->recv_utime};
    deliver(&rb, channel);
  }
}

}  // namespace aerocosim
