// The command line's small habits: "did you mean", shortest round-trip numbers, output files
// that appear only when complete, scenario overrides by key path.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "cosim/scenario.h"
#include "tools/cli/cli_util.h"
#include "tools/run/scenario_overrides.h"

namespace aerocosim {
namespace {

TEST(CliUtil, DidYouMeanFindsNearTyposOnly) {
  const std::vector<std::string> commands = {"run", "info", "analyze", "export", "scenarios", "sweep"};
  EXPECT_EQ(closestMatch("rn", commands), "run");
  EXPECT_EQ(closestMatch("analyse", commands), "analyze");
  EXPECT_EQ(closestMatch("scenario", commands), "scenarios");
  EXPECT_EQ(closestMatch("frobnicate", commands), "");
  EXPECT_EQ(didYouMean("swep", commands), " (did you mean 'sweep'?)");
  EXPECT_EQ(didYouMean("zzz", commands), "");
}

TEST(CliUtil, NumbersAreWrittenShortestAndReadBackExactly) {
  EXPECT_EQ(shortestNumber(0.2), "0.2");
  EXPECT_EQ(shortestNumber(0.05), "0.05");
  EXPECT_EQ(shortestNumber(3000000 / 1e9), "0.003");
  EXPECT_EQ(shortestNumber(0.1 + 0.2), "0.30000000000000004");  // a different double from 0.3
  EXPECT_EQ(shortestNumber(-1e-300), "-1e-300");
  EXPECT_EQ(shortestNumber(1000.0), "1000");
  EXPECT_EQ(shortestNumber(std::numeric_limits<double>::infinity()), "inf");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 10000; ++i) {
    const double x = std::ldexp(mantissa(rng), exponent(rng));
    EXPECT_EQ(std::strtod(shortestNumber(x).c_str(), nullptr), x) << shortestNumber(x);
  }
}

TEST(CliUtil, OutputFileAppearsOnlyWhenCommitted) {
  const std::string dir = ::testing::TempDir() + "/output-file-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  {
    OutputFile dut(dir + "/abandoned.csv");
    dut.stream() << "a,b\n";
  }
  {
    OutputFile dut(dir + "/kept.csv");
    dut.stream() << "a,b\n";
    dut.commit();
  }
  std::vector<std::string> names;
  for (const auto& f : std::filesystem::directory_iterator(dir)) names.push_back(f.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"kept.csv"}) << "no abandoned file, no temporary left";
  std::ifstream in(dir + "/kept.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "a,b");
  EXPECT_THROW(OutputFile(dir + "/no/such/dir/x.csv"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(ScenarioOverrides, ReplaceValuesByKeyPathAndNameTheUnknownKey) {
  const Scenario base = loadScenarioFile(AEROCOSIM_SOURCE_DIR "/scenarios/rg_tracking.yaml");
  const std::string text = applyOverrides(dumpScenario(base), {{"seed", "42"}, {"vehicle.params.d1[1]", "0.07"}});
  const Scenario dut = parseScenario(text, "overridden");
  EXPECT_EQ(dut.seed, 42u);
  EXPECT_EQ(dut.duration_s, base.duration_s);
  EXPECT_NE(text.find("d1: [0.04, 0.07]"), std::string::npos) << text;
  try {
    applyOverrides(dumpScenario(base), {{"vehicle.parms.d1", "1"}});
    FAIL() << "an unknown key was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("no key 'vehicle.parms'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'vehicle.params'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(applyOverrides(dumpScenario(base), {{"vehicle.params.d1[2]", "1"}}), ScenarioError);
  EXPECT_THROW(applyOverrides(dumpScenario(base), {{"vehicle.params.d1[x]", "1"}}), ScenarioError);
  EXPECT_THROW(applyOverrides(dumpScenario(base), {{"seed", "~"}}), ScenarioError);
  EXPECT_THROW(parseOverride("seed", "--set"), std::invalid_argument);
  EXPECT_EQ(parseOverride("a.b[0]=[1, 2]", "--set").value, "[1, 2]");
}

}  // namespace
}  // namespace aerocosim
