// The plant host never integrates a command it should not: not finite, not of the model's input
// size, or stamped outside the window a controller can act in. It keeps the last valid one held,
// counts the rest, and the state stays finite; a run in which no command was valid fails.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/event_t.hpp"
#include "aerocosim/plant_state_t.hpp"

#include "cosim/bus.h"
#include "cosim/channels.h"
#include "cosim/run_identity.h"
#include "plant/plant_component.h"

namespace aerocosim {

/// Polls a plant that runs alone until it has finished, then takes what it sent last.
inline void runToTheEnd(lcm::LCM& lcm, PlantComponent& dut) {
  for (int i = 0; i < 10000 && !dut.finished(); ++i) {
    handleTimeout(lcm, 0);
    dut.poll();
  }
  while (handleTimeout(lcm, 0) > 0) {
  }
}

namespace {

TEST(PlantComponent, InvalidCommandsNeverReachTheIntegrator) {
  const Scenario s = parseScenario("duration_s: 0.05\nvehicle:\n  type: pvtol_arm\n  case: RC\n", "test");
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  PlantComponent dut(lcm, s, {});  // no participants: the plant runs alone
  Publisher controller(lcm, "controller", runIdOf(s));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto command = [&](int64_t tick, std::vector<double> u) {
    actuator_cmd_t c;
    c.nu = static_cast<int32_t>(u.size());
    c.u = u;
    controller.publish(channels::kActuatorCmd, c, tick, tick * s.stepNanoseconds());
  };
  // Alone (no barriers), the plant reads them all at tick 0, before its first step.
  command(0, {15.0, 0.01, 0.2});  // valid: applied from tick 1
  command(1, {nan, 0.0, 0.0});    // not finite
  command(2, {15.0, -std::numeric_limits<double>::infinity(), 0.0});
  command(0, {15.0, 0.0});  // wrong size
  std::vector<plant_state_t> states;
  std::vector<event_t> events;
  Inbox watch(lcm);
  watch.on<plant_state_t>(channels::kPlantState, [&](const plant_state_t& m) { states.push_back(m); });
  watch.on<event_t>("EVENT_PLANT", [&](const event_t& e) { events.push_back(e); });
  runToTheEnd(lcm, dut);
  ASSERT_TRUE(dut.finished());
  EXPECT_EQ(dut.rejectedCommands(), 3);
  ASSERT_EQ(events.size(), 1u) << "one fault event, the count is in HEALTH";
  EXPECT_EQ(events[0].kind, "command_rejected");
  EXPECT_EQ(events[0].value, 1.0);
  EXPECT_TRUE(dut.failure().empty()) << dut.failure();
  ASSERT_FALSE(states.empty());
  const plant_state_t& last = states.back();
  EXPECT_DOUBLE_EQ(last.u_cmd[0], 15.0);  // the valid command stayed held
  EXPECT_DOUBLE_EQ(last.u_cmd[1], 0.01);
  for (double q : last.q) EXPECT_TRUE(std::isfinite(q));
  for (double v : last.v) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace aerocosim

namespace aerocosim {
namespace {

// plant.on_bad_command: stop: the first bad command makes the next tick the final one (every
// participant finishes it, the log holds everything up to it), with one fault event that says
// the run stops, and the plant reports why; nothing after the stop is integrated.
TEST(PlantComponent, BadCommandWithStopPolicyEndsTheRunAtTheNextTick) {
  const Scenario s = parseScenario(
      "duration_s: 0.05\nplant:\n  on_bad_command: stop\nvehicle:\n  type: pvtol_arm\n  case: RC\n", "test");
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  PlantComponent dut(lcm, s, {});
  Publisher controller(lcm, "controller", runIdOf(s));
  auto command = [&](int64_t tick, std::vector<double> u) {
    actuator_cmd_t c;
    c.nu = static_cast<int32_t>(u.size());
    c.u = u;
    controller.publish(channels::kActuatorCmd, c, tick, tick * s.stepNanoseconds());
  };
  std::vector<plant_state_t> states;
  std::vector<event_t> events;
  Inbox watch(lcm);
  watch.on<plant_state_t>(channels::kPlantState, [&](const plant_state_t& m) { states.push_back(m); });
  watch.on<event_t>("EVENT_PLANT", [&](const event_t& e) { events.push_back(e); });
  // Alone (no barriers), the plant runs to its end in its first poll: both commands are read
  // before it, at tick 0, so the bad one stops the run at tick 1.
  command(0, {15.0, 0.01, 0.2});
  command(0, {15.0, std::numeric_limits<double>::quiet_NaN(), 0.0});
  while (handleTimeout(lcm, 0) > 0) {
  }
  runToTheEnd(lcm, dut);
  ASSERT_TRUE(dut.finished());
  EXPECT_NE(dut.failure().find("not finite"), std::string::npos) << dut.failure();
  EXPECT_NE(dut.failure().find("plant.on_bad_command: stop"), std::string::npos) << dut.failure();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].detail.find("the run stops"), std::string::npos) << events[0].detail;
  ASSERT_FALSE(states.empty());
  EXPECT_LT(states.back().header.tick, s.numTicks()) << "the run must end early";
  EXPECT_EQ(states.back().header.tick, 1);
  for (double q : states.back().q) EXPECT_TRUE(std::isfinite(q));
}

// A command stamped far ahead of the plant (it would never be applied) or far behind it (it
// would be applied at once, as if new) is refused and counted like any bad command; a run in
// which no command was ever valid fails, saying so.
TEST(PlantComponent, CommandsStampedOutsideTheirWindowAreRefusedAndARunWithoutAValidOneFails) {
  const Scenario s = parseScenario("duration_s: 0.05\nvehicle:\n  type: pvtol_arm\n  case: RC\n", "test");
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  PlantComponent dut(lcm, s, {});
  Publisher controller(lcm, "controller", runIdOf(s));
  auto command = [&](int64_t tick) {
    actuator_cmd_t c;
    c.nu = 3;
    c.u = {15.0, 0.01, 0.2};
    controller.publish(channels::kActuatorCmd, c, tick, 0);
  };
  std::vector<event_t> events;
  Inbox watch(lcm);
  watch.on<event_t>("EVENT_PLANT", [&](const event_t& e) { events.push_back(e); });
  command(1000000000);                 // far future
  command(-1000000000);                // far past
  command(3);                          // more than one controller period (2 ticks) ahead
  while (handleTimeout(lcm, 0) > 0) {  // all heard at tick 0: alone, the plant runs to its end in one poll
  }
  runToTheEnd(lcm, dut);
  ASSERT_TRUE(dut.finished());
  EXPECT_EQ(dut.rejectedCommands(), 3);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].detail.find("ticks ahead of the plant"), std::string::npos) << events[0].detail;
  EXPECT_NE(dut.failure().find("no valid command"), std::string::npos) << dut.failure();
  EXPECT_NE(dut.failure().find("3 refused"), std::string::npos) << dut.failure();
}

// The default, hold, is unchanged: the same bad command leaves the run to its end.
TEST(PlantComponent, HoldIsTheDefaultBadCommandPolicy) {
  const Scenario s = parseScenario("duration_s: 0.05\nvehicle:\n  type: pvtol_arm\n  case: RC\n", "test");
  EXPECT_EQ(s.plant.on_bad_command, BadCommandPolicy::Hold);
}

}  // namespace
}  // namespace aerocosim
