#pragma once
// Damaged copies of a real LCM log for the readers' fuzz tests: random bytes, event lengths of
// 0x7fffffff, negative, zero or past the end, a cut in every field of an event, a false sync
// word, bytes inserted, deleted or an event written twice, and (what a reader cannot see but
// `diff` must) a changed byte in a message's body. Deterministic: the same seed, the same copies.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace aerocosim::testing {

class LogMutations {
 public:
  /// One damaged copy: what was done (for a failure message) and the bytes.
  struct Mutation {
    std::string what;
    std::string bytes;
    /// Only bytes inside message bodies changed (past their aerocosim header): every event
    /// is still where it was, and its payload differs from the original's.
    bool bodies_only = false;
  };
  /// Where one event of the original lies.
  struct Span {
    std::size_t offset = 0, channel_len = 0, data_len = 0;
    std::string channel;
    std::size_t end() const { return offset + kHeader + channel_len + data_len; }
  };
  static constexpr std::size_t kHeader = 28;
  static constexpr uint32_t kSync = 0xEDA1DA01u;

  LogMutations(std::string original, uint64_t seed) : original_(std::move(original)), random_(seed) {
    for (std::size_t at = 0; at + kHeader <= original_.size();) {
      Span s;
      s.offset = at;
      s.channel_len = static_cast<std::size_t>(readBigEndian(at + 20));
      s.data_len = static_cast<std::size_t>(readBigEndian(at + 24));
      s.channel = original_.substr(at + kHeader, s.channel_len);
      at = s.end();
      if (at > original_.size()) break;
      events_.push_back(s);
    }
  }
  const std::vector<Span>& events() const { return events_; }

  /// The next damaged copy: one to three damages (a body change alone, a quarter of the time).
  Mutation next() {
    Mutation m;
    m.bytes = original_;
    if (pick(4) == 0) {
      changeBody(m);
      m.bodies_only = true;
      return m;
    }
    const int n = 1 + static_cast<int>(pick(3));
    for (int i = 0; i < n; ++i) damage(m);
    return m;
  }

 private:
  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(random_); }
  uint8_t randomByte() { return static_cast<uint8_t>(pick(256)); }
  const Span& anyEvent() { return events_[pick(events_.size())]; }
  uint64_t readBigEndian(std::size_t at) const {
    uint64_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<uint8_t>(original_[at + static_cast<std::size_t>(i)]);
    return v;
  }
  static void putBigEndian(std::string& b, std::size_t at, uint32_t v) {
    for (int i = 0; i < 4 && at + static_cast<std::size_t>(i) < b.size(); ++i)
      b[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  }
  static std::string hex(uint64_t v) {
    char s[32];
    std::snprintf(s, sizeof s, "0x%llx", static_cast<unsigned long long>(v));
    return s;
  }

  /// A body byte (past the 8-byte fingerprint and the 32-byte header) of an event on a
  /// channel `diff` compares, changed to another value.
  void changeBody(Mutation& m) {
    for (;;) {
      const Span& e = anyEvent();
      const bool compared = e.channel == "PLANT_STATE" || e.channel == "ACTUATOR_CMD" || e.channel == "REFERENCE" ||
                            e.channel.rfind("SENSOR_", 0) == 0;
      if (!compared || e.data_len <= 40) continue;
      const std::size_t at = e.offset + kHeader + e.channel_len + 40 + pick(e.data_len - 40);
      m.bytes[at] = static_cast<char>(static_cast<uint8_t>(m.bytes[at]) ^ (1 + pick(255)));
      m.what += "body byte " + std::to_string(at) + " of " + e.channel + "; ";
      return;
    }
  }

  void damage(Mutation& m) {
    std::string& b = m.bytes;
    if (b.size() < 2 * kHeader) return;
    const Span& e = anyEvent();
    switch (pick(7)) {
      case 0: {  // random bytes anywhere
        const std::size_t k = 1 + pick(16);
        for (std::size_t i = 0; i < k; ++i) b[pick(b.size())] = static_cast<char>(randomByte());
        m.what += std::to_string(k) + " random bytes; ";
        break;
      }
      case 1: {  // a length field: huge, negative, zero, one past the end, exactly the rest, any
        const std::size_t field = e.offset + (pick(2) == 0 ? 20 : 24);
        if (field + 4 > b.size()) break;
        const std::size_t rest = b.size() - std::min(b.size(), e.offset + kHeader);
        const uint32_t values[] = {0x7fffffffu,
                                   0x80000000u,
                                   0xffffffffu,
                                   0u,
                                   1u,
                                   static_cast<uint32_t>(rest + 1),
                                   static_cast<uint32_t>(rest),
                                   static_cast<uint32_t>(pick(1u << 31))};
        const uint32_t v = values[pick(8)];
        putBigEndian(b, field, v);
        m.what += "length at " + std::to_string(field) + " = " + hex(v) + "; ";
        break;
      }
      case 2: {  // a cut inside one field of an event (sync, number, time, lengths, channel, data)
        const std::size_t bounds[] = {0, 4, 12, 20, 24, 28, 28 + e.channel_len, 28 + e.channel_len + e.data_len};
        const std::size_t f = pick(7);
        const std::size_t at = e.offset + bounds[f] + pick(std::max<std::size_t>(1, bounds[f + 1] - bounds[f]));
        if (at < b.size()) b.resize(at);
        m.what += "cut at " + std::to_string(at) + "; ";
        break;
      }
      case 3: {  // a false sync word inside a body, alone or with a plausible header after it
        if (e.data_len < 8) break;
        const std::size_t at = e.offset + kHeader + e.channel_len + pick(e.data_len - 4);
        if (at + 4 > b.size()) break;
        putBigEndian(b, at, kSync);
        if (pick(2) == 0 && at + kHeader <= b.size()) {
          putBigEndian(b, at + 20, static_cast<uint32_t>(1 + pick(63)));
          putBigEndian(b, at + 24, static_cast<uint32_t>(pick(400)));
        }
        m.what += "false sync word at " + std::to_string(at) + "; ";
        break;
      }
      case 4: {  // garbage inserted at an event's start or anywhere
        const std::size_t at = pick(2) == 0 ? e.offset : pick(b.size());
        std::string garbage(1 + pick(64), '\0');
        for (char& c : garbage) c = static_cast<char>(randomByte());
        b.insert(std::min(at, b.size()), garbage);
        m.what += std::to_string(garbage.size()) + " bytes inserted at " + std::to_string(at) + "; ";
        break;
      }
      case 5: {  // bytes deleted
        const std::size_t at = pick(b.size()), n = std::min(b.size() - at, 1 + pick(200));
        b.erase(at, n);
        m.what += std::to_string(n) + " bytes deleted at " + std::to_string(at) + "; ";
        break;
      }
      default: {  // an event written twice, at another event's start
        const Span& to = anyEvent();
        if (e.end() > b.size() || to.offset > b.size()) break;
        b.insert(to.offset, original_.substr(e.offset, e.end() - e.offset));
        m.what += "event at " + std::to_string(e.offset) + " copied to " + std::to_string(to.offset) + "; ";
        break;
      }
    }
  }

  std::string original_;
  std::mt19937_64 random_;
  std::vector<Span> events_;
};

}  // namespace aerocosim::testing
