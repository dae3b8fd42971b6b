// `aerocosim sweep`: a grid of runs, tabulated; bad axes are rejected before anything runs.
#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

TEST(Sweep, RunsTheGridAndTellsStableFromDiverged) {
  const std::string dir = freshDir("sweep");
  const std::string sc = scenarioWith(dir, "rc_on_rg_tracking.yaml", "duration_s: 10", "duration_s: 2");
  // The RC controller on the RG plant: fine at d1 = 0, far off (or diverged) at 0.3 m.
  const CommandResult r = runCommand(aerocosim() + " sweep " + sc + " --vary 'vehicle.params.d1=[0, 0],[0.3, 0.3]' --out " +
                                     dir + "/grid --jobs 2");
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

}  // namespace
}  // namespace aerocosim::testing
