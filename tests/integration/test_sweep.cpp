// `aerocosim sweep`: a grid of runs, tabulated; bad axes are rejected before anything runs.
#include <cmath>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

/// A CSV file as rows of cells (a quoted cell may hold commas: "[0, 0]").
std::vector<std::vector<std::string>> readCsvCells(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.emplace_back();
      else
        cells.back() += c;
    }
    rows.push_back(cells);
  }
  return rows;
}

int columnOf(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(Sweep, RunsTheGridAndTellsStableFromDiverged) {
  const std::string dir = freshDir("sweep");
  const std::string sc = scenarioWith(dir, "rc_on_rg_tracking.yaml", "duration_s: 10", "duration_s: 2");
  // The RC controller on the RG plant: fine at d1 = 0, far off (or diverged) at 0.3 m.
  const CommandResult r = runCommand(aerocosim() + " sweep " + sc +
                                     " --vary 'vehicle.params.d1=[0, 0],[0.3, 0.3]' --out " + dir + "/grid --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = readJson(dir + "/grid/sweep.json");
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["status"], "stable") << j[0].dump();
  EXPECT_EQ(j[0]["values"]["vehicle.params.d1"], "[0, 0]");
  EXPECT_LT(j[0]["summary"]["rms_error"]["p_m"].get<double>(), 0.03);
  EXPECT_NE(j[1]["status"], "stable") << j[1].dump();
  EXPECT_EQ(runCommand("test -e " + dir + "/grid/point-000/run/log.lcm").exit_code, 1) << "logs dropped by default";
  EXPECT_EQ(runCommand("grep -c , " + dir + "/grid/sweep.csv").output, "3\n");
  const std::string header = runCommand("head -1 " + dir + "/grid/sweep.csv").output;
  for (const char* u : {"u_t", "u_r", "tau"})
    EXPECT_NE(header.find(std::string("saturated_") + u + "[s]"), std::string::npos) << header;
}

TEST(Sweep, RejectsAnUnknownKeyOrAnInvalidValueBeforeRunning) {
  const std::string dir = freshDir("sweep-bad");
  const CommandResult key = runCommand(aerocosim() + " sweep " + scenarioPath("rc_tracking.yaml") +
                                       " --vary vehicle.mass=1,2 --out " + dir + "/a");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.output.find("no key 'vehicle.mass'"), std::string::npos) << key.output;
  const CommandResult value = runCommand(aerocosim() + " sweep " + scenarioPath("rc_tracking.yaml") +
                                         " --vary vehicle.params.m1=1,-1 --out " + dir + "/b");
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_NE(value.output.find("vehicle.params.m1"), std::string::npos) << value.output;
  EXPECT_EQ(runCommand("test -e " + dir + "/b/point-000/run").exit_code, 1) << "nothing ran";
}

