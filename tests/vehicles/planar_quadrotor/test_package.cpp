// What this file proves about the planar quadrotor's package as the hosts see it: its scenario
// section rejects bad keys and values with an error naming the key; the resolved section reads
// back the same; the plant's derivative is the model's with the input power integrated (so a
// run's energy balance closes), it starts at rest in hover and saturates where its limits say;
// the true parameters are drawn from the seed, within the deviations' bounds.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cosim/scenario.h"
#include "models/planar_quadrotor/dynamics.h"
#include "models/planar_quadrotor/model.h"
#include "vehicles/planar_quadrotor/config.h"
#include "vehicles/planar_quadrotor/plant_model.h"
#include "vehicles/planar_quadrotor/true_parameters.h"

namespace aerocosim::planar_quadrotor {
namespace {

Scenario scenarioWith(const std::string& vehicle_keys) {
  return parseScenario("duration_s: 10\nvehicle:\n  type: planar_quadrotor\n" + vehicle_keys, "test.yaml");
}

/// The error message of a section that must be refused (empty if it was accepted).
std::string errorOf(const std::string& vehicle_keys) {
  try {
    scenarioWith(vehicle_keys);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(PlanarQuadrotorConfig, AnUnknownKeyIsRefusedByItsPath) {
  const std::string e = errorOf("  params:\n    mass: 1.0\n");
  EXPECT_NE(e.find("test.yaml: vehicle.params.mass"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("m, J, g"), std::string::npos) << e;  // and the keys it could have meant
  const std::string top = errorOf("  gains: {x: 1}\n");
  EXPECT_NE(top.find("vehicle.gains"), std::string::npos) << top;
}

TEST(PlanarQuadrotorConfig, AValueOutOfRangeNamesItsKey) {
  const std::string e = errorOf("  params: {m: -1.0}\n");
  EXPECT_NE(e.find("vehicle.params.m:"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  const std::string pole = errorOf("  controller:\n    z: {pole_radps: 0}\n");
  EXPECT_NE(pole.find("vehicle.controller.z.pole_radps"), std::string::npos) << pole;
}

TEST(PlanarQuadrotorConfig, AMoveOfAnUnknownOutputNamesTheMove) {
  const std::string e = errorOf("  trajectory:\n    moves:\n      - {output: theta, t0_s: 1, t1_s: 2, delta: 1}\n");
  EXPECT_NE(e.find("vehicle.trajectory.moves[0].output"), std::string::npos) << e;
  EXPECT_NE(e.find("x, z"), std::string::npos) << e;
}

TEST(PlanarQuadrotorConfig, ChecksAcrossFieldsNameTheKeyToFix) {
  EXPECT_NE(errorOf("  trajectory:\n    moves:\n      - {output: x, t0_s: 2, t1_s: 1, delta: 1}\n")
                .find("vehicle.trajectory.moves[0].t1_s: must be after t0_s"),
            std::string::npos);
  EXPECT_NE(errorOf("  trajectory:\n    moves:\n      - {output: x, t0_s: 8, t1_s: 11, delta: 1}\n")
                .find("vehicle.trajectory.moves[0].t1_s: ends after duration_s"),
            std::string::npos);
  EXPECT_NE(errorOf("  limits: {thrust_max_n: 9.0}\n").find("vehicle.limits.thrust_max_n: cannot hold"),
            std::string::npos);
  // With the mass deviation, the heaviest plant it can draw (1.02 kg) must be held as well.
  EXPECT_EQ(errorOf("  limits: {thrust_max_n: 9.9}\n"), "");
  EXPECT_NE(
      errorOf("  limits: {thrust_max_n: 9.9}\n  deviations: {enabled: true}\n").find("vehicle.limits.thrust_max_n"),
      std::string::npos);
  EXPECT_NE(errorOf("  sensor_rates: {attitude_hz: 2000}\n").find("vehicle.sensor_rates.attitude_hz"),
            std::string::npos);
}

TEST(PlanarQuadrotorConfig, TheResolvedSectionReadsBackTheSame) {
  const Scenario s = scenarioWith(
      "  params: {m: 1.2}\n  trajectory:\n    moves:\n      - {output: z, t0_s: 1, t1_s: 3, delta: -0.5}\n");
  const std::string once = dumpScenario(s);
  const Scenario again = parseScenario(once, "resolved");
  EXPECT_EQ(dumpScenario(again), once);
  EXPECT_DOUBLE_EQ(configOf(again).params.m, 1.2);
  ASSERT_EQ(configOf(again).trajectory.moves.size(), 1u);
  EXPECT_EQ(configOf(again).trajectory.moves[0].output, "z");
}

TEST(PlanarQuadrotorPlant, DerivativeIsTheModelsWithTheInputPower) {
  const Scenario s = scenarioWith("");
  Plant dut(s);
  const double x[Plant::kStateSize] = {0.1, -1.0, 0.3, 0.5, -0.2, 1.1, 0.0, 0.0}, u[2] = {12.0, -0.4};
  double xd[Plant::kStateSize];
  dut.derivatives(0.0, x, u, xd);
  double qdd[3], power[2];
  accelerations(dut.trueParams(), x, u, qdd);
  inputPower(x, x + 3, u, power);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(xd[i], x[3 + i]);
    EXPECT_DOUBLE_EQ(xd[3 + i], qdd[i]);
  }
  // The energy's rate along the motion (a central difference) is the power the plant integrates.
  auto energyAt = [&](double h) {
    Eigen::Vector3d q, qd;
    for (int i = 0; i < 3; ++i) q[i] = x[i] + h * xd[i], qd[i] = x[3 + i] + h * xd[3 + i];
    return totalEnergy(dut.trueParams(), q, qd);
  };
  EXPECT_NEAR((energyAt(1e-6) - energyAt(-1e-6)) / 2e-6, xd[6] + xd[7], 1e-6);
  EXPECT_DOUBLE_EQ(xd[6], power[0]);
  EXPECT_DOUBLE_EQ(xd[7], power[1]);
}

TEST(PlanarQuadrotorPlant, StartsAtRestInHoverAtTheTrajectoryStart) {
  const Scenario s = scenarioWith("  deviations: {enabled: true}\n  trajectory: {start: [0.5, -2.0]}\n");
  Plant dut(s);
  double x[Plant::kStateSize], u[2], xd[Plant::kStateSize];
  dut.initialState(x, u);
  EXPECT_DOUBLE_EQ(x[0], 0.5);
  EXPECT_DOUBLE_EQ(x[1], -2.0);
  dut.derivatives(0.0, x, u, xd);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::fabs(xd[i]), 1e-14) << i;  // held by the true plant's weight
  EXPECT_NE(u[0], configOf(s).params.m * configOf(s).params.g);         // not the nominal one
}

TEST(PlanarQuadrotorPlant, LimitsSaturateWhereTheySay) {
  const Scenario s = scenarioWith("  limits: {thrust_min_n: 1.0, thrust_max_n: 20.0, torque_max_nm: 0.5}\n");
  Plant dut(s);
  const double cmd[3][2] = {{25.0, 0.2}, {0.5, -0.7}, {10.0, 0.5}};
  const double want[3][2] = {{20.0, 0.2}, {1.0, -0.5}, {10.0, 0.5}};
  const int8_t flags[3][2] = {{1, 0}, {1, 1}, {0, 0}};
  for (int k = 0; k < 3; ++k) {
    double applied[2];
    int8_t sat[2];
    dut.applyLimits(cmd[k], applied, sat);
    for (int j = 0; j < 2; ++j) {
      EXPECT_DOUBLE_EQ(applied[j], want[k][j]) << k << "," << j;
      EXPECT_EQ(sat[j], flags[k][j]) << k << "," << j;
    }
  }
}

TEST(PlanarQuadrotorTrueParameters, AreDrawnFromTheSeedWithinTheBounds) {
  const Config& c = configOf(scenarioWith("  deviations: {enabled: true, mass_pct: 2, inertia_pct: 10}\n"));
  const Params a = trueParameters(c, 7), b = trueParameters(c, 7), other = trueParameters(c, 8);
  EXPECT_EQ(a.m, b.m);
  EXPECT_EQ(a.J, b.J);
  EXPECT_NE(a.m, other.m);
  for (uint64_t seed = 1; seed < 50; ++seed) {
    const Params p = trueParameters(c, seed);
    EXPECT_LE(std::fabs(p.m / c.params.m - 1.0), 0.02);
    EXPECT_LE(std::fabs(p.J / c.params.J - 1.0), 0.10);
  }
  const Config& off = configOf(scenarioWith(""));
  EXPECT_EQ(trueParameters(off, 7).m, off.params.m);  // disabled: the nominal plant
}

}  // namespace
}  // namespace aerocosim::planar_quadrotor
