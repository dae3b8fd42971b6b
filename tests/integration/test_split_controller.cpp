// A controller split over two processes (controller.processes: split): the PVTOL's reference
// process feeding its DFL law, the omni MAV's kinematic outer loop feeding its dynamic loop. At the law's own rate it
// tracks as the single process does; its payloads are the same in one process and over udpm; each of its processes,
// killed mid-run, is named and stops the run; each can be replaced by a command of the user's.
#include <ostream>
#include <thread>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

/// A shipped scenario cut to `seconds` of sim time, in dir.
std::string scenarioShortened(const std::string& dir, const std::string& name, const std::string& seconds) {
  const std::string text = readText(scenarioPath(name + ".yaml"));
  const auto at = text.find("\nduration_s: ");
  const auto end = text.find('\n', at + 1);
  const std::string path = dir + "/" + name + "-" + seconds + "s.yaml";
  writeText(path, text.substr(0, at) + "\nduration_s: " + seconds + text.substr(end));
  return path;
}

/// A split scenario, the single one it splits, its stage, its RMS tracking metric, the age of the
/// stage's message the law acts on at equal rates (500 Hz) in lockstep, the stage's first tick.
struct Split {
  std::string scenario, single, stage, metric;
  double age_s;
  int first_tick;
  double rms(const nlohmann::json& s) const { return metric == "p_m" ? s["rms_error"]["p_m"] : s[metric]; }
};
std::ostream& operator<<(std::ostream& o, const Split& s) { return o << s.scenario; }

// The reference acts at the law's ticks: the law at tick k hears it from k - 2. The outer loop
// acts a tick before the law (its first action is at tick 1, where the sensors' samples of tick 0
// are covered): the law hears it from k - 1.
const Split kPvtol{"rc_tracking_split", "rc_tracking", "reference", "p_m", 0.002, 0};
const Split kOmni{"omni_pjd2_cascade", "omni_pjd2", "outer", "rms_position_error_m", 0.001, 1};

class SplitController : public ::testing::TestWithParam<Split> {};

TEST_P(SplitController, AtTheLawsRateTracksAsTheSingleProcessDoes) {
  const Split& p = GetParam();
  const std::string dir = freshDir("split-equal-rate-" + p.stage);
  const auto single = runAndSummarize(scenarioPath(p.single + ".yaml"), dir + "/single", "--inprocess");
  const auto split = runAndSummarize(scenarioPath(p.scenario + ".yaml"), dir + "/split", "--inprocess");
  EXPECT_LT(std::abs(p.rms(split) - p.rms(single)), 0.2 * p.rms(single)) << p.rms(single) << " vs " << p.rms(split);
  // The barrier covers what came before the law's tick.
  ASSERT_TRUE(split.contains("reference_age")) << split.dump();
  EXPECT_EQ(split["reference_age"]["channel"], p.stage == "reference" ? "REFERENCE" : "OMNI_TWIST_COMMAND");
  EXPECT_NEAR(split["reference_age"]["mean_s"].get<double>(), p.age_s, 1e-9);
  EXPECT_NEAR(split["reference_age"]["max_s"].get<double>(), p.age_s, 1e-9);
  // Its first command is as early as the single controller's.
  EXPECT_EQ(split["messages_per_channel"]["ACTUATOR_CMD"], single["messages_per_channel"]["ACTUATOR_CMD"]);
  EXPECT_FALSE(single.contains("reference_age"));
}

TEST_P(SplitController, MultiProcessGivesTheInProcessPayloads) {
  const Split& p = GetParam();
  const std::string dir = freshDir("split-udpm-" + p.stage);
  const auto multi = runMultiProcessAndInProcessAlike(scenarioShortened(dir, p.scenario, "3"), dir);
  for (const std::string& process : {std::string("plant"), std::string("sensor"), p.stage, std::string("controller"),
                                     std::string("logger")}) {  // five, each with its CPU time
    ASSERT_TRUE(multi["processes"].contains(process)) << multi["processes"].dump();
    const auto& u = multi["processes"][process];
    EXPECT_GT(u["cpu_user_s"].get<double>() + u["cpu_system_s"].get<double>(), 0.0) << process;
  }
}

