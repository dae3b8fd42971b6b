// The name-keeping decodes of tick_t and done_t against lcm-gen's own decode: the same return
// value, the same exception, the same message, for reused messages (same names, other names,
// fewer, none), every truncation and random corruptions of the bytes.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cosim/bus.h"
#include "cosim/name_keeping_decode.h"

namespace aerocosim {
namespace {

bool sameHeader(const header_t& a, const header_t& b) {
  return a.sim_time_ns == b.sim_time_ns && a.tick == b.tick && a.seq == b.seq && a.run_id == b.run_id;
}
bool same(const tick_t& a, const tick_t& b) {
  return sameHeader(a.header, b.header) && a.final_tick == b.final_tick && a.n_channels == b.n_channels &&
         a.channel == b.channel && a.last_seq == b.last_seq;
}
bool same(const done_t& a, const done_t& b) {
  return sameHeader(a.header, b.header) && a.participant == b.participant && a.n_channels == b.n_channels &&
         a.channel == b.channel && a.last_seq == b.last_seq;
}

template <typename Msg>
std::vector<char> encoded(const Msg& m) {
  std::vector<char> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return bytes;
}

/// Decodes the same bytes into two copies of `reused`, one by lcm-gen, one keeping names.
template <typename Msg>
void expectSameDecode(const Msg& reused, const std::vector<char>& bytes, std::size_t size, const std::string& what) {
  Msg by_lcm = reused, kept = reused;
  int r_lcm = 0, r_kept = 0;
  bool threw_lcm = false, threw_kept = false;
  try {
    r_lcm = by_lcm.decode(bytes.data(), 0, static_cast<int>(size));
  } catch (const std::exception&) {
    threw_lcm = true;
  }
  try {
    r_kept = decodeKeepingNames(kept, bytes.data(), static_cast<int>(size));
  } catch (const std::exception&) {
    threw_kept = true;
  }
  ASSERT_EQ(threw_lcm, threw_kept) << what;
  if (threw_lcm) return;
  ASSERT_EQ(r_lcm, r_kept) << what;
  EXPECT_TRUE(same(by_lcm, kept)) << what;
}

tick_t tickWith(std::vector<std::string> names, int64_t k) {
  tick_t t;
  t.header = {k * 1000000, k, k + 3, 77};
  t.final_tick = static_cast<int8_t>(k % 2);
  t.n_channels = static_cast<int32_t>(names.size());
  t.channel = std::move(names);
  for (int i = 0; i < t.n_channels; ++i) t.last_seq.push_back(k * 10 + i);
  return t;
}

done_t doneWith(const std::string& who, std::vector<std::string> names, int64_t k) {
  done_t d;
  d.header = {k * 1000000, k, k + 5, 77};
  d.participant = who;
  d.n_channels = static_cast<int32_t>(names.size());
  d.channel = std::move(names);
  for (int i = 0; i < d.n_channels; ++i) d.last_seq.push_back(k * 7 + i);
  return d;
}

const std::vector<std::string> kNames = {"ACTUATOR_CMD", "DONE_CONTROLLER", "PLANT_STATE", "SENSOR_JOINT"};
const std::vector<std::string> kOther = {"ACTUATOR_CMD", "DONE_CONTROLLEX", "PLANT_STATE_", "SENSOR", "TICK"};

TEST(NameKeepingDecode, TickAsLcmDecodesIntoReusedMessages) {
  const std::vector<tick_t> reused = {tick_t{}, tickWith(kNames, 1), tickWith(kOther, 2), tickWith({}, 3),
                                      tickWith({"A", "B", "C", "D", "E", "F", "G"}, 4)};
  const std::vector<tick_t> sent = {tickWith(kNames, 5), tickWith(kOther, 6), tickWith({}, 7), tickWith({""}, 8)};
  for (std::size_t r = 0; r < reused.size(); ++r)
    for (std::size_t s = 0; s < sent.size(); ++s) {
      const std::vector<char> bytes = encoded(sent[s]);
      for (std::size_t size = 0; size <= bytes.size(); ++size)
        expectSameDecode(reused[r], bytes, size,
                         "tick: reused " + std::to_string(r) + ", sent " + std::to_string(s) + ", " +
                             std::to_string(size) + " bytes");
    }
}

TEST(NameKeepingDecode, DoneAsLcmDecodesIntoReusedMessages) {
  const std::vector<done_t> reused = {done_t{}, doneWith("controller", kNames, 1), doneWith("sensor", kOther, 2),
                                      doneWith("logger", {}, 3)};
  const std::vector<done_t> sent = {doneWith("controller", kNames, 5), doneWith("controllers", kOther, 6),
                                    doneWith("x", {}, 7)};
  for (std::size_t r = 0; r < reused.size(); ++r)
    for (std::size_t s = 0; s < sent.size(); ++s) {
      const std::vector<char> bytes = encoded(sent[s]);
      for (std::size_t size = 0; size <= bytes.size(); ++size)
        expectSameDecode(reused[r], bytes, size,
                         "done: reused " + std::to_string(r) + ", sent " + std::to_string(s) + ", " +
                             std::to_string(size) + " bytes");
    }
}

// Corrupted bytes: lengths that are negative, zero, too large or off by some, as the Inbox
// hands them on (it decodes only what passes checkMessage's count test: a forged count of
// 2^31 names would have both decodes construct them).
TEST(NameKeepingDecode, AsLcmOnCorruptedBytes) {
  int decoded = 0;
  std::mt19937 rng(11);
  const tick_t tick = tickWith(kNames, 9);
  const done_t done = doneWith("controller", kNames, 9);
  const std::vector<char> tick_bytes = encoded(tick), done_bytes = encoded(done);
  for (int trial = 0; trial < 4000; ++trial) {
    const bool is_tick = trial % 2 == 0;
    std::vector<char> bytes = is_tick ? tick_bytes : done_bytes;
    const int flips = 1 + static_cast<int>(rng() % 3);
    for (int f = 0; f < flips; ++f) {
      // Mostly in the counts and names (after the fingerprint and header), sometimes anywhere.
      const std::size_t at = rng() % 4 == 0 ? rng() % bytes.size() : 40 + rng() % (bytes.size() - 40);
      bytes[at] = static_cast<char>(rng() % 4 == 0 ? 0xff : rng() % 256);
    }
    const std::string what = "trial " + std::to_string(trial);
    const int64_t hash = is_tick ? tick_t::getHash() : done_t::getHash();
    if (checkMessage(bytes.data(), bytes.size(), hash, nullptr)) continue;
    ++decoded;
    if (is_tick)
      expectSameDecode(tick, bytes, bytes.size(), what);
    else
      expectSameDecode(done, bytes, bytes.size(), what);
  }
  EXPECT_GT(decoded, 1000);
}

}  // namespace
}  // namespace aerocosim
