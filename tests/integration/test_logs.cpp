// Logs that end early (a killed run, a truncated copy) are read without crashing, and every
// tool says they are incomplete instead of reporting a shorter run as if it were whole.
#include <filesystem>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

TEST(Logs, TruncatedLogIsReadAndSaidIncomplete) {
  const std::string dir = freshDir("truncated");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "duration_s: 10", "duration_s: 1");
  runAndSummarize(sc, dir + "/whole", "--inprocess");
  std::filesystem::create_directories(dir + "/cut");
  const auto size = std::filesystem::file_size(dir + "/whole/log.lcm");
  ASSERT_EQ(
      runCommand("head -c " + std::to_string(size / 2 + 13) + " " + dir + "/whole/log.lcm > " + dir + "/cut/log.lcm")
          .exit_code,
      0);
  const CommandResult whole = runCommand(aerocosim() + " analyze " + dir + "/whole");
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  const CommandResult analyze = runCommand(aerocosim() + " analyze " + dir + "/cut");
  EXPECT_EQ(analyze.exit_code, 1) << analyze.output;
  EXPECT_NE(analyze.output.find("INCOMPLETE: the log ends at tick"), std::string::npos) << analyze.output;
  runCommand("(" + aerocosim() + " analyze --json " + dir + "/cut > " + dir + "/cut.json 2> /dev/null)");
  const auto j = readJson(dir + "/cut.json");
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_LT(j["last_tick"].get<int64_t>(), j["expected_ticks"].get<int64_t>());
  EXPECT_TRUE(j["log"]["damaged"].get<bool>()) << "the cut last event";
  EXPECT_NE(analyze.output.find("cut short by the end of the file"), std::string::npos) << analyze.output;
  const CommandResult exported = runCommand(aerocosim() + " export " + dir + "/cut --out " + dir + "/cut.csv");
  EXPECT_EQ(exported.exit_code, 1) << exported.output;
  EXPECT_NE(exported.output.find("rows were written"), std::string::npos) << exported.output;
  EXPECT_GT(std::filesystem::file_size(dir + "/cut.csv"), 1000u) << "what was read is kept";
  const CommandResult compare = runCommand(aerocosim() + " compare " + dir + "/whole " + dir + "/cut");
  EXPECT_EQ(compare.exit_code, 1) << compare.output;
  EXPECT_NE(compare.output.find("is incomplete"), std::string::npos) << compare.output;
  const CommandResult diff = runCommand(aerocosim() + " diff " + dir + "/whole " + dir + "/cut");
  EXPECT_EQ(diff.exit_code, 1) << diff.output;
}

}  // namespace
}  // namespace aerocosim::testing
