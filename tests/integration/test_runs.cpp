// End-to-end runs through the real command line: tracking quality, determinism, the
// multi-process lockstep over udpm in a private network namespace, failures.
#include <cmath>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Ideal conditions: the linearization is exact, only sampling remains. Every case with its
// own controller on its own nominal plant.
class NominalRun : public ::testing::TestWithParam<std::string> {};

TEST_P(NominalRun, TracksWithinAMillimetreAndTwentiethOfADegree) {
  const std::string dir = freshDir("nominal-" + GetParam());
  const auto s = runAndSummarize(scenarioPath(GetParam() + "_nominal.yaml"), dir + "/run", "--inprocess");
  const bool com = s["output_point"] == "p_c";
  EXPECT_EQ(com, GetParam() == "rg" || GetParam() == "eg");
  EXPECT_LT(s["max_error"][com ? "x_c" : "x_m"].get<double>(), 1e-3);
  EXPECT_LT(s["max_error"][com ? "z_c" : "z_m"].get<double>(), 1e-3);
  EXPECT_LT(s["max_error"]["theta12"].get<double>(), 0.05 * kDeg);
  EXPECT_GT(s["reference_samples"].get<int>(), 4000);
  EXPECT_EQ(s["lost_messages"].get<int>(), 0);
  EXPECT_NEAR(s["duration_s"].get<double>(), 10.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(AllCases, NominalRun, ::testing::Values("rc", "rg", "ec", "eg"));

// Table III/IV conditions: every case tracks stably (RMS within 3 cm and 2 degrees).
class NoisyRun : public ::testing::TestWithParam<std::string> {};

TEST_P(NoisyRun, TracksStably) {
  const std::string dir = freshDir("noisy-" + GetParam());
  const auto s = runAndSummarize(scenarioPath(GetParam() + "_tracking.yaml"), dir + "/run", "--inprocess");
  const std::string point = s["output_point"].get<std::string>();
  EXPECT_LT(s["rms_error"][point].get<double>(), 0.03);
  EXPECT_LT(s["max_error"][point].get<double>(), 0.10);
  EXPECT_LT(s["rms_error"]["theta12"].get<double>(), 2.0 * kDeg);
}

INSTANTIATE_TEST_SUITE_P(AllCases, NoisyRun, ::testing::Values("rc", "rg", "ec", "ec30", "eg"));

// Table III/IV conditions, 30 Hz / 500 Hz noisy sensors (Sec. VIII-B).
TEST(Runs, NoisyRcRunTracksWithinTwoCentimetresAndTwoDegrees) {
  const std::string dir = freshDir("noisy");
  const auto s = runAndSummarize(scenarioPath("rc_tracking.yaml"), dir + "/run", "--inprocess");
  EXPECT_LT(s["rms_error"]["p_m"].get<double>(), 0.02);
  EXPECT_LT(s["rms_error"]["theta12"].get<double>(), 2.0 * kDeg);
  EXPECT_GT(s["effort"]["u_t"].get<double>(), 0.0);
  for (const char* k :
       {"rms_error", "max_error", "effort", "saturation_s", "lost_messages", "real_time_factor", "duration_s"})
    EXPECT_TRUE(s.contains(k)) << k;
}

// Energy bookkeeping: the work of the inputs, integrated with the state, equals the change
// of the plant's energy (kinetic + gravity + spring): what is left is integration error.
TEST(Runs, EnergyBalanceCloses) {
  for (const char* name : {"rc_tracking.yaml", "ec_tracking.yaml"}) {
    const std::string dir = freshDir(std::string("energy-") + name);
    const auto s = runAndSummarize(scenarioPath(name), dir + "/run", "--inprocess");
    EXPECT_LT(s["energy_balance_error"].get<double>(), 1e-8) << name;
    const double work =
        s["work"]["u_t"].get<double>() + s["work"]["u_r"].get<double>() + s["work"]["tau"].get<double>();
    EXPECT_NEAR(work, s["energy_change"].get<double>(), 1e-8) << name;
  }
}

// Table VI, third column: on the same swing and actuator limits, the elastic link outruns
// its motor within the limits, while the rigid arm saturates (its motor's reaction on the
// PVTOL exceeds the PVTOL torque limit) and loses the vehicle's track.
TEST(Runs, ElasticJointAmplifiesTheLinkVelocity) {
  const std::string dir = freshDir("swing");
  const auto ec = runAndSummarize(scenarioPath("ec_swing.yaml"), dir + "/ec", "--inprocess");
  const auto rc = runAndSummarize(scenarioPath("rc_swing.yaml"), dir + "/rc", "--inprocess");
  EXPECT_GT(ec["link_velocity_amplification"].get<double>(), 2.5);
  EXPECT_NEAR(rc["link_velocity_amplification"].get<double>(), 1.0, 1e-12);
  for (const char* u : {"u_t", "u_r", "tau"}) EXPECT_EQ(ec["saturation_s"][u].get<double>(), 0.0) << u;
  EXPECT_LT(ec["rms_error"]["p_m"].get<double>(), 1e-3);
  EXPECT_GT(rc["saturation_s"]["u_r"].get<double>(), 1.0);
  EXPECT_GT(rc["rms_error"]["p_m"].get<double>(), 0.01);
  EXPECT_GT(rc["effort"]["tau"].get<double>(), 2.0 * ec["effort"]["tau"].get<double>());
  const CommandResult table = runCommand(aerocosim() + " compare " + dir + "/rc " + dir + "/ec");
  EXPECT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("link/mot"), std::string::npos) << table.output;
}

// Pacing slows the wall clock only: never faster than asked, the same payloads.
TEST(Runs, PacedRunKeepsThePayloads) {
  const std::string dir = freshDir("pace");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 0.5");
  const auto paced = runAndSummarize(sc, dir + "/paced", "--inprocess --pace 4");
  runAndSummarize(sc, dir + "/free", "--inprocess");
  EXPECT_LE(paced["real_time_factor"].get<double>(), 4.0 * 1.01);
  const CommandResult d = runCommand(aerocosim() + " diff " + dir + "/paced " + dir + "/free");
  EXPECT_EQ(d.exit_code, 0) << d.output;
}

TEST(Runs, SameSeedGivesIdenticalPayloadsAndAnotherSeedDoesNot) {
  const std::string dir = freshDir("determinism");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 2");
  runAndSummarize(sc, dir + "/a", "--inprocess");
  runAndSummarize(sc, dir + "/b", "--inprocess");
  runAndSummarize(sc, dir + "/c", "--inprocess --seed 8");
  const CommandResult same = runCommand(aerocosim() + " diff " + dir + "/a " + dir + "/b");
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("identical"), std::string::npos);
  const CommandResult other = runCommand(aerocosim() + " diff " + dir + "/a " + dir + "/c");
  EXPECT_EQ(other.exit_code, 1) << other.output;
}

