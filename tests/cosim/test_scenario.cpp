// Scenario loading: every shipped scenario is valid, bad input names the key and the fix
// (in the run configuration and in the vehicle's own section alike), the resolved text is a
// fixed point (what every process of a run reads), and the run id is per launch.
#include <dirent.h>

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "cosim/run_identity.h"
#include "cosim/scenario.h"
#include "vehicles/pvtol_arm/config.h"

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

/// A PVTOL scenario with `vehicle_lines` (indented by two spaces) in its vehicle section.
std::string pvtol(const std::string& vehicle_lines, const std::string& run_lines = "") {
  return run_lines + "vehicle:\n  type: pvtol_arm\n" + vehicle_lines;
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

TEST(Scenario, TheVehicleMustBeNamedAndKnown) {
  const std::string missing = errorOf("duration_s: 1\n");
  EXPECT_NE(missing.find("vehicle.type: missing"), std::string::npos) << missing;
  EXPECT_NE(missing.find("pvtol_arm"), std::string::npos) << "names the known vehicles: " << missing;
  const std::string unknown = errorOf("vehicle:\n  type: blimp\n");
  EXPECT_NE(unknown.find("vehicle.type: 'blimp' is not a vehicle"), std::string::npos) << unknown;
}

TEST(Scenario, UnknownKeyIsNamedWithItsPath) {
  const std::string e = errorOf(pvtol("  noise:\n    position_sigma: 0.01\n"));
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle.noise.position_sigma"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("position_3sigma_m"), std::string::npos) << "lists the known keys: " << e;
  const std::string top = errorOf(pvtol("", "noise: {enabled: true}\n"));
  EXPECT_NE(top.find("noise (line 1): unknown key"), std::string::npos) << top;
}

TEST(Scenario, OutOfRangeValueIsNamed) {
  const std::string e = errorOf(pvtol("  params:\n    m1: -1\n"));
  EXPECT_NE(e.find("vehicle.params.m1"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeIsNamed) {
  EXPECT_NE(errorOf(pvtol("", "duration_s: ten\n")).find("duration_s: 'ten' is not a number"), std::string::npos);
  EXPECT_NE(errorOf(pvtol("  params:\n    d2: [0, 1, 2]\n")).find("vehicle.params.d2: must be a list of 2 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf(pvtol("  case: RX\n")).find("vehicle.case: 'RX' is not allowed; use one of: RC, RG, EC, EG"),
            std::string::npos);
  EXPECT_NE(errorOf(pvtol("", "integrator:\n  method: euler\n")).find("use one of: erk8, erk4, rk6, cvode"),
            std::string::npos);
  EXPECT_NE(errorOf(pvtol("", "seed: -3\n")).find("seed: must be a non-negative integer"), std::string::npos);
}

TEST(Scenario, CoincidingCaseRejectsAnOffset) {
  const std::string e = errorOf(pvtol("  case: RC\n  params:\n    d1: [0.02, 0]\n"));
  EXPECT_NE(e.find("vehicle.params.d1"), std::string::npos) << e;
  EXPECT_NE(e.find("use case RG"), std::string::npos) << e;
  EXPECT_EQ(errorOf(pvtol("  case: RG\n  params:\n    d1: [0.02, 0]\n")), "");
}

TEST(Scenario, InconsistentRatesAreRejected) {
  EXPECT_NE(errorOf(pvtol("", "rates:\n  controller_hz: 300\n")).find("rates.controller_hz: must divide"),
            std::string::npos);
  EXPECT_NE(errorOf(pvtol("  sensor_rates:\n    attitude_hz: 2000\n"))
                .find("vehicle.sensor_rates.attitude_hz: cannot exceed"),
            std::string::npos);
}

TEST(Scenario, ResolvedTextIsAFixedPoint) {
  const Scenario s = loadScenarioFile(AEROCOSIM_SOURCE_DIR "/scenarios/rc_tracking.yaml");
  const std::string once = dumpScenario(s);
  const Scenario again = parseScenario(once, "resolved");
  EXPECT_EQ(dumpScenario(again), once);
  EXPECT_EQ(pvtol_arm::configOf(again).trajectory.moves.size(), pvtol_arm::configOf(s).trajectory.moves.size());
  EXPECT_EQ(pvtol_arm::configOf(again).params.d2, pvtol_arm::configOf(s).params.d2);
  EXPECT_TRUE(pvtol_arm::configOf(again).noise.enabled);
}

TEST(Scenario, DefaultsAreTableIII) {
  const Scenario s = parseScenario(pvtol("  case: EG\n"), "test");  // c refers into it (ASan found a dangling one)
  const pvtol_arm::Config& c = pvtol_arm::configOf(s);
  EXPECT_EQ(c.params.joint, pvtol_arm::JointType::Elastic);
  EXPECT_DOUBLE_EQ(c.params.m1, 1.0);
  EXPECT_DOUBLE_EQ(c.params.Jm, 0.4101);
  EXPECT_DOUBLE_EQ(c.limits.ut_max, 28.0);
  EXPECT_GT(c.params.d1.norm(), 0.0);
  EXPECT_EQ(c.controller.type, "eg_dfl");
}

TEST(Scenario, InputThatWouldRunSomethingElseIsRefused) {
  EXPECT_NE(errorOf("").find("the scenario is empty"), std::string::npos);
  EXPECT_NE(errorOf("# only a comment\n").find("the scenario is empty"), std::string::npos);
  const std::string dup = errorOf(pvtol("", "seed: 1\nseed: 2\n"));
  EXPECT_NE(dup.find("seed (line 2): given twice"), std::string::npos) << dup;
  const std::string dup_inner = errorOf(pvtol("  case: RC\n  case: EC\n"));
  EXPECT_NE(dup_inner.find("vehicle.case (line 4): given twice"), std::string::npos) << dup_inner;
  EXPECT_NE(errorOf(pvtol("", "duration_s: 1e9\n")).find("more than a day"), std::string::npos);
  EXPECT_NE(errorOf(pvtol("", "lockstep:\n  timeout_s: 1e300\n")).find("lockstep.timeout_s: must be at most 3600"),
            std::string::npos);
  auto fileError = [](const std::string& path) {
    try {
      loadScenarioFile(path);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(fileError("/dev/null").find("the scenario is empty"), std::string::npos);
  EXPECT_NE(fileError(AEROCOSIM_SOURCE_DIR "/scenarios").find("is a directory"), std::string::npos);
  const std::string big = testing::TempDir() + "/big_scenario.yaml";
  {
    std::ofstream out(big);
    out << pvtol("");
    for (int i = 0; i < 40000; ++i) out << "# padding line number " << i << " of a file far too big\n";
  }
  EXPECT_NE(fileError(big).find("larger than 1 MB"), std::string::npos) << fileError(big);
  std::remove(big.c_str());
}

TEST(Scenario, RunIdIsPerLaunchAndTheHashPerExperiment) {
  Scenario a = loadScenarioFile(AEROCOSIM_SOURCE_DIR "/scenarios/rc_tracking.yaml");
  Scenario b = a;
  a.run_id = newRunId();
  b.run_id = newRunId();
  EXPECT_NE(a.run_id, b.run_id);
  EXPECT_GT(a.run_id, 0);
  EXPECT_NE(runIdOf(a), runIdOf(b));
  EXPECT_EQ(scenarioHash(a), scenarioHash(b));  // the same experiment
  // The run id travels in the resolved scenario (every process reads it from there).
  EXPECT_EQ(parseScenario(dumpScenario(a), "resolved").run_id, a.run_id);
  EXPECT_EQ(dumpScenario(a, false).find("run_id"), std::string::npos);
  b.seed = 8;
  EXPECT_NE(scenarioHash(a), scenarioHash(b));
}

// The reliability keys: the hang threshold must sit below the lockstep timeout (else the others
// time out first and the wrong process is blamed), the bad-command policy is hold or stop.
TEST(Scenario, HangThresholdAndBadCommandPolicyAreValidated) {
  const std::string hang = errorOf(pvtol("", "lockstep:\n  timeout_s: 5\n  hang_after_s: 5\n"));
  EXPECT_NE(hang.find("test.yaml: lockstep.hang_after_s: must be below lockstep.timeout_s"), std::string::npos) << hang;
  EXPECT_NE(errorOf(pvtol("", "lockstep:\n  hang_after_s: 0.01\n")).find("lockstep.hang_after_s"), std::string::npos);
  EXPECT_EQ(errorOf(pvtol("", "lockstep:\n  timeout_s: 5\n  hang_after_s: 1.5\n")), "");
  const std::string policy = errorOf(pvtol("", "plant:\n  on_bad_command: halt\n"));
  EXPECT_NE(policy.find("plant.on_bad_command: 'halt' is not allowed; use one of: hold, stop"), std::string::npos)
      << policy;
  const Scenario s = parseScenario(pvtol("", "plant:\n  on_bad_command: stop\nlockstep:\n  hang_after_s: 2\n"), "t");
  EXPECT_EQ(s.plant.on_bad_command, BadCommandPolicy::Stop);
  EXPECT_DOUBLE_EQ(s.lockstep.hang_after_s, 2.0);
  const Scenario again = parseScenario(dumpScenario(s), "resolved");  // the resolved text keeps them
  EXPECT_EQ(again.plant.on_bad_command, BadCommandPolicy::Stop);
  EXPECT_DOUBLE_EQ(again.lockstep.hang_after_s, 2.0);
}

// controller.processes: a single controller's resolved text is what it was before the switch
// existed (so its runs stay byte for byte those of before), split is written back with its rate,
// and every misuse names its key and the fix.
TEST(Scenario, TheControllerSplitIsValidatedAndSingleTextStaysAsItWas) {
  const Scenario single = loadScenarioFile(AEROCOSIM_SOURCE_DIR "/scenarios/rc_tracking.yaml");
  EXPECT_FALSE(single.splitController());
  const std::string text = dumpScenario(single);
  EXPECT_EQ(text.find("controller:\n  processes"), std::string::npos) << text;
  EXPECT_EQ(text.find("reference_hz"), std::string::npos) << text;
  EXPECT_EQ(single.participants(), (std::vector<std::string>{"sensor", "controller", "logger"}));

  const Scenario split = parseScenario(pvtol("", "controller:\n  processes: split\n"), "t");
  EXPECT_TRUE(split.splitController());
  EXPECT_EQ(split.stageName(), "reference");
  EXPECT_DOUBLE_EQ(split.rates.reference_hz, 500.0);  // the law's rate unless given
  EXPECT_EQ(split.stagePeriodTicks(), 2);
  EXPECT_EQ(split.participants(), (std::vector<std::string>{"sensor", "reference", "controller", "logger"}));
  const Scenario again = parseScenario(dumpScenario(split), "resolved");
  EXPECT_TRUE(again.splitController());
  EXPECT_DOUBLE_EQ(again.rates.reference_hz, 500.0);
  const Scenario slow = parseScenario(pvtol("", "rates:\n  reference_hz: 50\ncontroller:\n  processes: split\n"), "t");
  EXPECT_EQ(slow.stagePeriodTicks(), 20);

  const std::string unsplit = errorOf(pvtol("", "rates:\n  reference_hz: 50\n"));
  EXPECT_NE(unsplit.find("rates.reference_hz: is the rate of a split controller's first stage; it needs "
                         "controller.processes: split"),
            std::string::npos)
      << unsplit;
  const std::string other = errorOf(pvtol("", "rates:\n  outer_hz: 50\ncontroller:\n  processes: split\n"));
  EXPECT_NE(other.find("rates.outer_hz: is not a rate of pvtol_arm's split controller (its reference runs at "
                       "rates.reference_hz)"),
            std::string::npos)
      << other;
  const std::string odd = errorOf(pvtol("", "rates:\n  reference_hz: 300\ncontroller:\n  processes: split\n"));
  EXPECT_NE(odd.find("rates.reference_hz: must divide rates.plant_hz"), std::string::npos) << odd;
  const std::string word = errorOf(pvtol("", "controller:\n  processes: double\n"));
  EXPECT_NE(word.find("controller.processes: 'double' is not allowed; use one of: single, split"), std::string::npos)
      << word;
  // The EG law needs y^(6); REFERENCE carries y^(4).
  const std::string eg =
      errorOf(pvtol("  case: EG\n  controller:\n    type: eg_dfl\n", "controller:\n  processes: split\n"));
  EXPECT_NE(eg.find("vehicle.controller.type: eg_dfl needs the reference up to its 6th derivative"), std::string::npos)
      << eg;
}

}  // namespace
}  // namespace aerocosim