TEST(Sweep, MonteCarloFromASweepFileAggregatesEachGridPointOverItsSeeds) {
  const std::string dir = freshDir("sweep-mc");
  writeText(dir + "/mc.yaml",
            "scenario: rc_on_rg_tracking\n"
            "grid:\n"
            "  vehicle.params.d1: [[0, 0], [0.04, 0.04]]\n"
            "set: {duration_s: 1}\n"
            "seeds: 3\n"
            "base_seed: 20\n"
            "jobs: 2\n"
            "keep_logs: true\n");
  const CommandResult r = runCommand(aerocosim() + " sweep " + dir + "/mc.yaml --out " + dir + "/mc --no-progress");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto runs = readCsvCells(dir + "/mc/sweep.csv");
  ASSERT_EQ(runs.size(), 7u) << "a header and 2 grid points x 3 seeds";
  const int seed = columnOf(runs[0], "seed"), grid = columnOf(runs[0], "grid_point");
  const int rms = columnOf(runs[0], "rms_p_m[m]");
  EXPECT_EQ(runs[1][seed], "20");
  EXPECT_EQ(runs[3][seed], "22");
  EXPECT_EQ(runs[4][grid], "1");
  const auto agg = readCsvCells(dir + "/mc/aggregate.csv");
  ASSERT_EQ(agg.size(), 3u);
  const int n = columnOf(agg[0], "runs"), stable = columnOf(agg[0], "stable");
  const int mean = columnOf(agg[0], "rms_p_m[m]:mean"), sd = columnOf(agg[0], "rms_p_m[m]:std");
  const int lo = columnOf(agg[0], "rms_p_m[m]:min"), hi = columnOf(agg[0], "rms_p_m[m]:max");
  for (int g = 0; g < 2; ++g) {
    const auto& row = agg[1 + g];
    EXPECT_EQ(row[n], "3");
    EXPECT_EQ(row[stable], "3");
    // The aggregate is the spread of that grid point's three runs in sweep.csv.
    std::vector<double> xs;
    for (int k = 0; k < 3; ++k) xs.push_back(std::stod(runs[1 + 3 * g + k][rms]));
    const double m = (xs[0] + xs[1] + xs[2]) / 3;
    double ss = 0;
    for (double x : xs) ss += (x - m) * (x - m);
    EXPECT_NEAR(std::stod(row[mean]), m, 1e-12 * m);
    EXPECT_NEAR(std::stod(row[sd]), std::sqrt(ss / 2), 1e-9 * m);
    EXPECT_GT(std::stod(row[sd]), 0) << "different seeds, different noise";
    EXPECT_EQ(std::stod(row[lo]), std::min({xs[0], xs[1], xs[2]}));
    EXPECT_EQ(std::stod(row[hi]), std::max({xs[0], xs[1], xs[2]}));
  }
  EXPECT_NE(r.output.find("6 runs in"), std::string::npos) << r.output;
  // Each run has its summary; the seed is the one the scenario ran with.
  EXPECT_EQ(readJson(dir + "/mc/point-004/run/summary.json")["status"], "complete");
  const CommandResult seed_line = runCommand("grep '^seed: 21$' " + dir + "/mc/point-004/run/scenario.yaml");
  EXPECT_EQ(seed_line.exit_code, 0) << seed_line.output;
  // The report shows the envelope data: aggregate.csv, and bands over each grid point's seeds.
  const CommandResult report = runCommand(aerocosim() + " report " + dir + "/mc --out " + dir + "/report");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const CommandResult table = runCommand("grep -c '<th>rms_p_m\\[m\\]:std</th>' " + dir + "/report/index.html");
  EXPECT_EQ(table.output, "1\n") << "aggregate.csv as a table in the report";
  const CommandResult bands =
      runCommand("grep -c 'alt=\"mc, grid point 1 (vehicle.params.d1=\\[0.04, 0.04\\]), 3 seeds, min-max band' " + dir +
                 "/report/index.html");
  EXPECT_NE(bands.output, "0\n") << "no band over grid point 1's seeds: " << bands.output;
}

TEST(Sweep, AFailedRunIsListedKeptInTheTablesAndFailsTheSweep) {
  const std::string dir = freshDir("sweep-fail");
  // Multi-process runs, each on an LCM URL of its own (as root each in a private network
  // namespace too; otherwise on the host's loopback, ttl=0); the controller blocks 1.5 s at tick
  // 100: the run that allows a hang of 0.5 s is stopped (failed), the one that allows 5 s completes.
  const CommandResult r =
      runCommand("AEROCOSIM_TEST_STALL=controller@100:1.5 " + aerocosim() +
                 " sweep rc_tracking --set duration_s=0.5 --vary lockstep.hang_after_s=0.5,5 "
                 "--multiprocess " +
                 std::string(isRoot() ? "--netns " : "") + "--jobs 2 --no-progress --out " + dir + "/f");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("1 of 2 runs FAILED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(dir + "/f/point-000 (exit code 1)"), std::string::npos) << r.output;
  const auto j = readJson(dir + "/f/sweep.json");
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["status"], "failed");
  EXPECT_NE(j[0]["error"].get<std::string>().find("controller"), std::string::npos) << j[0].dump();
  EXPECT_EQ(j[1]["status"], "stable") << j[1].dump();
  EXPECT_EQ(readCsvCells(dir + "/f/aggregate.csv")[1][columnOf(readCsvCells(dir + "/f/aggregate.csv")[0], "failed")],
            "1");
  // Parallel multi-process runs never share a bus: each ran on the URL planned for it alone.
  const auto plan = readJson(dir + "/f/plan.json");
  const std::string url0 = plan["points"][0]["lcm_url"], url1 = plan["points"][1]["lcm_url"];
  EXPECT_NE(url0.substr(0, url0.find('?')), url1.substr(0, url1.find('?')));
  EXPECT_EQ(readJson(dir + "/f/point-001/run/summary.json")["lcm_url"], url1);
}

