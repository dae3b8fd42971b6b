// Aerial throwing through the whole framework (Secs. VII, VIII-D of the PVTOL paper): `plan throw` writes
// a reproducible plan; the rc_throw / ec_throw scenarios fly their committed plans under Table IV
// conditions, release at t_L on the tick, land near the planned distance, and the elastic arm
// throws farther than the rigid one, in plan and in simulation.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "aerocosim/event_t.hpp"

#include "integration/plant_events.h"
#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

nlohmann::json analyzeJson(const std::string& dir) {
  const CommandResult r = runCommand(aerocosim() + " analyze " + dir + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output.substr(r.output.find('{')));
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Throw, BothDesignsLandNearTheirPlansAndTheElasticArmThrowsFarther) {
  const std::string dir = freshDir("throw");
  runMultiProcessAndInProcessAlike(scenarioPath("rc_throw.yaml"), dir + "/rc");
  runAndSummarize(scenarioPath("ec_throw.yaml"), dir + "/ec", "--inprocess");
  runAndSummarize(scenarioPath("ec30_throw.yaml"), dir + "/ec30", "--inprocess");
  double simulated[3], planned[3];
  int k = 0;
  for (const std::string& run : {dir + "/rc/in", dir + "/ec", dir + "/ec30"}) {
    const auto events = plantEvents(run);
    ASSERT_EQ(events.size(), 2u) << run;
    EXPECT_EQ(events[0].kind, "release");
    EXPECT_EQ(events[0].header.tick, 1000);  // t_L = 1 s at 1 kHz
    EXPECT_EQ(events[1].kind, "landing");
    const auto m = analyzeJson(run);
    ASSERT_TRUE(m["throw"]["landed"].get<bool>()) << m.dump();
    simulated[k] = m["throw_distance_m"].get<double>();
    planned[k] = m["throw"]["planned_distance_past_ee_m"].get<double>();
    EXPECT_NEAR(simulated[k] / planned[k], 1.0, 0.1) << run;             // the flight follows the plan within 10 %
    EXPECT_LT(m["energy_balance_error"].get<double>(), 1e-9) << run;     // the object's energy is internal work
    EXPECT_EQ(m["headline"].back()["name"], "throw_distance_m") << run;  // so sweeps and reports tabulate it
    ++k;
  }
  // Both springs throw farther than the rigid arm, the soft one (k_e 8) farthest.
  EXPECT_GT(planned[1], planned[2]);
  EXPECT_GT(planned[2], planned[0]);
  EXPECT_GT(simulated[1], simulated[2]);
  EXPECT_GT(simulated[2], simulated[0]);
}

TEST(Throw, PlanThrowWritesTheSamePlanTwiceAndRefusesBadOptions) {
  const std::string dir = freshDir("plan-throw");
  const std::string small = " --case RC --hold-altitude --segment 0.2 --grid 0.02 --quiet --out ";
  const CommandResult a = runCommand(aerocosim() + " plan throw" + small + dir + "/a");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CommandResult b = runCommand(aerocosim() + " plan throw" + small + dir + "/b");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const char* f : {"trajectory.json", "trajectory.csv"})
    EXPECT_EQ(fileText(dir + "/a/" + f), fileText(dir + "/b/" + f)) << f;
  const auto plan = readJson(dir + "/a/plan.json");
  for (const char* key : {"status", "iterations", "solve_time_s", "max_violation", "distance_m", "distance_past_ee_m"})
    EXPECT_TRUE(plan.contains(key)) << key;
  EXPECT_EQ(plan["status"], "solve_succeeded");
  EXPECT_LT(plan["max_violation"].get<double>(), 1e-6);
  EXPECT_GT(plan["distance_past_ee_m"].get<double>(), 0.5);
  const CommandResult bad_case = runCommand(aerocosim() + " plan throw --case RG --out " + dir + "/c");
  EXPECT_EQ(bad_case.exit_code, 2) << bad_case.output;
  EXPECT_NE(bad_case.output.find("RC or EC"), std::string::npos) << bad_case.output;
  const CommandResult bad_end = runCommand(aerocosim() + " plan throw --case EC --tL 1 --end 1.1 --out " + dir + "/d");
  EXPECT_EQ(bad_end.exit_code, 2) << bad_end.output;
  const CommandResult no_plan = runCommand(aerocosim() + " run " + scenarioPath("rc_throw.yaml") +
                                           " --inprocess --out " + dir + "/run --set vehicle.throw.plan=nowhere.json");
  EXPECT_EQ(no_plan.exit_code, 2) << no_plan.output;
  EXPECT_NE(no_plan.output.find("throw.plan"), std::string::npos) << no_plan.output;
  const CommandResult other_spring = runCommand(aerocosim() + " run " + scenarioPath("ec_throw.yaml") +
                                                " --inprocess --out " + dir + "/run30 --set vehicle.params.ke=30");
  EXPECT_EQ(other_spring.exit_code, 2) << other_spring.output;
  EXPECT_NE(other_spring.output.find("planned for EC with k_e 8 Nm/rad, but the vehicle is EC with k_e 30"),
            std::string::npos)
      << other_spring.output;
}

