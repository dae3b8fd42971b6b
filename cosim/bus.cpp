#include "cosim/bus.h"

#include "aerocosim/resend_t.hpp"
#include "cosim/channels.h"

#include <cstdio>

namespace aerocosim {
namespace {

int64_t readBigEndian64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

}  // namespace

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

void Publisher::send(const std::string& channel, std::string bytes) {
  const bool dropped = drop_one_in_ > 0 && ++first_transmissions_ % drop_one_in_ == 0;
  if (!dropped && lcm_.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size())) != 0)
    throw std::runtime_error("LCM publish failed on channel " + channel);
  if (channels::isTimingDependent(channel)) return;
  auto& h = history_[channel];
  h.push_back(std::move(bytes));
  if (h.size() > kHistory) h.pop_front();
}

void Publisher::requestResend(const std::string& channel, int64_t first, int64_t last) {
  resend_t r;
  r.header = {};
  r.header.run_id = run_id_;
  r.requester = name_;
  r.channel = channel;
  r.first_seq = first;
  r.last_seq = last;
  lcm_.publish(channels::forParticipant(channels::kResendPrefix, name_), &r);
}

void Publisher::republishLatest(const std::string& channel) {
  const auto it = history_.find(channel);
  if (it == history_.end() || it->second.empty()) return;
  const std::string& bytes = it->second.back();
  lcm_.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
}

void Publisher::onResendRequest(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  resend_t r;
  if (r.decode(rbuf->data, 0, rbuf->data_size) < 0 || r.header.run_id != run_id_) return;  // not our run
  const auto seq_it = last_seq_.find(r.channel);
  const auto hist_it = history_.find(r.channel);
  if (seq_it == last_seq_.end() || hist_it == history_.end()) return;  // not ours
  const auto& h = hist_it->second;
  const int64_t newest = seq_it->second, oldest = newest - static_cast<int64_t>(h.size()) + 1;
  const int64_t last = r.last_seq < 0 ? newest : std::min(r.last_seq, newest);
  for (int64_t s = std::max(r.first_seq, oldest); s <= last; ++s) {
    const std::string& bytes = h[static_cast<std::size_t>(s - oldest)];
    lcm_.publish(r.channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
    ++resends_served_;
  }
}

// ------------------------------------------------------------------ Inbox

Inbox::~Inbox() {
  for (auto* s : subs_) lcm_.unsubscribe(s);
}

void Inbox::add(const std::string& channel, std::function<void(const lcm::ReceiveBuffer*)> f) {
  if (any_) throw std::logic_error("Inbox: onAny() and on() cannot be mixed");
  if (!typed_.emplace(channel, std::move(f)).second) throw std::logic_error("Inbox: channel subscribed twice: " + channel);
  subs_.push_back(lcm_.subscribe(channel, &Inbox::handle, this));
}

void Inbox::onAny(std::function<void(const std::string&, const lcm::ReceiveBuffer*)> handler) {
  if (!typed_.empty()) throw std::logic_error("Inbox: onAny() and on() cannot be mixed");
  any_ = std::move(handler);
  subs_.push_back(lcm_.subscribe(".*", &Inbox::handle, this));
}

bool Inbox::subscribesTo(const std::string& channel) const { return any_ || typed_.count(channel) > 0; }

int64_t Inbox::lastSeq(const std::string& channel) const {
  const auto it = tracks_.find(channel);
  return it == tracks_.end() ? -1 : it->second.delivered;
}

std::string Inbox::pendingGaps() const {
  std::string s;
  for (const auto& [ch, t] : tracks_)
    if (!t.held.empty()) s += (s.empty() ? "" : ", ") + ch + ": waiting for seq " + std::to_string(t.delivered + 1);
  return s;
}

bool Inbox::hasOpenGaps() const {
  for (const auto& [ch, t] : tracks_)
    if (!t.held.empty()) return true;
  return false;
}

void Inbox::requestOpenGaps() {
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
  if (lose_one_in_ > 0 && ++received_ % lose_one_in_ == 0) return;  // injected loss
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