TEST(Sweep, SlurmNoSubmitWritesAJobArrayWhoseTasksRunThePoints) {
  const std::string dir = freshDir("sweep-sbatch");
  const CommandResult r = runCommand(aerocosim() +
                                     " sweep rc_tracking --set duration_s=0.3 --seeds 2 --slurm "
                                     "--no-submit --sbatch=--time=5 --out " +
                                     dir + "/s");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string script = dir + "/s/slurm/sweep.sbatch";
  EXPECT_EQ(runCommand("grep -x '#SBATCH --array=0-1' " + script).exit_code, 0);
  EXPECT_EQ(runCommand("grep -x '#SBATCH --time=5' " + script).exit_code, 0);
  EXPECT_EQ(runCommand("test -e " + dir + "/s/sweep.csv").exit_code, 1) << "nothing ran yet";
  // What a task does, by hand: run a point; collect counts the other (no result) as failed.
  EXPECT_EQ(runCommand("SLURM_ARRAY_TASK_ID=1 bash " + script).exit_code, 0);
  const CommandResult partial = runCommand(aerocosim() + " sweep collect " + dir + "/s");
  EXPECT_EQ(partial.exit_code, 1) << partial.output;
  EXPECT_NE(partial.output.find("no result"), std::string::npos) << partial.output;
  EXPECT_EQ(runCommand(aerocosim() + " sweep run-point " + dir + "/s 0").exit_code, 0);
  const CommandResult whole = runCommand(aerocosim() + " sweep collect " + dir + "/s");
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_EQ(runCommand(aerocosim() + " sweep run-point " + dir + "/s 2").exit_code, 2);
}

TEST(Sweep, TheTerminalTableCutsNoHeaderAndShowsEveryHeadlineMetric) {
  const std::string dir = freshDir("sweep-table");
  const CommandResult mc =
      runCommand(aerocosim() + " sweep rc_throw --seeds 2 --jobs 1 --no-progress --out " + dir + "/mc");
  ASSERT_EQ(mc.exit_code, 0) << mc.output;
  for (const char* header :
       {"rms_theta12[rad] mean +- std", "max_theta12[rad] mean +- std", "throw_distance_m[m] mean +- std"})
    EXPECT_NE(mc.output.find(header), std::string::npos) << header << " in\n" << mc.output;
  const CommandResult grid = runCommand(aerocosim() + " sweep rg_tracking --vary vehicle.params.d1[0]=0,0.05 " +
                                        "--set duration_s=0.2 --jobs 1 --no-progress --out " + dir + "/grid");
  ASSERT_EQ(grid.exit_code, 0) << grid.output;
  for (const char* header : {"vehicle.params.d1[0]", "rms_theta12[rad]", "saturated_u_t[s]"})
    EXPECT_NE(grid.output.find(header), std::string::npos) << header << " in\n" << grid.output;
}

