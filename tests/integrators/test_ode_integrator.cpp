// The SUNDIALS adapter on the model: energy is conserved with u = 0, the CoM falls at g,
// and ERK8 at the plant step agrees with tight CVODE.
#include <Eigen/Core>
#include <gtest/gtest.h>

#include "integrators/ode_integrator.h"
#include "models/pvtol_arm/model.h"
#include "tests/integrators/integrate_on_a_grid.h"

namespace aerocosim {
namespace {

struct FreeFlight {
  pvtol_arm::Params p;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  static void rhs(double, const double* x, double* xdot, void* self) {
    auto* me = static_cast<FreeFlight*>(self);
    const int n = me->p.nq();
    for (int i = 0; i < n; ++i) xdot[i] = x[n + i];
    pvtol_arm::forwardDynamics(me->p, x, x + n, me->u.data(), xdot + n);
  }
};

Eigen::VectorXd initialState(const pvtol_arm::Params& p) {
  const int n = p.nq();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
  x[1] = -1.0;
  x[2] = 0.3;   // tilted PVTOL
  x[3] = -0.8;  // link
  x[n + 0] = 0.4;
  x[n + 2] = 2.0;  // spinning
  x[n + 3] = -3.0;
  if (n == 5) {
    x[4] = -0.5;  // deflected spring
    x[n + 4] = 1.0;
  }
  return x;
}

std::vector<Eigen::VectorXd> integrate(FreeFlight& sys, IntegrationMethod method, double T, double step) {
  return integrateOnAGrid(sys, initialState(sys.p), method, T, step, 1e-12);
}

class FreeFlightTest : public ::testing::TestWithParam<pvtol_arm::Case> {};

TEST_P(FreeFlightTest, EnergyIsConservedWithoutInputs) {
  FreeFlight sys;
  sys.p = nominalParams(GetParam());
  const int n = sys.p.nq();
  const auto traj = integrate(sys, IntegrationMethod::Erk8, 5.0, 1e-3);
  const double E0 = pvtol_arm::totalEnergy(sys.p, traj.front().head(n), traj.front().tail(n));
  double worst = 0.0;
  for (const auto& x : traj)
    worst = std::max(worst, std::fabs(pvtol_arm::totalEnergy(sys.p, x.head(n), x.tail(n)) - E0));
  EXPECT_LT(worst, 1e-8 * (1.0 + std::fabs(E0))) << "E0 = " << E0;
}

TEST_P(FreeFlightTest, CenterOfMassFallsAtGravity) {
  FreeFlight sys;
  sys.p = nominalParams(GetParam());
  const int n = sys.p.nq();
  const auto traj = integrate(sys, IntegrationMethod::Erk8, 1.0, 1e-3);
  const pvtol_arm::Points p0 = pvtol_arm::points(sys.p, traj.front().head(n), traj.front().tail(n));
  const pvtol_arm::Points p1 = pvtol_arm::points(sys.p, traj.back().head(n), traj.back().tail(n));
  const Eigen::Vector2d expected = p0.p_c + p0.v_c * 1.0 + 0.5 * Eigen::Vector2d(0.0, sys.p.g);
  EXPECT_LT((p1.p_c - expected).norm(), 1e-10);
}

TEST_P(FreeFlightTest, Erk8AgreesWithTightCvode) {
  FreeFlight sys;
  sys.p = nominalParams(GetParam());
  sys.u = Eigen::Vector3d(14.0, 0.05, 0.3);
  const auto erk = integrate(sys, IntegrationMethod::Erk8, 1.0, 1e-3);
  const auto bdf = integrate(sys, IntegrationMethod::Cvode, 1.0, 1e-3);
  EXPECT_LT((erk.back() - bdf.back()).norm(), 1e-6);
}

// erk4 is a fourth-order method: against erk8 on the same motion its error falls 16-fold when
// the step halves. At 1 kHz it is below 1e-9 for the rigid arm over 1 s, but about 2e-5 for the
// elastic one (the spring mode is fast against the step): erk4 is for slow dynamics such as
// the omni MAV's (docs/vehicles.md); erk8 stays the default.
TEST(Erk4, IsFourthOrderAndCloseToErk8WhereTheDynamicsAreSlow) {
  FreeFlight sys;
  sys.p = nominalParams(pvtol_arm::Case::RC);
  sys.u = Eigen::Vector3d(14.0, 0.05, 0.3);
  const auto erk = integrate(sys, IntegrationMethod::Erk8, 1.0, 1e-3);
  EXPECT_LT((erk.back() - integrate(sys, IntegrationMethod::Erk4, 1.0, 1e-3).back()).norm(), 1e-9);
  // The order, at steps where its error stands well above erk8's and the rounding.
  const double e1 = (erk.back() - integrate(sys, IntegrationMethod::Erk4, 1.0, 1e-2).back()).norm();
  const double e2 = (erk.back() - integrate(sys, IntegrationMethod::Erk4, 1.0, 5e-3).back()).norm();
  EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 20.0) << e1 << " " << e2;
}

INSTANTIATE_TEST_SUITE_P(AllCases, FreeFlightTest,
                         ::testing::Values(pvtol_arm::Case::RG, pvtol_arm::Case::RC, pvtol_arm::Case::EG,
                                           pvtol_arm::Case::EC),
                         [](const auto& info) { return caseName(info.param); });

}  // namespace
}  // namespace aerocosim
