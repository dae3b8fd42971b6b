// Real-time runs (docs/realtime.md): the plant paced to the wall clock, the
// others free. Timing is reported, never judged here: the tests check that the figures exist
// and add up, that late and missing commands are counted, that the vehicle still flies, and
// that bad options are refused before anything is written.
#include <cmath>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

void expectRealtimeFigures(const nlohmann::json& j, double speed) {
  ASSERT_EQ(j["status"], "complete") << j.dump(2);
  EXPECT_EQ(j["clock"], "realtime");
  ASSERT_TRUE(j.contains("realtime")) << j.dump(2);
  const auto& r = j["realtime"];
  EXPECT_DOUBLE_EQ(r["speed"].get<double>(), speed);
  EXPECT_NEAR(r["period_s"].get<double>(), 1e-3 / speed, 1e-12);
  for (const char* q : {"p50", "p99", "max"}) {
    const double us = r["jitter_us"][q].get<double>();
    EXPECT_TRUE(std::isfinite(us) && us >= 0.0) << q << " " << us;
  }
  EXPECT_LE(r["jitter_us"]["p50"].get<double>(), r["jitter_us"]["p99"].get<double>());
  EXPECT_LE(r["jitter_us"]["p99"].get<double>(), r["jitter_us"]["max"].get<double>());
  // Every tick after the warm-up is paced; commands are due every other tick from the first on.
  EXPECT_EQ(r["ticks"].get<int64_t>(), j["expected_ticks"].get<int64_t>() + 1 - 20);
  EXPECT_GT(r["commands_due"].get<int64_t>(), j["expected_ticks"].get<int64_t>() / 2 - 50);
  EXPECT_LE(r["deadline_misses"].get<int64_t>(), r["commands_due"].get<int64_t>());
  EXPECT_GT(r["commands_received"].get<int64_t>(), 0);
  EXPECT_TRUE(j["complete"].get<bool>());
}

TEST(Realtime, InProcessRunIsPacedAndStillTracks) {
  const std::string dir = freshDir("realtime-in");
  const auto j =
      runAndSummarize(scenarioPath("rc_tracking.yaml"), dir + "/run", "--inprocess --realtime --set duration_s=2");
  expectRealtimeFigures(j, 1.0);
  EXPECT_LT(j["tracking_error_m"].get<double>(), 0.05);
  EXPECT_EQ(j["mode"], "inprocess");
}

TEST(Realtime, SpeedFactorScalesThePeriod) {
  const std::string dir = freshDir("realtime-speed");
  const auto j = runAndSummarize(scenarioPath("rc_tracking.yaml"), dir + "/run",
                                 "--inprocess --realtime --speed 4 --set duration_s=2");
  expectRealtimeFigures(j, 4.0);
}

TEST(Realtime, MultiProcessRunCountsTheCommandsOfAStalledController) {
  // The controller blocks 60 ms at tick 1000: the plant goes on, holds the last command and
  // counts each tick a command was due (about 30) as a miss; the late ones are applied after.
  // (How well the vehicle rides it out depends on the timing: not judged here.)
  const std::string dir = freshDir("realtime-stall");
  const CommandResult r = runCommand("AEROCOSIM_TEST_STALL=controller@1000:0.06 " + aerocosim() + " run " +
                                     scenarioPath("rc_tracking.yaml") +
                                     " --netns --realtime --no-progress --set duration_s=3 --out " + dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = readJson(dir + "/run/summary.json");
  expectRealtimeFigures(j, 1.0);
  EXPECT_EQ(j["mode"], "multiprocess");
  EXPECT_GE(j["realtime"]["deadline_misses"].get<int64_t>(), 20) << j["realtime"].dump();
  EXPECT_GE(j["realtime"]["late_commands"].get<int64_t>(), 1) << j["realtime"].dump();
}

TEST(Realtime, AnExternalControllerThatDiesIsNamed) {
  const std::string dir = freshDir("realtime-dies");
  const CommandResult r = runCommand(
      aerocosim() + " run " + scenarioPath("rc_tracking.yaml") +
      " --netns --realtime --no-progress --set duration_s=2 --controller-cmd 'exit 3' --out " + dir + "/run");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("controller (--controller-cmd)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exited with code 3"), std::string::npos) << r.output;
  EXPECT_EQ(readJson(dir + "/run/summary.json")["status"], "failed");
}

TEST(Realtime, BadOptionsAreRefusedBeforeAnythingIsWritten) {
  const std::string dir = freshDir("realtime-bad");
  const std::string run =
      aerocosim() + " run " + scenarioPath("rc_tracking.yaml") + " --no-progress --out " + dir + "/run ";
  for (const char* flags : {"--speed 2", "--realtime --speed 0", "--realtime --speed -1", "--realtime --speed nan",
                            "--realtime --pace 1", "--inprocess --controller-cmd true", "--rt-priority 10"}) {
    const CommandResult r = runCommand(run + std::string(flags));
    EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.output;
    EXPECT_FALSE(std::ifstream(dir + "/run/summary.json").good()) << flags;
  }
}

}  // namespace
}  // namespace aerocosim::testing
