// Scenario loading: every shipped scenario is valid, bad input names the key and the fix,
// and the resolved text is a fixed point (what every process of a run reads).
#include <gtest/gtest.h>

#include <dirent.h>

#include "cosim/scenario.h"

namespace aerocosim {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, EveryShippedScenarioLoads) {
  const std::string dir = AEROCOSIM_SOURCE_DIR "/scenarios";
  DIR* d = opendir(dir.c_str());
  ASSERT_NE(d, nullptr);
  int count = 0;
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() < 5 || name.substr(name.size() - 5) != ".yaml") continue;
    EXPECT_NO_THROW(loadScenarioFile(dir + "/" + name)) << name;
    ++count;
  }
  closedir(d);
  EXPECT_GE(count, 2);
}

TEST(Scenario, UnknownKeyIsNamedWithItsPath) {
  const std::string e = errorOf("noise:\n  position_sigma: 0.01\n");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("noise.position_sigma"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("position_3sigma_m"), std::string::npos) << "lists the known keys: " << e;
}

TEST(Scenario, OutOfRangeValueIsNamed) {
  const std::string e = errorOf("vehicle:\n  m1: -1\n");
  EXPECT_NE(e.find("vehicle.m1"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeIsNamed) {
  EXPECT_NE(errorOf("duration_s: ten\n").find("duration_s: 'ten' is not a number"), std::string::npos);
  EXPECT_NE(errorOf("vehicle:\n  d2: [0, 1, 2]\n").find("vehicle.d2: must be a list of 2 numbers"), std::string::npos);
  EXPECT_NE(errorOf("case: RX\n").find("case: 'RX' is not a case"), std::string::npos);
  EXPECT_NE(errorOf("integrator:\n  method: rk4\n").find("use one of: erk8, cvode"), std::string::npos);
  EXPECT_NE(errorOf("seed: -3\n").find("seed: must be a non-negative integer"), std::string::npos);
}

TEST(Scenario, CoincidingCaseRejectsAnOffset) {
  const std::string e = errorOf("case: RC\nvehicle:\n  d1: [0.02, 0]\n");
  EXPECT_NE(e.find("vehicle.d1"), std::string::npos) << e;
  EXPECT_NE(e.find("use case RG"), std::string::npos) << e;
  EXPECT_EQ(errorOf("case: RG\nvehicle:\n  d1: [0.02, 0]\n"), "");
}

TEST(Scenario, InconsistentRatesAreRejected) {
  EXPECT_NE(errorOf("rates:\n  controller_hz: 300\n").find("rates.controller_hz: must divide"), std::string::npos);
  EXPECT_NE(errorOf("rates:\n  attitude_hz: 2000\n").find("rates.attitude_hz: cannot exceed"), std::string::npos);
}

TEST(Scenario, ResolvedTextIsAFixedPoint) {
  const Scenario s = loadScenarioFile(AEROCOSIM_SOURCE_DIR "/scenarios/rc_tracking.yaml");
  const std::string once = dumpScenario(s);
  const Scenario again = parseScenario(once, "resolved");
  EXPECT_EQ(dumpScenario(again), once);
  EXPECT_EQ(again.trajectory.moves.size(), s.trajectory.moves.size());
  EXPECT_EQ(again.vehicle.d2, s.vehicle.d2);
  EXPECT_TRUE(again.noise.enabled);
}

TEST(Scenario, DefaultsAreTableIII) {
  const Scenario s = parseScenario("case: EG\n", "test");
  EXPECT_EQ(s.vehicle.joint, JointType::Elastic);
  EXPECT_DOUBLE_EQ(s.vehicle.m1, 1.0);
  EXPECT_DOUBLE_EQ(s.vehicle.Jm, 0.4101);
  EXPECT_DOUBLE_EQ(s.limits.ut_max, 28.0);
  EXPECT_GT(s.vehicle.d1.norm(), 0.0);
}

}  // namespace
}  // namespace aerocosim
