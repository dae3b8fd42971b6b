// The direct transport delivers as memq does: one FIFO queue, each message to the subscribers
// of its channel in subscription order (patterns included, also for channels named later),
// matched when it is dispatched, not when it was published.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cosim/direct_transport.h"

namespace aerocosim {
namespace {

struct Heard {
  std::vector<std::string> log;
  std::string who;
};

void record(void* context, ChannelId channel, const lcm::ReceiveBuffer* rbuf) {
  auto* h = static_cast<Heard*>(context);
  h->log.push_back(h->who + ":" + std::to_string(channel) + ":" +
                   std::string(static_cast<const char*>(rbuf->data), rbuf->data_size));
}

TEST(DirectTransport, DeliversInPublishOrderToSubscribersInSubscriptionOrder) {
  DirectTransport dut;
  const ChannelId a = dut.channelId("A"), b = dut.channelId("B_X");
  EXPECT_EQ(dut.channelId("A"), a);  // interned once
  EXPECT_EQ(dut.channelName(b), "B_X");
  Heard first{{}, "1"}, second{{}, "2"}, pattern{{}, "p"};
  dut.subscribe(a, &record, &first);
  dut.subscribePattern("B_.*", &record, &pattern);
  dut.subscribe(a, &record, &second);
  dut.publish(a, "x", 1);
  dut.publish(b, "y", 1);
  const ChannelId c = dut.channelId("B_LATER");  // a pattern also matches channels named later
  dut.publish(c, "z", 1);
  Heard late{{}, "late"};
  dut.subscribe(a, &record, &late);  // after the publish, before the dispatch: it hears it (memq)
  int handled = 0;
  while (dut.handleTimeout(0) > 0) ++handled;
  EXPECT_EQ(handled, 3);
  EXPECT_EQ(first.log, (std::vector<std::string>{"1:0:x"}));
  EXPECT_EQ(second.log, (std::vector<std::string>{"2:0:x"}));
  EXPECT_EQ(late.log, (std::vector<std::string>{"late:0:x"}));
  EXPECT_EQ(pattern.log, (std::vector<std::string>{"p:1:y", "p:" + std::to_string(c) + ":z"}));
  EXPECT_EQ(dut.handleTimeout(0), 0);
}

TEST(DirectTransport, WhatAHandlerPublishesGoesBehindAndTheQueueGrows) {
  DirectTransport dut;
  const ChannelId a = dut.channelId("A");
  struct Echo {
    DirectTransport& t;
    ChannelId a;
    std::vector<std::string> heard;
    static void on(void* self, ChannelId, const lcm::ReceiveBuffer* rbuf) {
      auto* e = static_cast<Echo*>(self);
      const std::string s(static_cast<const char*>(rbuf->data), rbuf->data_size);
      e->heard.push_back(s);
      // Published during the dispatch (the ring grows past its first size meanwhile).
      if (s.size() < 3)
        for (int i = 0; i < 40; ++i) e->t.publish(e->a, (s + "+").data(), s.size() + 1);
    }
  } echo{dut, a, {}};
  dut.subscribe(a, &Echo::on, &echo);
  dut.publish(a, "m", 1);
  dut.publish(a, "n", 1);
  while (dut.handleTimeout(0) > 0) {
  }
  ASSERT_EQ(echo.heard.size(), 2u + 80u + 80u * 40u);
  EXPECT_EQ(echo.heard[0], "m");
  EXPECT_EQ(echo.heard[1], "n");
  EXPECT_EQ(echo.heard[2], "m+");
  EXPECT_EQ(echo.heard[42], "n+");
  EXPECT_EQ(echo.heard.back(), "n++");
}

}  // namespace
}  // namespace aerocosim
