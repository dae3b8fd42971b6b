// Aerial grasping through the whole framework (Sec. VIII-C of the PVTOL paper): the plant switches to the
// link carrying the object at t_g and applies the impact over T_i, both at exact ticks, raising
// events; the energy balance closes across the switch; a controller that knows the mass tracks
// better than one that does not (Fig. 6); a grasp off the tick grid is refused.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "aerocosim/event_t.hpp"

#include "integration/plant_events.h"
#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

TEST(Grasp, RigidArmGraspsAtTheTickAndTheKnownMassTracksBetter) {
  const std::string dir = freshDir("grasp-rc");
  const auto known = runAndSummarize(scenarioPath("rc_grasp.yaml"), dir + "/known", "--inprocess");
  const auto unknown = runAndSummarize(scenarioPath("rc_grasp.yaml"), dir + "/unknown",
                                       "--inprocess --set vehicle.grasp.controller_knows_mass=false");
  const auto events = plantEvents(dir + "/known");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, "grasp");
  EXPECT_EQ(events[0].header.tick, 2670);  // t_g = 2.67 s at 1 kHz
  EXPECT_EQ(events[1].kind, "impact_end");
  EXPECT_EQ(events[1].header.tick, 2680);  // T_i = 10 ms later
  // The object's energy appears as internal work, not as an error.
  EXPECT_LT(known["energy_balance_error"].get<double>(), 1e-9);
  EXPECT_GT(std::fabs(known["energy_change"].get<double>()), 1.0);
  for (const char* y : {"x_m", "z_m", "theta12"})
    EXPECT_LT(known["rms_error"][y].get<double>(), unknown["rms_error"][y].get<double>()) << y;
}

// Fig. 7: the elastic arm grasps with the soft and the stiff spring (multi-process and
// in-process alike), and tracks worse than the rigid arm (Table VI: rigid is better for grasping).
TEST(Grasp, ElasticArmGraspsWithBothSpringsAndTheRigidArmTracksBetter) {
  const std::string dir = freshDir("grasp-ec");
  const auto soft = runMultiProcessAndInProcessAlike(scenarioPath("ec_grasp_soft.yaml"), dir + "/soft");
  const auto stiff = runAndSummarize(scenarioPath("ec_grasp_stiff.yaml"), dir + "/stiff", "--inprocess");
  const auto rigid = runAndSummarize(scenarioPath("rc_grasp.yaml"), dir + "/rigid", "--inprocess");
  for (const auto* m : {&soft, &stiff}) {
    EXPECT_LT((*m)["rms_error"]["p_m"].get<double>(), 0.05) << m->dump();
    EXPECT_LT((*m)["max_error"]["p_m"].get<double>(), 0.2) << m->dump();
    EXPECT_LT((*m)["energy_balance_error"].get<double>(), 1e-9);
    EXPECT_GT((*m)["rms_error"]["p_m"].get<double>(), rigid["rms_error"]["p_m"].get<double>());
  }
  const auto events = plantEvents(dir + "/soft/in");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].header.tick, 2670);
}

TEST(Grasp, GraspOffTheTickGridIsRefused) {
  const std::string dir = freshDir("grasp-bad");
  const CommandResult r = runCommand(aerocosim() + " run " + scenarioPath("rc_grasp.yaml") + " --inprocess --out " +
                                     dir + "/run --set vehicle.grasp.t_g_s=2.6705");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("grasp.t_g_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("multiple of the plant step"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace aerocosim::testing

namespace aerocosim::testing {
namespace {

// The elastic arm grasping an object its controller does not know of loses the vehicle: that run
// is not complete. `run` says when and by what (the PVTOL tilted past 90 deg), exits 3 and
// writes status "lost"; info and analyze show it; with --expect-lost it is the run's result.
TEST(Grasp, ALostVehicleIsNotACompleteRun) {
  const std::string dir = freshDir("grasp-lost");
  const std::string lose =
      "run ec_grasp_soft --inprocess --no-progress --set vehicle.grasp.controller_knows_mass=false";
  const CommandResult r = runCommand(aerocosim() + " " + lose + " --out " + dir + "/lost");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("the vehicle was lost at t = "), std::string::npos) << r.output;
  const auto s = readJson(dir + "/lost/summary.json");
  EXPECT_EQ(s["status"], "lost");
  EXPECT_EQ(s["verdict"]["status"], "lost");
  EXPECT_GT(s["verdict"]["time_s"].get<double>(), 2.67) << "after the grasp";
  EXPECT_GT(s["verdict"]["value"].get<double>(), s["verdict"]["limit"].get<double>());
  const CommandResult info = runCommand(aerocosim() + " info " + dir + "/lost");
  EXPECT_EQ(info.exit_code, 1) << info.output;
  EXPECT_NE(info.output.find("verdict:       lost"), std::string::npos) << info.output;
  const CommandResult analyze = runCommand(aerocosim() + " analyze " + dir + "/lost");
  EXPECT_NE(analyze.output.find("LOST: the vehicle was lost"), std::string::npos) << analyze.output;
  // Expected: exit 0, the verdict kept.
  const CommandResult expected = runCommand(aerocosim() + " " + lose + " --expect-lost --out " + dir + "/expected");
  EXPECT_EQ(expected.exit_code, 0) << expected.output;
  EXPECT_EQ(readJson(dir + "/expected/summary.json")["verdict"]["status"], "lost");
  // The same grasp with the mass known keeps the vehicle.
  const auto known = runAndSummarize(scenarioPath("ec_grasp_soft.yaml"), dir + "/known", "--inprocess");
  EXPECT_EQ(known["verdict"]["status"], "tracked");
  EXPECT_EQ(known["status"], "complete");
}

}  // namespace
}  // namespace aerocosim::testing
