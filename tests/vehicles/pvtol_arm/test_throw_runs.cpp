// Aerial throwing through the whole framework (Secs. VII, VIII-D of the PVTOL paper): `plan throw` writes
// a reproducible plan; the rc_throw / ec_throw scenarios fly their committed plans under Table IV
// conditions, release at t_L on the tick, land near the planned distance, and the elastic arm
// throws farther than the rigid one, in plan and in simulation.
#include <filesystem>
#include <map>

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
  // The paper's problem: it ends at t_L, so there is no trajectory to fly, only its table; a
  // point object (mass 0) is allowed, and --end does not matter.
  const CommandResult papers =
      runCommand(aerocosim() + " plan throw --horizon release --object-mass 0 --end 1.1" + small + dir + "/papers");
  ASSERT_EQ(papers.exit_code, 0) << papers.output;
  EXPECT_NE(papers.output.find("ends at the release"), std::string::npos) << papers.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/papers/trajectory.json"));
  const auto papers_plan = readJson(dir + "/papers/plan.json");
  EXPECT_EQ(papers_plan["problem"]["horizon"], "release");
  EXPECT_EQ(papers_plan["problem"]["object_mass_kg"], 0.0);
  EXPECT_EQ(plan["problem"]["horizon"], "rest");
  // A plan started from a neighbour's says so, to be re-made from the same start.
  EXPECT_TRUE(plan["problem"]["warm_start"].is_null()) << "from rest";
  const CommandResult warm =
      runCommand(aerocosim() + " plan throw --warm-start " + dir + "/a/trajectory.json" + small + dir + "/w");
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_EQ(readJson(dir + "/w/plan.json")["problem"]["warm_start"], dir + "/a/trajectory.json");
  const std::string table = fileText(dir + "/papers/trajectory.csv");
  EXPECT_EQ(table.substr(table.rfind('\n', table.size() - 2) + 1, 4), "1,0,") << "the last row is t_L, released";
  const CommandResult bad_horizon =
      runCommand(aerocosim() + " plan throw --case RC --horizon somewhere --out " + dir + "/h");
  EXPECT_EQ(bad_horizon.exit_code, 2) << bad_horizon.output;
  EXPECT_NE(bad_horizon.output.find("horizon"), std::string::npos) << bad_horizon.output;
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

// Table VI from the tools, on the paper's criteria: tracking and grasping by error and by effort,
// the swing by the link rate reached with no input saturated (a sweep of the swing's amplitude),
// the throw by its distance. Each row's verdict is the comparison of its two figures, so every row
// can come out either way; a missing design is said, not guessed.
TEST(Throw, CompareTableViJudgesEachCriterionFromTheRuns) {
  const std::string dir = freshDir("table-vi");
  std::string runs;
  auto run = [&](const std::string& scenario, const std::string& name, const std::string& options) {
    runAndSummarize(scenarioPath(scenario + ".yaml"), dir + "/" + name, "--inprocess " + options);
    runs += " " + dir + "/" + name;
  };
  for (const char* s : {"rc_tracking", "ec_tracking", "rc_grasp", "ec_grasp_soft", "rc_throw", "ec_throw"})
    run(s, s, "");
  for (const char* amplitude : {"0.01", "0.03"})
    for (const char* s : {"rc_swing", "ec_swing"})
      run(s, std::string(s) + "-" + amplitude, std::string("--set vehicle.trajectory.sines[0].amplitude=") + amplitude);
  const CommandResult r = runCommand(aerocosim() + " compare --table table-vi --json" + runs);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto table = nlohmann::json::parse(r.output.substr(r.output.find('[')));
  ASSERT_EQ(table.size(), 8u);
  std::map<std::string, int> rows_per_task;
  for (const auto& row : table) {
    ++rows_per_task[row["task"].get<std::string>()];
    ASSERT_TRUE(row["rigid"]["value"].is_number()) << row.dump();
    ASSERT_TRUE(row["elastic"]["value"].is_number()) << row.dump();
    const double rigid = row["rigid"]["value"], elastic = row["elastic"]["value"];
    const bool elastic_better = row["higher_is_better"].get<bool>() ? elastic > rigid : elastic < rigid;
    EXPECT_EQ(row["measured"], elastic_better ? "elastic" : "rigid") << row.dump();
    EXPECT_EQ(row["agrees_with_paper"].get<bool>(), row["measured"] == row["paper"]) << row.dump();
  }
  EXPECT_EQ(rows_per_task, (std::map<std::string, int>{{"tracking", 3}, {"grasp", 3}, {"swing", 1}, {"throw", 1}}));
  // The swing: the rigid arm saturates u_r at 0.03 rad, so its figure is the 0.01 rad swing's; the
  // elastic arm swings 0.03 rad within the limits and reaches a faster link.
  const auto& swing = table[6];
  EXPECT_EQ(swing["rigid"]["runs"], 2);
  EXPECT_EQ(swing["rigid"]["runs_within_limits"], 1) << swing.dump();
  EXPECT_NE(swing["rigid"]["run"].get<std::string>().find("rc_swing-0.01"), std::string::npos) << swing.dump();
  EXPECT_NE(swing["elastic"]["run"].get<std::string>().find("ec_swing-0.03"), std::string::npos) << swing.dump();
  EXPECT_EQ(swing["measured"], "elastic");
  const auto rigid_0_03 = analyzeJson(dir + "/rc_swing-0.03");
  EXPECT_GT(rigid_0_03["saturation_s"]["u_r"].get<double>(), 0.0);
  EXPECT_GT(rigid_0_03["peak_rate"]["link"].get<double>(), swing["rigid"]["value"].get<double>())
      << "the saturated swing is faster, and must not count";

  const CommandResult text =
      runCommand(aerocosim() + " compare --table table-vi " + dir + "/rc_tracking " + dir + "/rc_throw");
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("needs an elastic tracking run"), std::string::npos) << text.output;
  // Only saturated swings: the design has runs but no figure, and the other one wins the row.
  const CommandResult saturated =
      runCommand(aerocosim() + " compare --table table-vi --json " + dir + "/rc_swing-0.03 " + dir + "/ec_swing-0.01");
  ASSERT_EQ(saturated.exit_code, 0) << saturated.output;
  const auto t2 = nlohmann::json::parse(saturated.output.substr(saturated.output.find('[')));
  EXPECT_TRUE(t2[6]["rigid"]["value"].is_null()) << t2[6].dump();
  EXPECT_EQ(t2[6]["measured"], "elastic");
  EXPECT_NE(t2[6]["note"].get<std::string>().find("no run within the actuator limits"), std::string::npos);
}

}  // namespace
}  // namespace aerocosim::testing
