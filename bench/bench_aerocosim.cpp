/// @file
/// bench_aerocosim: prints the figures behind the speed goals (run it on an idle machine):
/// model right-hand side, RC DFL law, one plant step, and whole in-process runs.
#include <chrono>
#include <cstdio>
#include <string>

#include "controller/dfl_law.h"
#include "controller/omni/omni_dfl_controller.h"
#include "models/omni_mav/omni_mav_model.h"
#include "models/pvtol_arm/pvtol_arm_model.h"
#include "plant/ode_integrator.h"

namespace {

using Clock = std::chrono::steady_clock;

template <typename F>
double nanosecondsPerCall(F&& f, int calls) {
  const auto t0 = Clock::now();
  for (int i = 0; i < calls; ++i) f(i);
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / calls;
}

volatile double g_sink = 0.0;  // keeps the optimizer from removing the work

}  // namespace

int main() {
  using namespace aerocosim;
  std::printf("%-44s %12s\n", "benchmark", "per call");
  for (PvtolCase c : {PvtolCase::RC, PvtolCase::EG}) {
    const PvtolArmParams p = nominalParams(c);
    double q[5] = {0.1, -1, 0.2, 0.3, 0.25}, qd[5] = {0.5, 0, 1, -2, 0.4}, u[3] = {15, 0.1, 0.4}, qdd[5];
    const double ns = nanosecondsPerCall([&](int i) {
      q[0] = 1e-9 * i;
      pvtol::forwardDynamics(p, q, qd, u, qdd);
      g_sink = g_sink + qdd[2];
    }, 2000000);
    std::printf("%-44s %9.1f ns\n", ("model forwardDynamics, case " + caseName(c)).c_str(), ns);
  }
  {
    struct Sys {
      PvtolArmParams p = nominalParams(PvtolCase::RC);
      double u[3] = {14.7, 0.0, 0.6};
      static void rhs(double, const double* x, double* xdot, void* self) {
        auto* s = static_cast<Sys*>(self);
        for (int i = 0; i < 4; ++i) xdot[i] = x[4 + i];
        pvtol::forwardDynamics(s->p, x, x + 4, s->u, xdot + 4);
      }
    } sys;
    for (const char* method : {"erk8", "cvode"}) {
      double x[8] = {0, -1, 0, 0, 0, 0, 0, 0};
      OdeIntegrator integ(8, &Sys::rhs, &sys, method, 1e-3, 1e-10, 1e-12);
      integ.reset(0.0, x);
      const int steps = 20000;
      const double ns = nanosecondsPerCall([&](int k) {
        integ.reset(k * 1e-3, x);  // the plant resets at every input change
        integ.advanceTo((k + 1) * 1e-3, x);
      }, steps);
      std::printf("%-44s %9.2f us  (%ld rhs evaluations a step)\n",
                  (std::string("plant step 1 ms, ") + method + ", reset each step").c_str(), ns / 1000.0,
                  integ.rhsEvaluations() / steps);
    }
  }
  for (PvtolCase c : {PvtolCase::RC, PvtolCase::EC, PvtolCase::RG, PvtolCase::EG}) {
    const std::array<ChannelGains, 3> gains{ChannelGains{3.0, true}, ChannelGains{3.0, true}, ChannelGains{6.0, true}};
    const DflLaw law(c, nominalParams(c), gains);
    FlatOutputReference ref;
    ref.d[0] = {0.0, -1.0, 0.0};
    const DflState x = law.hover(Eigen::Vector3d(0.0, -1.0, 0.1));
    const double ns = nanosecondsPerCall([&](int i) {
      const DflState mid = law.predict(x, Eigen::Vector3d::Zero(), 2e-3 + 1e-12 * i);
      const auto r = law.compute(mid, ref, Eigen::Vector3d::Zero());
      g_sink = g_sink + r.ubar[0];
    }, 20000);
    std::printf("%-44s %9.2f us\n", (caseName(c) + " DFL law (predict + linearize + solve)").c_str(), ns / 1000.0);
  }
  // The omni MAV: both dynamics methods, and one evaluation of the DFL + backstepping law.
  for (omni::OmniDesign d : {omni::OmniDesign::PJD1, omni::OmniDesign::PJD2}) {
    const omni::OmniMavParams P = omni::nominalOmniParams(d);
    omni::State s;
    s.R = omni::rotationFromRpy<double>(0.2, -0.3, 0.4);
    s.qt.setConstant(0.1);
    s.qtd.setConstant(0.2);
    s.w << 0.1, -0.2, 0.3;
    omni::Input u;
    u.f.setConstant(P.fbar());
    for (auto method : {omni::DynamicsMethod::ArticulatedBody, omni::DynamicsMethod::MassMatrix}) {
      const double ns = nanosecondsPerCall([&](int i) {
        s.qt[0] = 0.1 + 1e-9 * i;
        g_sink = g_sink + omni::accelerations(P, s, u, method).p_dd[0];
      }, 200000);
      std::printf("%-44s %9.2f us\n",
                  ("omni " + omni::designName(d) + " accelerations, " +
                   (method == omni::DynamicsMethod::ArticulatedBody ? "ABA (22)-(26)" : "mass matrix (3)")).c_str(),
                  ns / 1000.0);
    }
    const omni::OmniDflController law(P);
    omni::OmniSetpoint sp;
    sp.p << 0, 1, 0;
    const double ns = nanosecondsPerCall([&](int i) {
      s.qt[0] = 0.1 + 1e-9 * i;
      g_sink = g_sink + law.compute(s, u.f, sp, omni::Vector6d::Zero()).f_dot[0];
    }, 5000);
    std::printf("%-44s %9.2f us\n", ("omni " + omni::designName(d) + " DFL + backstepping law").c_str(), ns / 1000.0);
  }
  std::printf("\nwhole runs: bench/run_benchmarks.sh (in-process and multi-process real-time factors)\n");
  return 0;
}