// The real processes over udpm:// in a private network namespace: same payloads as memq.
TEST(Runs, MultiProcessOverUdpmMatchesInProcess) {
  const std::string dir = freshDir("udpm");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 3");
  const auto multi = runMultiProcessAndInProcessAlike(sc, dir);
  EXPECT_LT(multi["rms_error"]["p_m"].get<double>(), 0.02);
  EXPECT_GT(multi["real_time_factor"].get<double>(), 0.0);
  // What each process cost, from the kernel: every one of them worked, and slept or yielded.
  for (const char* process : {"plant", "sensor", "controller", "logger"}) {
    ASSERT_TRUE(multi["processes"].contains(process)) << multi["processes"].dump();
    const auto& p = multi["processes"][process];
    EXPECT_GT(p["cpu_user_s"].get<double>() + p["cpu_system_s"].get<double>(), 0.0) << process;
    EXPECT_GT(p["wakeups"].get<int64_t>() + p["preemptions"].get<int64_t>(), 0) << process;
    EXPECT_GT(p["peak_rss_mb"].get<double>(), 1.0) << process;
  }
}

// The plant integrates a barrier's step while the participants work (docs/lockstep.md): the
// payloads are those of the plant that waits for their answers first, in a run whose steps
// publish events (the throw's release and landing) and in one where the plant's step fails
// (the omni paper's controller diverges: the failure is raised at the same protocol point).
TEST(Runs, ThePlantsOverlappedStepKeepsThePayloads) {
  const std::string dir = freshDir("overlap");
  struct Case {
    const char* name;
    const char* flags;
    int exit_code;
  };
  for (const Case& c : {Case{"rc_throw", "--set duration_s=2", 0}, Case{"omni_pjd2", "--set duration_s=3", 0},
                        Case{"omni_pjd1_paper", "", 1}}) {
    const std::string run = dir + "/" + c.name;
    for (const char* overlap : {"0", "1"}) {
      const CommandResult r =
          runCommand("AEROCOSIM_PLANT_OVERLAP=" + std::string(overlap) + " " + aerocosim() + " run " + c.name +
                     " --netns --no-progress " + c.flags + " --out " + run + "-" + overlap);
      EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
    }
    const CommandResult d = runCommand(aerocosim() + " diff " + run + "-0 " + run + "-1");
    EXPECT_EQ(d.exit_code, 0) << c.name << ": " << d.output;
  }
  const CommandResult bad = runCommand("AEROCOSIM_PLANT_OVERLAP=yes " + aerocosim() +
                                       " run rc_tracking --inprocess --no-progress --out " + dir + "/bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("AEROCOSIM_PLANT_OVERLAP='yes'"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));
}

// One datagram in 50 never leaves its publisher, and every receiver loses one in 37 more:
// the protocol repairs every loss, so the log is still identical to the in-process run.
TEST(Runs, LostDatagramsAreRepaired) {
  const std::string dir = freshDir("lossy");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10",
                                      "duration_s: 1\nlockstep:\n  drop_one_in: 50\n  receive_drop_one_in: 37");
  const auto multi = runMultiProcessAndInProcessAlike(sc, dir);
  EXPECT_EQ(multi["lost_messages"].get<int>(), 0);
}

