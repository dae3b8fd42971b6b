// What this file proves about the planar quadrotor's model: without inputs its total energy is
// conserved (gravity's work is exactly the potential it loses); with inputs the energy changes
// by the work of thrust and torque; its accelerations are those of the project's PVTOL-arm model
// with a massless arm (same frame, same thrust direction); the hover input holds it at rest.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "models/planar_quadrotor/dynamics.h"
#include "models/planar_quadrotor/model.h"
#include "models/pvtol_arm/dynamics.h"

namespace aerocosim::planar_quadrotor {
namespace {

/// x = [q, q', work of u_t, work of u_r] under u(t), integrated by classical RK4.
using State = Eigen::Matrix<double, 8, 1>;
using InputOfTime = std::function<Eigen::Vector2d(double)>;

State rate(const Params& p, double t, const State& x, const InputOfTime& u_of_t) {
  const Eigen::Vector2d u = u_of_t(t);
  State d;
  d.head<3>() = x.segment<3>(3);
  accelerations(p, x.data(), u.data(), d.data() + 3);
  inputPower(x.data(), x.data() + 3, u.data(), d.data() + 6);
  return d;
}

State integrate(const Params& p, State x, double duration, double h, const InputOfTime& u) {
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const State k1 = rate(p, t, x, u);
    const State k2 = rate(p, t + h / 2, x + h / 2 * k1, u);
    const State k3 = rate(p, t + h / 2, x + h / 2 * k2, u);
    const State k4 = rate(p, t + h, x + h * k3, u);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

double energy(const Params& p, const State& x) { return totalEnergy(p, x.head<3>(), x.segment<3>(3)); }

State movingState() {
  State x = State::Zero();
  x.head<3>() << 0.3, -1.2, 0.4;
  x.segment<3>(3) << 0.7, -1.5, 2.0;
  return x;
}

TEST(PlanarQuadrotorModel, WithoutInputsTheTotalEnergyIsConserved) {
  const Params p;
  const State x0 = movingState();
  const State x1 = integrate(p, x0, 2.0, 1e-3, [](double) { return Eigen::Vector2d::Zero(); });
  // The body fell (z grows, NED) and sped up: gravity's work m g dz is the kinetic energy gained.
  EXPECT_GT(x1[1] - x0[1], 1.0);
  EXPECT_NEAR(kineticEnergy(p, x1.segment<3>(3)) - kineticEnergy(p, x0.segment<3>(3)), p.m * p.g * (x1[1] - x0[1]),
              1e-9);
  EXPECT_NEAR(energy(p, x1), energy(p, x0), 1e-9);
  EXPECT_NEAR(x1[5], x0[5], 1e-15);  // no torque: the rotation rate stays
}

TEST(PlanarQuadrotorModel, EnergyChangesByTheWorkOfThrustAndTorque) {
  const Params p;
  const State x0 = movingState();
  auto u = [](double t) { return Eigen::Vector2d(12.0 + 4.0 * std::sin(3.0 * t), 0.2 * std::cos(5.0 * t)); };
  const State x1 = integrate(p, x0, 2.0, 1e-3, u);
  const double work = x1[6] + x1[7];
  EXPECT_GT(std::fabs(x1[6]), 1.0);   // the thrust did work,
  EXPECT_GT(std::fabs(x1[7]), 0.01);  // and so did the torque
  EXPECT_NEAR(energy(p, x1) - energy(p, x0), work, 1e-9);
}

TEST(PlanarQuadrotorModel, AccelerationsAreThePvtolArmModelsWithAMasslessArm) {
  // RC geometry (joint and thrust at the body CoM), an arm without mass and a free link: the
  // PVTOL-arm model's x_m, z_m, theta1 rows are then the planar quadrotor's.
  pvtol_arm::Params arm = nominalParams(pvtol_arm::Case::RC);
  arm.mm = arm.m2 = 0.0;
  arm.Jm = 0.0;
  arm.J2 = 1.0;
  arm.dG.setZero();
  Params p;
  p.m = arm.m1;
  p.J = arm.J1;
  p.g = arm.g;
  for (double theta : {-1.2, -0.3, 0.0, 0.5, 2.0}) {
    // Sized for the elastic joint's fifth coordinate, which the rigid arm leaves unread.
    const double q[pvtol_arm::kMaxQ] = {0.2, -1.0, theta, 0.3}, qd[pvtol_arm::kMaxQ] = {0.5, -0.4, 1.5, 0.0};
    const double u_arm[3] = {11.0, 0.7, 0.0}, u[2] = {11.0, 0.7};
    double qdd_arm[pvtol_arm::kMaxQ], qdd[3];
    pvtol_arm::forwardDynamics(arm, q, qd, u_arm, qdd_arm);
    accelerations(p, q, u, qdd);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(qdd[i], qdd_arm[i], 1e-12) << "theta " << theta << ", row " << i;
  }
}

TEST(PlanarQuadrotorModel, ThrustPushesAgainstTheBodyZAxis) {
  // R(theta) = [[c, s], [-s, c]] maps body to world; the thrust is -u_t R e2 = -u_t [s, c].
  Params p;
  p.g = 0.0;
  const double theta = 0.4, q[3] = {0.0, 0.0, theta}, u[2] = {2.0, 0.0};
  double qdd[3];
  accelerations(p, q, u, qdd);
  EXPECT_NEAR(qdd[0], -2.0 * std::sin(theta) / p.m, 1e-15);
  EXPECT_NEAR(qdd[1], -2.0 * std::cos(theta) / p.m, 1e-15);
  EXPECT_LT(qdd[0], 0.0);  // pitched to positive theta, it accelerates towards -x
}

TEST(PlanarQuadrotorModel, HoverInputHoldsTheBodyAtRest) {
  const Params p;
  const Eigen::Vector3d qdd = accelerations(p, Eigen::Vector3d(1.0, -2.0, 0.0), hoverInput(p));
  EXPECT_LT(qdd.norm(), 1e-15);
  EXPECT_DOUBLE_EQ(hoverInput(p)[0], p.m * p.g);
}

}  // namespace
}  // namespace aerocosim::planar_quadrotor