TEST(Sweep, AControllerCommandFliesEveryPointAndWhatItSaysIsKept) {
  // A controller that says something and dies: every point runs it (as four processes: the key
  // implies multiprocess) and fails naming it, its words kept in run.txt beside the run's own.
  const std::string dir = freshDir("sweep-controller-cmd");
  writeText(dir + "/s.yaml",
            "scenario: rc_hover\nset: {duration_s: 0.2}\nseeds: 2\n"
            "controller_cmd: \"echo the stand-in controller speaks >&2; exit 3\"\n");
  const CommandResult r =
      runCommand(aerocosim() + " sweep " + dir + "/s.yaml --jobs 1 --no-progress --out " + dir + "/s");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  for (const char* point : {"/s/point-000", "/s/point-001"}) {
    const std::string said = readText(dir + point + "/run.txt");
    EXPECT_NE(said.find("the stand-in controller speaks"), std::string::npos) << said;
    EXPECT_NE(said.find("controller (--controller-cmd)"), std::string::npos) << said;
    EXPECT_NE(said.find("exited with code 3"), std::string::npos) << said;
  }
  EXPECT_EQ(readJson(dir + "/s/plan.json")["spec"]["multiprocess"], true);
}

// The rate study of a split controller: a sweep over the stage's rate in real time (`realtime:`
// implies multiprocess; every run paced to the wall clock), the reference age in the tables.
TEST(Sweep, OverTheReferenceRateInRealTimeTabulatesTheReferenceAge) {
  const std::string dir = freshDir("sweep-realtime");
  writeText(dir + "/s.yaml",
            "scenario: rc_tracking_split\nset: {duration_s: 1}\ngrid:\n  rates.reference_hz: [25, 500]\n"
            "realtime: 4\nnetns: true\njobs: 1\n");
  const CommandResult r = runCommand(aerocosim() + " sweep " + dir + "/s.yaml --no-progress --out " + dir + "/s");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plan = readJson(dir + "/s/plan.json");
  EXPECT_EQ(plan["spec"]["realtime"], 4.0);
  EXPECT_EQ(plan["spec"]["multiprocess"], true);
  const auto j = readJson(dir + "/s/sweep.json");
  ASSERT_EQ(j.size(), 2u);
  for (const auto& run : j) {
    EXPECT_EQ(run["status"], "stable") << run.dump();
    EXPECT_EQ(run["summary"]["clock"], "realtime");
    EXPECT_GT(run["summary"]["wall_s"].get<double>(), 0.2) << "paced: 1 s of sim at 4x takes 0.25 s";
  }
  // Real time acts on the newest message: at 25 Hz it is up to 40 ms old, at 500 Hz a few ms.
  EXPECT_GT(j[0]["summary"]["reference_age"]["mean_s"].get<double>(), 0.01);
  EXPECT_LT(j[1]["summary"]["reference_age"]["mean_s"].get<double>(), 0.005);
  const auto rows = readCsvCells(dir + "/s/sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  const int mean = columnOf(rows[0], "reference_age_mean[ms]");
  EXPECT_GT(std::stod(rows[1][mean]), std::stod(rows[2][mean]));
  EXPECT_NE(r.output.find("reference_age_mean[ms]"), std::string::npos) << "the terminal table shows it\n" << r.output;
}

TEST(Sweep, RejectsABadSweepFileNamingTheKey) {
  const std::string dir = freshDir("sweep-badfile");
  writeText(dir + "/a.yaml", "scenario: rc_tracking\nseed: 4\n");
  const CommandResult typo = runCommand(aerocosim() + " sweep " + dir + "/a.yaml --out " + dir + "/a");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.output.find("unknown key 'seed' (did you mean 'seeds'?)"), std::string::npos) << typo.output;
  writeText(dir + "/b.yaml", "scenario: rc_tracking\nseeds: 0\n");
  const CommandResult zero = runCommand(aerocosim() + " sweep " + dir + "/b.yaml --out " + dir + "/b");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.output.find("seeds: must be 1 or more"), std::string::npos) << zero.output;
  EXPECT_EQ(runCommand("test -e " + dir + "/a").exit_code, 1) << "nothing written";
}

}  // namespace
}  // namespace aerocosim::testing
