// The omni MAV through the whole framework: the same launcher, lockstep, sensors, logger and
// analysis as the PVTOL; multi-process over udpm gives the in-process payloads.
#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

// A few seconds of the Sec. V scenario: the run completes, the energy balance closes (the
// thrusts', the servos' and the joints' work account for every joule), the analysis reports
// the omni metrics per phase, and the vehicle moves toward its set-point.
TEST(OmniRuns, ShortSecVRunIsAnalysedPerPhase) {
  const std::string dir = freshDir("omni-short");
  const std::string sc = scenarioWith(dir, "omni_pjd2.yaml", "duration_s: 130", "duration_s: 4");
  const auto s = runAndSummarize(sc, dir + "/run", "--inprocess");
  EXPECT_EQ(s["vehicle"], "omni_mav");
  EXPECT_EQ(s["case"], "PJD2");
  ASSERT_EQ(s["phases"].size(), 1u);
  const double start_error = std::sqrt(1.0 + 4.0 + 1.0);  // from (1, -1, -1) to (0, 1, 0)
  EXPECT_LT(s["final_position_error_m"].get<double>(), 0.9 * start_error);
  EXPECT_GT(s["thrust_ratio"].get<double>(), 0.5);
  EXPECT_LT(s["energy_balance_error"].get<double>(), 1e-6);
  for (const char* u : {"f2", "f3", "f4", "f5", "u_v1", "u_v2"}) EXPECT_TRUE(s["effort"].contains(u)) << u;
  EXPECT_EQ(s["lost_messages"].get<int>(), 0);
}

// The targets on the whole Sec. V scenarios (130 s, +5 % parameters, actuator noise):
// at the end of each phase position error < 1 cm and attitude error < 0.5 deg; over the last
// 5 s of the 60 deg phase PJD2's thrusts within 0.1 % of m_tot g and its propellers vertical
// within 0.1 deg (mean axes), PJD1's thrust excess what the equilibrium solver predicts at the
// attitude reached (within a tenth of the excess).
void expectSecVTargets(const std::string& design) {
  const std::string dir = freshDir("omni-secv-" + design);
  const auto s = runAndSummarize(scenarioPath("omni_" + design + ".yaml"), dir + "/run", "--inprocess");
  ASSERT_EQ(s["phases"].size(), 2u);
  for (const auto& ph : s["phases"]) {
    EXPECT_LT(ph["position_error_m"].get<double>(), 0.01) << ph.dump();
    EXPECT_LT(ph["attitude_error_rad"].get<double>(), 0.5 * M_PI / 180) << ph.dump();
  }
  const auto& tilted = s["phases"][1];
  const double ratio = tilted["thrust_ratio"].get<double>();
  if (design == "pjd2") {
    EXPECT_NEAR(ratio, 1.0, 1e-3) << tilted.dump();
    EXPECT_LT(tilted["steady_propeller_tilt_rad"].get<double>(), 0.1 * M_PI / 180) << tilted.dump();
  } else {
    const double predicted = tilted["equilibrium_thrust_ratio"].get<double>();
    EXPECT_GT(predicted, 1.01);
    EXPECT_NEAR(ratio - 1.0, predicted - 1.0, 0.1 * (predicted - 1.0)) << tilted.dump();
  }
}

TEST(OmniRuns, SecVScenarioPjd1MeetsItsTargets) { expectSecVTargets("pjd1"); }
TEST(OmniRuns, SecVScenarioPjd2MeetsItsTargets) { expectSecVTargets("pjd2"); }

