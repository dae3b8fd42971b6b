// The bus over memq: every message of a channel is delivered once and in order, even when
// the publisher loses datagrams (they are requested again from its history).
#include <gtest/gtest.h>

#include "aerocosim/event_t.hpp"

#include "cosim/bus.h"

namespace aerocosim {
namespace {

void drain(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

TEST(Bus, HeaderIsReadableFromRawBytes) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  Publisher pub(lcm, "a", 1234);
  Inbox inbox(lcm);
  RawHeader seen;
  inbox.onAny([&](const std::string&, const lcm::ReceiveBuffer* rb) { peekHeader(rb->data, rb->data_size, seen); });
  event_t e;
  pub.publish("EVENT_A", e, 42, 42000000);
  drain(lcm);
  EXPECT_EQ(seen.tick, 42);
  EXPECT_EQ(seen.sim_time_ns, 42000000);
  EXPECT_EQ(seen.seq, 0);
  EXPECT_EQ(seen.run_id, 1234);
}

TEST(Bus, LostMessagesAreRepairedInOrderAndDuplicatesDropped) {
  lcm::LCM lcm("memq://");
  Publisher pub(lcm, "a", 1);
  pub.dropOneIn(3);  // the 3rd, 6th, 9th... first transmission never leaves
  Publisher requester(lcm, "b", 1);
  Inbox inbox(lcm);
  inbox.onGap([&](const std::string& ch, int64_t first, int64_t last) { requester.requestResend(ch, first, last); });
  std::vector<int64_t> delivered;
  inbox.on<event_t>("EVENT_A", [&](const event_t& m) { delivered.push_back(m.header.seq); });
  for (int i = 0; i < 20; ++i) {
    event_t e;
    e.value = i;
    pub.publish("EVENT_A", e, i, i);
    drain(lcm);
  }
  // Tail loss (seq 20 would reveal seq 17..): ask up to the publisher's latest.
  pub.republishLatest("EVENT_A");
  pub.republishLatest("EVENT_A");
  drain(lcm);
  inbox.requestOpenGaps();
  requester.requestResend("EVENT_A", inbox.lastSeq("EVENT_A") + 1, -1);
  drain(lcm);
  std::vector<int64_t> expected;
  for (int i = 0; i < 20; ++i) expected.push_back(i);
  EXPECT_EQ(delivered, expected);
  EXPECT_GT(inbox.repairedGaps(), 0);
  EXPECT_GT(pub.resendsServed(), 0);
}

}  // namespace
}  // namespace aerocosim
