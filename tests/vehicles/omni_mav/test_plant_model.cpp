// The omni MAV as the plant host sees it: the flat state's derivative is the model's, the
// energy rate equals the power of the inputs and of the internal forces (so a run's energy
// balance closes), and the attitude stays a unit quaternion.
#include <random>

#include <gtest/gtest.h>

#include "cosim/scenario.h"
#include "vehicles/omni_mav/plant_model.h"

namespace aerocosim::omni_mav {
namespace {

Scenario omniScenario(const std::string& design) {
  return parseScenario("vehicle:\n  type: omni_mav\n  design: " + design + "\n", "test");
}

/// A random flat state (unit quaternion, moderate rates) and input.
void randomState(std::mt19937& rng, double* x, double* u) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < Plant::kStateSize; ++i) x[i] = 0.0;
  for (int i = 0; i < Plant::kMechanicalSize; ++i) x[i] = 0.5 * U(rng);
  Eigen::Map<Eigen::Vector4d>(x + 3).normalize();
  for (int j = 0; j < 4; ++j) u[j] = 7.0 + 3.0 * U(rng);
  u[4] = U(rng);
  u[5] = U(rng);
}

TEST(OmniPlantModel, DerivativeIsTheModels) {
  for (const char* design : {"PJD1", "PJD2"}) {
    const Scenario s = omniScenario(design);
    Plant dut(s);
    std::mt19937 rng(3);
    double x[Plant::kStateSize], u[6], xd[Plant::kStateSize];
    randomState(rng, x, u);
    dut.derivatives(0.0, x, u, xd);
    omni_mav::Input in;
    in.f << u[0], u[1], u[2], u[3];
    in.uv << u[4], u[5];
    const omni_mav::State st = Plant::stateOf(x);
    const auto ref = omni_mav::stateDerivative(dut.trueParams(), st, in);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(xd[i], ref.p_d[i], 1e-12);
      EXPECT_NEAR(xd[7 + i], ref.v_d[i], 1e-12);
      EXPECT_NEAR(xd[10 + i], ref.w_d[i], 1e-12);
    }
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(xd[19 + i], ref.qtd_d[i], 1e-12);
    // qdot = 1/2 (0, w) q gives Rdot = [w] R.
    const Eigen::Matrix3d Rdot =
        (omni_mav::rotationFromQuaternion<double>(Eigen::Map<Eigen::Vector4d>(x + 3) +
                                                  1e-6 * Eigen::Map<Eigen::Vector4d>(xd + 3)) -
         omni_mav::rotationFromQuaternion<double>(Eigen::Map<Eigen::Vector4d>(x + 3) -
                                                  1e-6 * Eigen::Map<Eigen::Vector4d>(xd + 3))) /
        2e-6;
    EXPECT_LT((Rdot - ref.R_d).norm(), 1e-7) << design;
  }
}

TEST(OmniPlantModel, EnergyRateIsThePowerOfInputsAndInternalForces) {
  for (const char* design : {"PJD1", "PJD2"}) {
    const Scenario s = omniScenario(design);
    Plant dut(s);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
      double x[Plant::kStateSize], u[6], xd[Plant::kStateSize];
      randomState(rng, x, u);
      dut.derivatives(0.0, x, u, xd);
      // dE/dt along the motion, by a central difference of the energy.
      auto energyAt = [&](double h) {
        double y[Plant::kStateSize];
        for (int i = 0; i < Plant::kStateSize; ++i) y[i] = x[i] + h * xd[i];
        const omni_mav::State st = Plant::stateOf(y);
        return omni_mav::totalEnergy(dut.trueParams(), st);
      };
      const double h = 1e-5;
      const double dE = (energyAt(h) - energyAt(-h)) / (2 * h);
      double power = xd[33];
      for (int j = 0; j < 6; ++j) power += xd[27 + j];
      EXPECT_NEAR(dE, power, 1e-6 * (1.0 + std::fabs(power))) << design << " trial " << trial;
    }
  }
}

TEST(OmniPlantModel, AttitudeStaysAUnitQuaternion) {
  const Scenario s = omniScenario("PJD2");
  Plant dut(s);
  double x[Plant::kStateSize], u[6];
  dut.initialState(x, u);
  for (int i = 0; i < 4; ++i) x[3 + i] *= 1.01;  // as if the integrator had drifted
  EXPECT_TRUE(dut.afterStep(0.001, x));
  EXPECT_NEAR(Eigen::Map<Eigen::Vector4d>(x + 3).norm(), 1.0, 1e-15);
  x[10] = std::numeric_limits<double>::quiet_NaN();
  try {
    dut.afterStep(0.002, x);
    FAIL() << "a NaN state must stop the plant";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wx[rad/s]"), std::string::npos) << e.what();
  }
}

// The actuator noise (27) has the stationary spread of the reading chosen (vehicles/omni_mav/config.h):
// per_step, a sample held over each 1 ms step, std l (1 - a) / (k sqrt(1 - a^2)), a = exp(-k h);
// white, std l / sqrt(2k). Each of the six channels, over 200 s of steps.
TEST(OmniPlantModel, ActuatorNoiseHasTheSpreadOfItsReading) {
  for (const char* reading : {"per_step", "white"}) {
    const Scenario s = parseScenario(std::string("vehicle:\n  type: omni_mav\n  design: PJD2\n"
                                                 "  actuator_noise: {enabled: true, l: 0.1, k: 45, mu: ") +
                                         reading + "}\n",
                                     "test");
    Plant dut(s);
    double x[Plant::kStateSize], u[6];
    dut.initialState(x, u);
    const double h = s.stepSeconds(), a = std::exp(-45.0 * h);
    const double expected =
        std::string(reading) == "white" ? 0.1 / std::sqrt(90.0) : 0.1 * (1.0 - a) / (45.0 * std::sqrt(1.0 - a * a));
    double sum2[6] = {0, 0, 0, 0, 0, 0};
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(dut.afterStep((i + 1) * h, x));
      for (int j = 0; j < 6; ++j) sum2[j] += x[Plant::kMechanicalSize + 7 + j] * x[Plant::kMechanicalSize + 7 + j];
    }
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR(std::sqrt(sum2[j] / n), expected, 0.06 * expected) << reading << " channel " << j;
  }
}

}  // namespace
}  // namespace aerocosim::omni_mav