// Kill -9 one of the split controller's processes once the log has grown: the launcher names it,
// stops the others and keeps what was logged.
TEST_P(SplitController, EachOfItsProcessesKilledStopsTheRunAndIsNamed) {
  const Split& p = GetParam();
  for (const std::string& victim : {p.stage, std::string("controller")}) {
    const std::string dir = freshDir("split-kill-" + victim);
    const std::string sc = scenarioShortened(dir, p.scenario, "60");
    std::thread killer([&] {
      for (int i = 0; i < 400; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (runCommand("test $(stat -c %s " + dir + "/run/log.lcm 2>/dev/null || echo 0) -gt 200000").exit_code != 0)
          continue;
        if (runCommand("pkill -9 -f '[a]erocosim-" + victim + " --scenario " + dir + "/run/'").exit_code == 0) return;
      }
    });
    const CommandResult r = runCommand(aerocosim() + " run " + sc + " --out " + dir + "/run --netns --no-progress");
    killer.join();
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("the " + victim + " process"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("killed by signal"), std::string::npos) << r.output;
    EXPECT_EQ(runCommand("pgrep -f '[a]erocosim-.*" + dir + "/run/'").exit_code, 1) << "every process is gone";
    EXPECT_EQ(runCommand("test -s " + dir + "/run/log.lcm").exit_code, 0) << "what was logged is kept";
    EXPECT_EQ(readJson(dir + "/run/summary.json")["status"], "failed");
  }
}

// <stage>=CMD and law=CMD: the user's commands in those places, told the run by the environment.
// Our own executables, started that way, give the payloads of the run without them.
TEST_P(SplitController, ItsPartsReplacedByCommandsGiveTheSamePayloads) {
  const Split& p = GetParam();
  const std::string dir = freshDir("split-replaced-" + p.stage);
  const std::string sc = scenarioShortened(dir, p.scenario, "2");
  runAndSummarize(sc, dir + "/own", "--netns");
  const std::string bin = AEROCOSIM_BIN_DIR;
  // The environment says which part a command is in (AEROCOSIM_COMPONENT), the stage's rate and
  // its first tick.
  const std::string stage_cmd = "test \"$AEROCOSIM_COMPONENT\" = " + p.stage +
                                " && test \"$AEROCOSIM_STAGE_HZ\" = 500 && test \"$AEROCOSIM_STAGE_FIRST_TICK\" = " +
                                std::to_string(p.first_tick) + " && exec " + bin + "/aerocosim-" + p.stage;
  const auto replaced = runAndSummarize(sc, dir + "/replaced",
                                        "--netns --controller-cmd '" + p.stage + "=" + stage_cmd +
                                            "' --controller-cmd 'law=exec " + bin + "/aerocosim-controller'");
  EXPECT_TRUE(replaced["processes"].contains(p.stage + " (--controller-cmd)")) << replaced["processes"].dump();
  EXPECT_TRUE(replaced["processes"].contains("controller (--controller-cmd)")) << replaced["processes"].dump();
  EXPECT_EQ(replaced["controller_cmd"][p.stage], stage_cmd);
  const CommandResult d = runCommand(aerocosim() + " diff " + dir + "/own " + dir + "/replaced");
  EXPECT_EQ(d.exit_code, 0) << d.output;
}

INSTANTIATE_TEST_SUITE_P(PvtolAndOmni, SplitController, ::testing::Values(kPvtol, kOmni));

TEST(SplitControllerRate, AtAFifthOfTheRateTheLawCarriesTheReferenceForward) {
  const std::string dir = freshDir("split-slow");
  const auto s =
      runAndSummarize(scenarioPath("rc_tracking_split.yaml"), dir + "/run", "--inprocess --set rates.reference_hz=100");
  // Stamps every 10 ms, the law every 2 ms: ages 2, 4, ..., 10 ms; mean 6 ms.
  EXPECT_NEAR(s["reference_age"]["mean_s"].get<double>(), 0.006, 2e-4);
  EXPECT_NEAR(s["reference_age"]["max_s"].get<double>(), 0.010, 1e-9);
  EXPECT_LT(s["rms_error"]["p_m"].get<double>(), 0.03);
}

