// The bus under hostile or stray traffic (memq): short, random, wrong-fingerprint, other-type
// and forged-seq messages on tracked channels are counted per reason and channel and never
// delivered, held or sequence-tracked; the real messages still arrive once and in order.
// Refused sends and failing handlers never throw through the bus.
#include <chrono>
#include <random>

#include <gtest/gtest.h>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/event_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/resend_t.hpp"
#include "aerocosim/tick_t.hpp"

#include "cosim/bus.h"

namespace aerocosim {
namespace {

constexpr int64_t kRun = 77;

void drain(lcm::LCM& lcm) {
  while (handleTimeout(lcm, 0) > 0) {
  }
}

void putBigEndian(std::string& s, std::size_t at, int64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) {
    s[at + static_cast<std::size_t>(i)] = static_cast<char>(v & 0xff);
    v = static_cast<int64_t>(static_cast<uint64_t>(v) >> 8);
  }
}

template <typename Msg>
std::string encoded(Msg& m) {
  std::string s(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(s.data(), 0, static_cast<int>(s.size()));
  return s;
}

/// A fingerprint and a header of our run (huge seq), then random bytes.
std::string forged(std::mt19937_64& rng, int64_t fingerprint, std::size_t size, int64_t seq) {
  std::string s(size, '\0');
  for (auto& c : s) c = static_cast<char>(rng() & 0xff);
  putBigEndian(s, 0, fingerprint, 8);
  putBigEndian(s, 24, seq, 8);
  putBigEndian(s, 32, kRun, 8);
  return s;
}

void send(lcm::LCM& lcm, const std::string& channel, const std::string& bytes) {
  lcm.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
}

TEST(BusHostile, GarbageOnTrackedChannelsIsCountedAndRealMessagesFlowInOrder) {
  lcm::LCM lcm("memq://");
  Publisher pub(lcm, "plant", kRun);
  Publisher requester(lcm, "sensor", kRun);
  Inbox dut(lcm);
  dut.expectRun(kRun);
  dut.onGap([&](const std::string& ch, int64_t first, int64_t last) { requester.requestResend(ch, first, last); });
  std::vector<int64_t> ticks, states;
  dut.on<tick_t>("TICK", [&](const tick_t& t) { ticks.push_back(t.header.seq); });
  dut.on<plant_state_t>("PLANT_STATE", [&](const plant_state_t& s) { states.push_back(s.header.seq); });
  std::mt19937_64 rng(3);

  int short_sent = 0, random_sent = 0, fingerprint_sent = 0, type_sent = 0, body_sent = 0, reach_sent = 0;
  for (int k = 0; k < 50; ++k) {
    for (const std::string ch : {"TICK", "PLANT_STATE"}) {
      const int64_t own = ch == "TICK" ? tick_t::getHash() : plant_state_t::getHash();
      send(lcm, ch, std::string(static_cast<std::size_t>(rng() % kMinMessageBytes), 'x'));  // short, even empty
      ++short_sent;
      std::string random(kMinMessageBytes + rng() % 200, '\0');
      for (auto& c : random) c = static_cast<char>(rng() & 0xff);
      random[0] = 0x11;  // (random bytes make no aerocosim fingerprint, but be sure)
      send(lcm, ch, random);
      ++random_sent;
      send(lcm, ch, forged(rng, static_cast<int64_t>(rng()), 60, int64_t{1} << 60));  // a fake far gap
      ++fingerprint_sent;
      actuator_cmd_t cmd{};  // a valid message of another type, our run, the next seq
      cmd.header.run_id = kRun;
      cmd.header.seq = k;
      send(lcm, ch, encoded(cmd));
      ++type_sent;
      send(lcm, ch, forged(rng, own, 45, k));  // own fingerprint, truncated body
      ++body_sent;
      // Own fingerprint, a forged array count of 2^31 - 1: refused before any allocation.
      std::string huge = forged(rng, own, 64, k);
      putBigEndian(huge, ch == "TICK" ? 41 : 40, 0x7fffffff, 4);
      send(lcm, ch, huge);
      ++body_sent;
    }
    // A well-formed message of the right type, but a seq no publisher could ever repair up to.
    tick_t far{};
    far.header.run_id = kRun;
    far.header.seq = k + 100000;
    send(lcm, "TICK", encoded(far));
    ++reach_sent;
    tick_t t{};
    pub.publish("TICK", t, k, k);
    plant_state_t s{};
    s.nq = 4;
    s.q.assign(4, 0.0);
    s.nv = 4;
    s.v.assign(4, 0.0);
    pub.publish("PLANT_STATE", s, k, k);
    drain(lcm);
  }
  std::vector<int64_t> expected(50);
  for (int i = 0; i < 50; ++i) expected[static_cast<std::size_t>(i)] = i;
  EXPECT_EQ(ticks, expected);
  EXPECT_EQ(states, expected);
  EXPECT_FALSE(dut.hasOpenGaps()) << dut.pendingGaps();
  EXPECT_EQ(dut.repairedGaps(), 0);
  EXPECT_EQ(dut.lastSeq("TICK"), 49);
  EXPECT_EQ(dut.rejectedMessages(Reject::TooShort), short_sent);
  EXPECT_EQ(dut.rejectedMessages(Reject::WrongFingerprint), random_sent + fingerprint_sent);
  EXPECT_EQ(dut.rejectedMessages(Reject::WrongType), type_sent);
  EXPECT_EQ(dut.rejectedMessages(Reject::Undecodable), body_sent);
  EXPECT_EQ(dut.rejectedMessages(Reject::SeqOutOfReach), reach_sent);
  EXPECT_EQ(dut.rejectedMessages("TICK", Reject::WrongType), 50);
  EXPECT_EQ(dut.rejectedMessages("PLANT_STATE", Reject::TooShort), 50);
  EXPECT_EQ(dut.rejectedMessages(), short_sent + random_sent + fingerprint_sent + type_sent + body_sent + reach_sent);
  EXPECT_EQ(dut.foreignMessages(), 0);
  EXPECT_NE(dut.rejectionSummary().find("TICK: 50 too short"), std::string::npos) << dut.rejectionSummary();
}

TEST(BusHostile, RawListenerSeesNoGarbageOnOurChannelsAndNoFakeGaps) {
  lcm::LCM lcm("memq://");
  Publisher pub(lcm, "plant", kRun);
  Inbox dut(lcm);
  dut.expectRun(kRun);
  int gap_requests = 0;
  dut.onGap([&](const std::string&, int64_t, int64_t) { ++gap_requests; });
  std::vector<std::pair<std::string, int64_t>> heard;
  dut.onAny([&](const std::string& ch, const lcm::ReceiveBuffer* rb) {
    RawHeader h;
    heard.emplace_back(ch, peekHeader(rb->data, rb->data_size, h) ? h.seq : -99);
  });
  std::mt19937_64 rng(5);
  for (int k = 0; k < 10; ++k) {
    send(lcm, "PLANT_STATE", forged(rng, static_cast<int64_t>(rng()), 80, int64_t{1} << 50));
    send(lcm, "DONE_SENSOR", std::string(12, 'z'));
    event_t wrong{};
    wrong.header.run_id = kRun;
    wrong.header.seq = k + 1;
    send(lcm, "TICK", encoded(wrong));
    send(lcm, "SOMEONE_ELSES", "hello");  // not an aerocosim channel: heard as it is
    event_t e{};
    pub.publish("EVENT_PLANT", e, k, k);
    drain(lcm);
  }
  std::vector<std::pair<std::string, int64_t>> expected;
  for (int k = 0; k < 10; ++k) {
    expected.emplace_back("SOMEONE_ELSES", -99);
    expected.emplace_back("EVENT_PLANT", k);
  }
  EXPECT_EQ(heard, expected);
  EXPECT_EQ(gap_requests, 0);
  EXPECT_FALSE(dut.hasOpenGaps());
  EXPECT_EQ(dut.rejectedMessages("PLANT_STATE", Reject::WrongFingerprint), 10);
  EXPECT_EQ(dut.rejectedMessages("DONE_SENSOR", Reject::TooShort), 10);
  EXPECT_EQ(dut.rejectedMessages("TICK", Reject::WrongType), 10);
  EXPECT_EQ(dut.rejectedMessages(), 30);
}

TEST(BusHostile, ResendRequestsSurviveGarbage) {
  lcm::LCM lcm("memq://");
  Publisher dut(lcm, "plant", kRun);
  Publisher requester(lcm, "sensor", kRun);
  int delivered = 0;
  Inbox inbox(lcm);
  inbox.on<event_t>("EVENT_PLANT", [&](const event_t&) { ++delivered; });
  event_t e{};
  for (int k = 0; k < 3; ++k) dut.publish("EVENT_PLANT", e, k, k);
  drain(lcm);
  std::mt19937_64 rng(9);
  send(lcm, "RESEND_SENSOR", "");
  send(lcm, "RESEND_SENSOR", std::string(7, '\x01'));
  send(lcm, "RESEND_SENSOR", forged(rng, static_cast<int64_t>(rng()), 70, 0));  // our run, wrong type
  std::string bad = forged(rng, resend_t::getHash(), 60, 0);                    // right type, bad body
  putBigEndian(bad, 40, 0x7ffffff0, 4);                                         // requester string "length"
  send(lcm, "RESEND_SENSOR", bad);
  actuator_cmd_t cmd{};
  cmd.header.run_id = kRun;
  send(lcm, "RESEND_SENSOR", encoded(cmd));
  drain(lcm);
  EXPECT_EQ(dut.rejectedResendRequests(), 3);  // the ones that claim our run id
  EXPECT_EQ(dut.resendsServed(), 0);
  requester.requestResend("EVENT_PLANT", 0, -1);  // a real request is still served
  drain(lcm);
  EXPECT_EQ(dut.resendsServed(), 3);
  EXPECT_EQ(delivered, 3);  // the resends were duplicates: dropped
}

TEST(BusHostile, AHandlerExceptionNeverCrossesLcmAndIsRethrownOutside) {
  lcm::LCM lcm("memq://");
  Publisher pub(lcm, "plant", kRun);
  Inbox dut(lcm);
  std::vector<int64_t> seen;
  dut.on<event_t>("EVENT_PLANT", [&](const event_t& e) {
    seen.push_back(e.header.seq);
    if (e.header.seq == 1) throw std::runtime_error("handler failed at seq 1");
  });
  event_t e{};
  for (int k = 0; k < 4; ++k) pub.publish("EVENT_PLANT", e, k, k);
  // liblcm's own handle() returns normally: nothing unwinds through its dispatch...
  for (int k = 0; k < 4; ++k) EXPECT_NO_THROW(lcm.handleTimeout(0));
  EXPECT_EQ(seen, (std::vector<int64_t>{0, 1}));  // ...and nothing more is delivered meanwhile
  // ...and the failure comes out at the next bus call made outside the dispatch.
  EXPECT_THROW(dut.lastSeq("EVENT_PLANT"), std::runtime_error);
  EXPECT_NO_THROW(dut.lastSeq("EVENT_PLANT"));  // once
  pub.publish("EVENT_PLANT", e, 4, 4);
  EXPECT_NO_THROW(drain(lcm));
  // Seq 2 and 3 were consumed while the failure was pending; 4 is held behind that gap.
  EXPECT_EQ(seen, (std::vector<int64_t>{0, 1}));
  EXPECT_TRUE(dut.hasOpenGaps());

  Inbox other(lcm);
  other.on<event_t>("EVENT_X", [](const event_t&) { throw std::logic_error("x"); });
  pub.publish("EVENT_X", e, 0, 0);
  EXPECT_THROW(drain(lcm), std::logic_error);  // aerocosim::handleTimeout rethrows directly
}

/// A transport that refuses sends, as the kernel does under an nftables output-hook drop or
/// ENOBUFS: LCM's file provider in read mode refuses every publish.
TEST(BusHostile, RefusedSendsAreLostMessagesNotExceptions) {
  const std::string path = ::testing::TempDir() + "/refusing-" + std::to_string(::getpid()) + ".lcm";
  {
    lcm::LogFile log(path, "w");
    lcm::LogEvent ev{0, 0, "X", 1, const_cast<char*>("x")};  // read mode wants a first event
    log.writeEvent(&ev);
  }
  lcm::LCM refusing("file://" + path + "?mode=r");
  ASSERT_TRUE(refusing.good());
  Publisher dut(refusing, "plant", kRun);
  event_t e{};
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 5; ++k) EXPECT_NO_THROW(dut.publish("EVENT_PLANT", e, k, k));
  EXPECT_NO_THROW(dut.requestResend("EVENT_SENSOR", 0, -1));
  EXPECT_NO_THROW(dut.republishLatest("EVENT_PLANT"));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));  // bounded retries
  EXPECT_EQ(dut.failedSends(), 7);
  EXPECT_EQ(dut.refusedSendAttempts(), 7 * Publisher::kSendAttempts);
  EXPECT_EQ(dut.lastSeq().at("EVENT_PLANT"), 4);  // numbered and kept for a resend
  std::remove(path.c_str());
}

}  // namespace
}  // namespace aerocosim
