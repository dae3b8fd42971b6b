// Every participant's repairs are reported, not only the plant's: under the built-in drop
// injection (lockstep.drop_one_in) each one loses messages it publishes and sees gaps in what it
// receives, and summary.json and `aerocosim analyze` give its gaps repaired, resend requests,
// resends served, messages refused and refused sends.
#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

void expectEveryParticipantRepaired(const nlohmann::json& summary, const std::string& what) {
  ASSERT_TRUE(summary.contains("bus")) << what << ": " << summary.dump(2);
  for (const char* who : {"plant", "sensor", "controller", "logger"}) {
    ASSERT_TRUE(summary["bus"].contains(who)) << what << ": no bus counts of the " << who;
    const auto& b = summary["bus"][who];
    // The plant asks for a late answer before a later message can show a gap: its repairs are
    // resend requests; every other participant also sees gaps in the streams it follows.
    if (std::string(who) != "plant") {
      EXPECT_GT(b["repaired_gaps"].get<int64_t>(), 0) << what << ", " << who << ": " << b.dump();
    }
    EXPECT_GT(b["resend_requests"].get<int64_t>(), 0) << what << ", " << who << ": " << b.dump();
    EXPECT_GT(b["resends_served"].get<int64_t>(), 0) << what << ", " << who << " (its own drops): " << b.dump();
    EXPECT_EQ(b["rejected_messages"].get<int64_t>(), 0) << what << ", " << who;
    EXPECT_EQ(b["failed_sends"].get<int64_t>(), 0) << what << ", " << who;
  }
  EXPECT_EQ(summary["lost_messages"].get<int64_t>(), 0) << what;
}

TEST(BusCounts, EveryParticipantReportsItsRepairs) {
  const std::string dir = freshDir("bus-counts");
  const std::string sc =
      scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 1\nlockstep:\n  drop_one_in: 50");
  expectEveryParticipantRepaired(runAndSummarize(sc, dir + "/in", "--inprocess"), "in-process");
  // Over udpm on a group and port of this test's own (ttl=0: the host only).
  const std::string url = "udpm://239.255.77." + std::to_string(20 + getpid() % 200) + ":" +
                          std::to_string(30000 + getpid() % 20000) + "?ttl=0";
  expectEveryParticipantRepaired(runAndSummarize(sc, dir + "/multi", "--lcm-url '" + url + "'"), "multi-process");
  const CommandResult d = runCommand(aerocosim() + " diff " + dir + "/multi " + dir + "/in");
  EXPECT_EQ(d.exit_code, 0) << "the counts differ, the payloads must not: " << d.output;

  const CommandResult a = runCommand(aerocosim() + " analyze " + dir + "/multi");
  EXPECT_EQ(a.exit_code, 0) << a.output;
  for (const char* who : {"plant", "sensor", "controller", "logger"})
    EXPECT_NE(a.output.find(std::string("bus, ") + who + ": "), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("resend requests"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("refused sends"), std::string::npos) << a.output;
}

// Without injected loss nothing is repaired in one process: the counts are facts, not noise.
TEST(BusCounts, NothingRepairedWithoutLoss) {
  const std::string dir = freshDir("bus-counts-clean");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 0.5");
  const auto s = runAndSummarize(sc, dir + "/in", "--inprocess");
  for (const char* who : {"plant", "sensor", "controller", "logger"}) {
    ASSERT_TRUE(s["bus"].contains(who)) << s.dump(2);
    EXPECT_EQ(s["bus"][who]["repaired_gaps"].get<int64_t>(), 0) << who;
    EXPECT_EQ(s["bus"][who]["resends_served"].get<int64_t>(), 0) << who;
  }
}

}  // namespace
}  // namespace aerocosim::testing