// A run directory stands alone: its resolved scenario carries the plan, so the run is analysed
// (and re-run) after the plan file is gone.
TEST(Throw, ARunDirectoryCarriesItsPlan) {
  const std::string dir = freshDir("throw-carried");
  ASSERT_EQ(runCommand("mkdir -p " + dir + "/s/plans && cp " + scenarioPath("rc_throw.yaml") + " " + dir +
                       "/s/ && cp " + scenarioPath("plans/rc_throw.json") + " " + dir + "/s/plans/")
                .exit_code,
            0);
  const CommandResult r =
      runCommand(aerocosim() + " run " + dir + "/s/rc_throw.yaml --inprocess --set duration_s=2 --out " + dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(runCommand("rm -r " + dir + "/s").exit_code, 0);
  EXPECT_EQ(fileText(dir + "/run/scenario.yaml").find("rc_throw.json"), std::string::npos) << "no path to the plan";
  const auto m = analyzeJson(dir + "/run");
  ASSERT_TRUE(m["throw"]["landed"].get<bool>()) << m.dump();
  EXPECT_GT(m["throw_distance_m"].get<double>(), 1.0);
}

// Table VI from the tools: the tracking, swing, grasp and throw runs of both designs give the
// paper's four verdicts, each with the figure behind it; a missing design is said, not guessed.
TEST(Throw, CompareTableViGivesThePapersVerdictsFromTheRuns) {
  const std::string dir = freshDir("table-vi");
  std::string runs;
  for (const char* s :
       {"rc_tracking", "ec_tracking", "rc_swing", "ec_swing", "rc_grasp", "ec_grasp_soft", "rc_throw", "ec_throw"}) {
    runAndSummarize(scenarioPath(std::string(s) + ".yaml"), dir + "/" + s, "--inprocess");
    runs += " " + dir + "/" + s;
  }
  const CommandResult r = runCommand(aerocosim() + " compare --table table-vi --json" + runs);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto table = nlohmann::json::parse(r.output.substr(r.output.find('[')));
  ASSERT_EQ(table.size(), 4u);
  for (const auto& row : table) {
    ASSERT_TRUE(row["rigid"]["value"].is_number()) << row.dump();
    ASSERT_TRUE(row["elastic"]["value"].is_number()) << row.dump();
    EXPECT_TRUE(row["agrees_with_paper"].get<bool>()) << row.dump();
  }
  const CommandResult text =
      runCommand(aerocosim() + " compare --table table-vi " + dir + "/rc_tracking " + dir + "/rc_throw");
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("needs an elastic tracking run"), std::string::npos) << text.output;
}

}  // namespace
}  // namespace aerocosim::testing
