#include "cosim/bus.h"

#include <stdexcept>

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
  const auto it = seen_.find(channel);
  return it == seen_.end() ? -1 : it->second;
}

void Inbox::handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  RawHeader h;
  if (peekHeader(rbuf->data, rbuf->data_size, h)) {
    int64_t& last = seen_.try_emplace(channel, -1).first->second;
    if (h.seq > last) {
      if (h.seq > last + 1 && first_gap_.empty())
        first_gap_ = channel + ": seq " + std::to_string(last + 1) + ".." + std::to_string(h.seq - 1) + " missing";
      lost_ += h.seq - last - 1;
      last = h.seq;
    }
  }
  if (any_) {
    any_(channel, rbuf);
  } else {
    const auto it = typed_.find(channel);
    if (it != typed_.end()) it->second(rbuf);
  }
  if (after_each_) after_each_();
}

}  // namespace aerocosim