// The paper's own controller (K_I = 60, no disturbance observer) loses the +5 % vehicle: the
// verdict says when, and exit 3. With the thrust limits lifted the state runs away before the
// error passes its limit (the attitude error starts near 90 deg); the plant's runaway is the
// loss then, not a "tracked" vehicle in a failed run.
TEST(OmniRuns, ThePapersControllerLosesTheVehicleAndTheVerdictSaysWhen) {
  const std::string dir = freshDir("omni-paper");
  const CommandResult paper = runCommand(aerocosim() + " run omni_pjd2_paper --inprocess --no-progress --set " +
                                         "duration_s=10 --out " + dir + "/paper");
  EXPECT_EQ(paper.exit_code, 3) << paper.output;
  const auto lost = readJson(dir + "/paper/summary.json");
  EXPECT_EQ(lost["status"], "lost");
  EXPECT_EQ(lost["verdict"]["status"], "lost");
  EXPECT_GT(lost["verdict"]["time_s"].get<double>(), 3.0);
  EXPECT_LT(lost["verdict"]["time_s"].get<double>(), 7.0);

  const CommandResult wide =
      runCommand(aerocosim() + " run omni_pjd2 --inprocess --no-progress --set vehicle.controller.ki=60 --set " +
                 "vehicle.limits.thrust_max_n=1000 --set vehicle.limits.thrust_min_n=-1000 --set " +
                 "vehicle.limits.servo_rate_max_radps=100000 --set duration_s=12 --out " + dir + "/wide");
  EXPECT_EQ(wide.exit_code, 1) << wide.output;
  const auto ran_away = readJson(dir + "/wide/summary.json");
  EXPECT_EQ(ran_away["status"], "failed");
  ASSERT_EQ(ran_away["verdict"]["status"], "lost") << ran_away.dump();
  EXPECT_NE(ran_away["verdict"]["quantity"].get<std::string>().find("ran away"), std::string::npos);
  EXPECT_NE(ran_away["reason"].get<std::string>().find("the vehicle was lost at t = "), std::string::npos);
}

// Fig. 4: from q_t = -30 deg with the base held at the identity, the pendula come back to the
// vertical (the zero dynamics are stable).
TEST(OmniRuns, ZeroDynamicsConverge) {
  const std::string dir = freshDir("omni-zero-dynamics");
  const auto s = runAndSummarize(scenarioPath("omni_zero_dynamics.yaml"), dir + "/run", "--inprocess");
  EXPECT_LT(s["final_position_error_m"].get<double>(), 0.05) << s.dump();
  EXPECT_LT(s["final_attitude_error_rad"].get<double>(), 1.0 * M_PI / 180) << s.dump();
  EXPECT_LT(s["steady_propeller_tilt_rad"].get<double>(), 0.5 * M_PI / 180) << s.dump();
}

TEST(OmniRuns, MultiProcessOverUdpmMatchesInProcess) {
  const std::string dir = freshDir("omni-udpm");
  const std::string sc = scenarioWith(dir, "omni_pjd1.yaml", "duration_s: 130", "duration_s: 1");
  runMultiProcessAndInProcessAlike(sc, dir);
}

// The tools that read many runs work for the omni MAV too: a sweep tabulates its headline
// metrics, compare puts the designs side by side.
TEST(OmniRuns, SweepAndCompareTabulateOmniRuns) {
  const std::string dir = freshDir("omni-sweep");
  const std::string sc = scenarioWith(dir, "omni_pjd1.yaml", "duration_s: 130", "duration_s: 1");
  const CommandResult r = runCommand(aerocosim() + " sweep " + sc + " --vary vehicle.design=PJD1,PJD2 --out " + dir +
                                     "/grid --jobs 2 --unstable-error 10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = readJson(dir + "/grid/sweep.json");
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["summary"]["case"], "PJD2");
  EXPECT_EQ(j[0]["status"], "stable") << j[0].dump();
  EXPECT_TRUE(j[0]["summary"].contains("final_attitude_error_rad"));
  EXPECT_NE(runCommand("head -1 " + dir + "/grid/sweep.csv").output.find("final_position_error[m]"), std::string::npos);
  runAndSummarize(sc, dir + "/a", "--inprocess");
  const CommandResult c = runCommand(aerocosim() + " compare " + dir + "/a " + dir + "/a");
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_NE(c.output.find("thrust excess"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("saturated [s]: f2 "), std::string::npos) << c.output;
  EXPECT_NE(c.output.find(" u_v2 "), std::string::npos) << c.output;
}

TEST(OmniRuns, BadOmniScenarioNamesTheKey) {
  const std::string dir = freshDir("omni-bad");
  const std::string sc = dir + "/bad.yaml";
  writeText(sc, "vehicle:\n  type: omni_mav\n  design: PJD3\n");
  CommandResult r = runCommand(aerocosim() + " run " + sc + " --inprocess --out " + dir + "/run");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("vehicle.design: 'PJD3' is not allowed; use one of: PJD1, PJD2"), std::string::npos)
      << r.output;
  writeText(sc, "vehicle:\n  type: omni_mav\n  phases:\n    - {t0_s: 1, p: [0, 0, 0]}\n");
  r = runCommand(aerocosim() + " run " + sc + " --inprocess --out " + dir + "/run2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("vehicle.phases[0].t0_s: the first phase must start at 0"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace aerocosim::testing