TEST(Runs, BadScenarioFailsNamingTheKeyAndWritesNothing) {
  const std::string dir = freshDir("bad");
  const std::string sc = dir + "/bad.yaml";
  writeText(sc, "vehicle:\n  type: pvtol_arm\n  case: RC\n  noise:\n    enabled: yes\n    position_3sigma_m: -0.01\n");
  const CommandResult r = runCommand(aerocosim() + " run " + sc + " --out " + dir + "/run --inprocess");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(sc), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vehicle.noise.position_3sigma_m"), std::string::npos) << r.output;
  EXPECT_NE(runCommand("test -e " + dir + "/run").exit_code, 0) << "no run directory for a rejected scenario";
}

TEST(Runs, ExistingRunDirectoryIsNeverOverwritten) {
  const std::string dir = freshDir("existing");
  runCommand("mkdir -p " + dir + "/run && echo keep > " + dir + "/run/notes.txt");
  const CommandResult r =
      runCommand(aerocosim() + " run " + scenarioPath("rc_nominal.yaml") + " --out " + dir + "/run --inprocess");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("already holds files"), std::string::npos) << r.output;
  EXPECT_EQ(runCommand("cat " + dir + "/run/notes.txt").output, "keep\n");
}

// A process that dies stops the run: the launcher says which one and exits non-zero.
TEST(Runs, ACrashedProcessStopsTheRunAndIsNamed) {
  const std::string dir = freshDir("crash");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 60");
  std::thread killer([&] {
    // Once the log has grown, kill the sensor (its command line holds the unique run
    // directory; the [a] keeps pkill from matching its own shell).
    for (int i = 0; i < 400; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (runCommand("test $(stat -c %s " + dir + "/run/log.lcm 2>/dev/null || echo 0) -gt 200000").exit_code != 0)
        continue;
      if (runCommand("pkill -9 -f '[a]erocosim-sensor --scenario " + dir + "/run/'").exit_code == 0) return;
    }
  });
  const CommandResult r = runCommand(aerocosim() + " run " + sc + " --out " + dir + "/run --netns --no-progress");
  killer.join();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the sensor process"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("killed by signal"), std::string::npos) << r.output;
  EXPECT_EQ(runCommand("pgrep -f '[a]erocosim-.*" + dir + "/run/'").exit_code, 1) << "every process of the run is gone";
  EXPECT_EQ(runCommand("test -s " + dir + "/run/log.lcm").exit_code, 0) << "what was logged is kept";
}

TEST(Runs, AnalyzeReportsTheSummaryKeys) {
  const std::string dir = freshDir("analyze");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 1");
  runAndSummarize(sc, dir + "/run", "--inprocess");
  const CommandResult r = runCommand(aerocosim() + " analyze " + dir + "/run --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_TRUE(j["rms_error"].contains("theta12"));
  EXPECT_NEAR(j["duration_s"].get<double>(), 1.0, 1e-9);
  // The time series as CSV: a header and one row per plant tick (1 s at 1 kHz: 1001 rows).
  const CommandResult csv = runCommand(aerocosim() + " export " + dir + "/run --out " + dir + "/run.csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_EQ(runCommand("wc -l < " + dir + "/run.csv").output, "1002\n");
  EXPECT_EQ(runCommand("head -1 " + dir + "/run.csv | cut -d, -f1-4").output, "t[s],tick[-],x_m[m],z_m[m]\n");
  EXPECT_EQ(runCommand(aerocosim() + " export " + dir + "/run --out " + dir + "/run.csv").exit_code, 2)
      << "an existing file is not overwritten";
  const CommandResult missing = runCommand(aerocosim() + " analyze " + dir + "/nothing");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("no log here"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace aerocosim::testing
