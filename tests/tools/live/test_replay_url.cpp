// Which LCM URLs `aerocosim replay` and `logplayer-gui` may publish on: nothing that leaves
// the host unless asked for.
#include <gtest/gtest.h>

#include "cosim/process_main.h"
#include "tools/live/replay.h"

namespace aerocosim {
namespace {

TEST(ReplayUrl, HostLocalBusesAreAccepted) {
  EXPECT_EQ(replayUrlProblem(kDefaultLcmUrl, false), "");
  EXPECT_EQ(replayUrlProblem("udpm://239.255.76.67:7667", false), "");  // liblcm's default ttl: 0
  EXPECT_EQ(replayUrlProblem("udpm://239.255.1.2:30000?recv_buf_size=4194304&ttl=0", false), "");
  EXPECT_EQ(replayUrlProblem("udpm://239.255.1.2:30000?ttl=1", false), "");  // this link: the multi-host tests
  EXPECT_EQ(replayUrlProblem("file:///tmp/copy.lcm?mode=w", false), "");
  EXPECT_EQ(replayUrlProblem("tcpq://127.0.0.1:7700", false), "");
  EXPECT_EQ(replayUrlProblem("tcpq://localhost:7700", false), "");
}

TEST(ReplayUrl, WhatCouldLeaveTheHostIsRefusedWithTheReason) {
  const std::string routed = replayUrlProblem("udpm://239.255.1.2:30000?ttl=2", false);
  EXPECT_NE(routed.find("--allow-routed"), std::string::npos) << routed;
  EXPECT_EQ(replayUrlProblem("udpm://239.255.1.2:30000?ttl=2", true), "");
  EXPECT_NE(replayUrlProblem("udpm://239.255.1.2:30000?ttl=one", true).find("no ttl"), std::string::npos);
  EXPECT_NE(replayUrlProblem("udpm://239.255.1.2:30000?ttl=300", true).find("no ttl"), std::string::npos);
  EXPECT_NE(replayUrlProblem("tcpq://192.0.2.1:7700", true).find("off this host"), std::string::npos);
  EXPECT_NE(replayUrlProblem("memq://", false).find("no other process"), std::string::npos);
  EXPECT_NE(replayUrlProblem("mpudpm://239.255.1.2:30000", false).find("mpudpm"), std::string::npos);
  EXPECT_NE(replayUrlProblem("239.255.1.2:30000", false).find("no LCM URL"), std::string::npos);
}

}  // namespace
}  // namespace aerocosim
