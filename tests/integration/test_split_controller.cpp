// A controller split over two processes (controller.processes: split): the PVTOL's reference
// process feeding its DFL law. At the law's own rate it tracks as the single process does; its
// payloads are the same in one process and over udpm; each of its processes, killed mid-run, is
// named and stops the run; each can be replaced by a command of the user's.
#include <thread>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

TEST(SplitController, AtTheLawsRateTracksAsTheSingleProcessDoes) {
  const std::string dir = freshDir("split-equal-rate");
  const auto single = runAndSummarize(scenarioPath("rc_tracking.yaml"), dir + "/single", "--inprocess");
  const auto split = runAndSummarize(scenarioPath("rc_tracking_split.yaml"), dir + "/split", "--inprocess");
  const double rms_single = single["rms_error"]["p_m"].get<double>();
  const double rms_split = split["rms_error"]["p_m"].get<double>();
  EXPECT_LT(std::abs(rms_split - rms_single), 0.2 * rms_single) << rms_single << " vs " << rms_split;
  EXPECT_NEAR(split["reference_samples"].get<double>(), single["reference_samples"].get<double>(), 5);
  // The law acts at tick k on the reference of tick k - 2 (the barrier covers what came before).
  ASSERT_TRUE(split.contains("reference_age")) << split.dump();
  EXPECT_EQ(split["reference_age"]["channel"], "REFERENCE");
  EXPECT_NEAR(split["reference_age"]["mean_s"].get<double>(), 0.002, 1e-9);
  EXPECT_NEAR(split["reference_age"]["max_s"].get<double>(), 0.002, 1e-9);
  EXPECT_NEAR(split["reference_age"]["carried_max_s"].get<double>(), 0.002 + 0.001 + 0.001, 1e-9);
  EXPECT_FALSE(single.contains("reference_age"));
}

TEST(SplitController, AtAFifthOfTheRateTheLawCarriesTheReferenceForward) {
  const std::string dir = freshDir("split-slow");
  const auto s =
      runAndSummarize(scenarioPath("rc_tracking_split.yaml"), dir + "/run", "--inprocess --set rates.reference_hz=100");
  // Stamps every 10 ms, the law every 2 ms: ages 2, 4, ..., 10 ms; mean 6 ms.
  EXPECT_NEAR(s["reference_age"]["mean_s"].get<double>(), 0.006, 2e-4);
  EXPECT_NEAR(s["reference_age"]["max_s"].get<double>(), 0.010, 1e-9);
  EXPECT_LT(s["rms_error"]["p_m"].get<double>(), 0.03);
}

TEST(SplitController, MultiProcessGivesTheInProcessPayloads) {
  const std::string dir = freshDir("split-udpm");
  const std::string sc = scenarioWith(dir, "rc_tracking_split.yaml", "duration_s: 10", "duration_s: 3");
  const auto multi = runMultiProcessAndInProcessAlike(sc, dir);
  for (const char* process : {"plant", "sensor", "reference", "controller", "logger"}) {  // five, each with its CPU
    ASSERT_TRUE(multi["processes"].contains(process)) << multi["processes"].dump();
    const auto& p = multi["processes"][process];
    EXPECT_GT(p["cpu_user_s"].get<double>() + p["cpu_system_s"].get<double>(), 0.0) << process;
  }
}

class SplitControllerKill : public ::testing::TestWithParam<std::string> {};

// Kill -9 one of the split controller's processes once the log has grown: the launcher names it,
// stops the others and keeps what was logged.
TEST_P(SplitControllerKill, StopsTheRunAndIsNamed) {
  const std::string victim = GetParam();
  const std::string dir = freshDir("split-kill-" + victim);
  const std::string sc = scenarioWith(dir, "rc_tracking_split.yaml", "duration_s: 10", "duration_s: 60");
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
  EXPECT_EQ(runCommand("pgrep -f '[a]erocosim-.*" + dir + "/run/'").exit_code, 1) << "every process of the run is gone";
  EXPECT_EQ(runCommand("test -s " + dir + "/run/log.lcm").exit_code, 0) << "what was logged is kept";
  EXPECT_EQ(readJson(dir + "/run/summary.json")["status"], "failed");
}

INSTANTIATE_TEST_SUITE_P(EachOfItsProcesses, SplitControllerKill, ::testing::Values("reference", "controller"));

// reference=CMD and law=CMD: the user's commands in those places, told the run by the
// environment. Our own executables, started that way, give the payloads of the run without them.
TEST(SplitController, ItsPartsReplacedByCommandsGiveTheSamePayloads) {
  const std::string dir = freshDir("split-replaced");
  const std::string sc = scenarioWith(dir, "rc_tracking_split.yaml", "duration_s: 10", "duration_s: 2");
  runAndSummarize(sc, dir + "/own", "--netns");
  const std::string bin = AEROCOSIM_BIN_DIR;
  // The environment says which part a command is in (AEROCOSIM_COMPONENT) and the stage's rate.
  const std::string reference_cmd =
      "test \"$AEROCOSIM_COMPONENT\" = reference && test \"$AEROCOSIM_STAGE_HZ\" = 500 && exec " + bin +
      "/aerocosim-reference";
  const auto replaced = runAndSummarize(sc, dir + "/replaced",
                                        "--netns --controller-cmd 'reference=" + reference_cmd +
                                            "' --controller-cmd 'law=exec " + bin + "/aerocosim-controller'");
  EXPECT_TRUE(replaced["processes"].contains("reference (--controller-cmd)")) << replaced["processes"].dump();
  EXPECT_TRUE(replaced["processes"].contains("controller (--controller-cmd)")) << replaced["processes"].dump();
  EXPECT_EQ(replaced["controller_cmd"]["reference"], reference_cmd);
  const CommandResult d = runCommand(aerocosim() + " diff " + dir + "/own " + dir + "/replaced");
  EXPECT_EQ(d.exit_code, 0) << d.output;
}

// What does not fit is refused before anything runs (exit 2, nothing written).
TEST(SplitController, APartTheRunDoesNotHaveIsRefused) {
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
