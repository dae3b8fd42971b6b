// `aerocosim rerun-controller`: the run's controller fed the logged measurements again gives
// the logged commands byte for byte (in-process and multi-process logs, PVTOL and omni MAV);
// a changed gain is reported with its size and first tick; bad input exits 2.
#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

CommandResult rerun(const std::string& run_dir, const std::string& flags = "") {
  return runCommand(aerocosim() + " rerun-controller '" + run_dir + "' " + flags);
}

TEST(RerunController, RcTrackingRunsGiveTheLoggedCommands) {
  const std::string dir = freshDir("rerun-rc");
  runAndSummarize("rc_tracking", dir + "/in", "--inprocess --set duration_s=1");
  runAndSummarize("rc_tracking", dir + "/multi", "--netns --set duration_s=1");
  for (const char* run : {"/in", "/multi"}) {
    const CommandResult r = rerun(dir + run);
    EXPECT_EQ(r.exit_code, 0) << run << "\n" << r.output;
    EXPECT_NE(r.output.find("ACTUATOR_CMD: 499 logged, 499 rerun"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("max |difference| u_t[N]: 0\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("REFERENCE: 499 logged, 499 rerun, identical"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("identical:"), std::string::npos) << r.output;
  }
}

TEST(RerunController, AChangedGainIsADifferenceFromItsFirstTick) {
  const std::string dir = freshDir("rerun-gain");
  runAndSummarize("rc_tracking", dir + "/run", "--inprocess --set duration_s=1");
  const CommandResult r = rerun(dir + "/run", "--set vehicle.controller.x_m.pole_radps=6");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("different:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first differing tick: "), std::string::npos) << r.output;
  // A faster x pole moves u_r (the torque that tilts the PVTOL) most.
  const auto at = r.output.find("max |difference| u_r[Nm]: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_GT(std::stod(r.output.substr(at + std::string("max |difference| u_r[Nm]: ").size())), 1e-3) << r.output;
}

TEST(RerunController, OmniRunGivesTheLoggedCommands) {
  const std::string dir = freshDir("rerun-omni");
  runAndSummarize("omni_pjd2", dir + "/run", "--inprocess --set duration_s=1");
  const CommandResult r = rerun(dir + "/run");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("max |difference| u_v2[rad/s]: 0\n"), std::string::npos) << r.output;
  const CommandResult changed = rerun(dir + "/run", "--set vehicle.controller.kp=0.2");
  EXPECT_EQ(changed.exit_code, 1) << changed.output;
}

TEST(RerunController, BadInputExits2) {
  const std::string dir = freshDir("rerun-bad");
  EXPECT_EQ(rerun(dir + "/none").exit_code, 2);
  runAndSummarize("rc_tracking", dir + "/run", "--inprocess --set duration_s=0.2");
  const CommandResult r = rerun(dir + "/run", "--set no.such.key=1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no key 'no'"), std::string::npos) << r.output;
  // A log cut before the first command has nothing to compare: not "identical".
  runCommand("mkdir -p " + dir + "/cut && cp " + dir + "/run/scenario.yaml " + dir + "/cut/ && head -c 3000 " + dir +
             "/run/log.lcm > " + dir + "/cut/log.lcm");
  const CommandResult cut = rerun(dir + "/cut");
  EXPECT_EQ(cut.exit_code, 2) << cut.output;
  EXPECT_NE(cut.output.find("nothing to compare"), std::string::npos) << cut.output;
}

}  // namespace
}  // namespace aerocosim::testing