// The tracking is measured against the references the reference process sent: at 10 Hz in a 0.5 s
// run they are 100 ticks apart, as they should be, not stale.
TEST(SplitControllerRate, ASlowReferenceIsNotStale) {
  const std::string dir = freshDir("split-slow-short");
  const auto s = runAndSummarize(scenarioShortened(dir, "rc_tracking_split", "0.5"), dir + "/run",
                                 "--inprocess --set rates.reference_hz=10");
  EXPECT_FALSE(s.contains("failed_metrics")) << s.dump();
  EXPECT_EQ(s["reference_samples"].get<int64_t>(), 5);
}

// In real time the outer loop's first tick may come before the sensors' first samples: it then
// acts on the next tick it has them, not a whole period (1 s here) later, so the law commands from
// its first ticks on as in lockstep.
TEST(SplitControllerRate, InRealTimeASlowOuterLoopStartsWithTheFirstSamples) {
  const std::string dir = freshDir("split-rt-start");
  const std::string sc = scenarioShortened(dir, "omni_pjd2_cascade", "2");
  const auto s = runAndSummarize(sc, dir + "/run", "--netns --realtime --speed 2 --set rates.outer_hz=1");
  EXPECT_EQ(s["clock"], "realtime");
  // 1000 law ticks; real time may skip a few, a law waiting a period for its first command ~500.
  EXPECT_GE(s["messages_per_channel"]["ACTUATOR_CMD"].get<int64_t>(), 900) << s["messages_per_channel"].dump();
  EXPECT_GE(s["messages_per_channel"]["OMNI_TWIST_COMMAND"].get<int64_t>(), 2);
}

// What does not fit is refused before anything runs (exit 2, nothing written).
TEST(SplitControllerInput, APartTheRunDoesNotHaveIsRefused) {
  const std::string dir = freshDir("split-refused");
  const CommandResult outer = runCommand(aerocosim() + " run " + scenarioPath("rc_tracking_split.yaml") + " --out " +
                                         dir + "/a --controller-cmd 'outer=true' --no-progress");
  EXPECT_EQ(outer.exit_code, 2) << outer.output;
  EXPECT_NE(outer.output.find("splits its controller into reference and law"), std::string::npos) << outer.output;
  const CommandResult single = runCommand(aerocosim() + " run " + scenarioPath("rc_tracking.yaml") + " --out " + dir +
                                          "/b --controller-cmd 'reference=true' --no-progress");
  EXPECT_EQ(single.exit_code, 2) << single.output;
  EXPECT_NE(single.output.find("runs its controller in one process"), std::string::npos) << single.output;
  const CommandResult twice = runCommand(aerocosim() + " run " + scenarioPath("rc_tracking_split.yaml") + " --out " +
                                         dir + "/c --controller-cmd 'law=true' --controller-cmd true --no-progress");
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("the controller is replaced twice"), std::string::npos) << twice.output;
  const CommandResult component = runCommand(aerocosim() + " run " + scenarioPath("rc_tracking.yaml") + " --out " +
                                             dir + "/d --components plant,reference --run-id 5 --no-progress");
  EXPECT_EQ(component.exit_code, 2) << component.output;
  EXPECT_NE(component.output.find("the components of rc_tracking are plant, sensor, controller, logger"),
            std::string::npos)
      << component.output;
  for (const char* out : {"/a", "/b", "/c", "/d"})
    EXPECT_NE(runCommand("test -e " + dir + out).exit_code, 0) << out << ": nothing is written";
  // The stage's executable on a scenario without a stage says what the scenario is.
  const CommandResult alone = runCommand(std::string(AEROCOSIM_BIN_DIR) + "/aerocosim-reference --scenario " +
                                         scenarioPath("rc_tracking.yaml") + " --lcm-url memq://");
  EXPECT_EQ(alone.exit_code, 1) << alone.output;
  EXPECT_NE(alone.output.find("runs its controller in one process (controller.processes: single): it has no reference"),
            std::string::npos)
      << alone.output;
}

}  // namespace
}  // namespace aerocosim::testing
