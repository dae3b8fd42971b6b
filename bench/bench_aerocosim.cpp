/// @file
/// bench_aerocosim: prints the figures behind the speed goals (run it on an idle machine):
/// model right-hand side, RC DFL law, one plant step, and whole in-process runs.
#include <chrono>
#include <cstdio>
#include <string>

#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/tick_t.hpp"

#include "controller/omni_mav/dfl_controller.h"
#include "controller/pvtol_arm/dfl_law.h"
#include "cosim/bus.h"
#include "cosim/direct_transport.h"
#include "integrators/ode_integrator.h"
#include "models/omni_mav/model.h"
#include "models/pvtol_arm/model.h"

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
  std::printf("%-56s %12s\n", "benchmark", "per call");
  for (pvtol_arm::Case c : {pvtol_arm::Case::RC, pvtol_arm::Case::EG}) {
    const pvtol_arm::Params p = nominalParams(c);
    double q[5] = {0.1, -1, 0.2, 0.3, 0.25}, qd[5] = {0.5, 0, 1, -2, 0.4}, u[3] = {15, 0.1, 0.4}, qdd[5];
    const double ns = nanosecondsPerCall(
        [&](int i) {
          q[0] = 1e-9 * i;
          pvtol_arm::forwardDynamics(p, q, qd, u, qdd);
          g_sink = g_sink + qdd[2];
        },
        2000000);
    std::printf("%-56s %9.1f ns\n", ("model forwardDynamics, case " + caseName(c)).c_str(), ns);
  }
  {
    struct Sys {
      pvtol_arm::Params p = nominalParams(pvtol_arm::Case::RC);
      double u[3] = {14.7, 0.0, 0.6};
      static void rhs(double, const double* x, double* xdot, void* self) {
        auto* s = static_cast<Sys*>(self);
        for (int i = 0; i < 4; ++i) xdot[i] = x[4 + i];
        pvtol_arm::forwardDynamics(s->p, x, x + 4, s->u, xdot + 4);
      }
    } sys;
    for (auto method :
         {IntegrationMethod::Erk8, IntegrationMethod::Erk4, IntegrationMethod::Rk6, IntegrationMethod::Cvode}) {
      double x[8] = {0, -1, 0, 0, 0, 0, 0, 0};
      OdeIntegrator integ(8, &Sys::rhs, &sys, method, 1e-3, 1e-10, 1e-12);
      integ.reset(0.0, x);
      const int steps = 20000;
      const double ns = nanosecondsPerCall(
          [&](int k) {
            integ.reset(k * 1e-3, x);  // the plant resets at every input change
            integ.advanceTo((k + 1) * 1e-3, x);
          },
          steps);
      std::printf("%-56s %9.2f us  (%ld rhs evaluations a step)\n",
                  (std::string("plant step 1 ms, ") + methodName(method) + ", reset each step").c_str(), ns / 1000.0,
                  integ.rhsEvaluations() / steps);
    }
  }
  // The laws as the controller runs them, and (full order) as they ran before the fast paths: the
  // same results to the bit (tests/controller/pvtol_arm/test_dfl_law.cpp).
  for (bool full_order : {false, true}) {
    for (pvtol_arm::Case c : {pvtol_arm::Case::RC, pvtol_arm::Case::EC, pvtol_arm::Case::RG, pvtol_arm::Case::EG}) {
      const std::array<ChannelGains, 3> gains{ChannelGains{3.0, true}, ChannelGains{3.0, true},
                                              ChannelGains{6.0, true}};
      pvtol_arm::DflLaw law(c, nominalParams(c), gains);
      law.useFullOrderExpansion(full_order);
      pvtol_arm::FlatOutputReference ref;
      ref.d[0] = {0.0, -1.0, 0.0};
      const pvtol_arm::DflState x = law.hover(Eigen::Vector3d(0.0, -1.0, 0.1));
      const double ns = nanosecondsPerCall(
          [&](int i) {
            const pvtol_arm::DflState mid = law.predict(x, Eigen::Vector3d::Zero(), 2e-3 + 1e-12 * i);
            const auto r = law.compute(mid, ref, Eigen::Vector3d::Zero());
            g_sink = g_sink + r.ubar[0];
          },
          20000);
      std::printf("%-56s %9.2f us\n",
                  (caseName(c) + " DFL law (predict + linearize + solve)" + (full_order ? ", full order" : "")).c_str(),
                  ns / 1000.0);
    }
  }
  // The omni MAV: both dynamics methods, and one evaluation of the DFL + backstepping law.
  for (omni_mav::Design d : {omni_mav::Design::PJD1, omni_mav::Design::PJD2}) {
    const omni_mav::Params P = omni_mav::nominalParams(d);
    omni_mav::State s;
    s.R = omni_mav::rotationFromRpy<double>(0.2, -0.3, 0.4);
    s.qt.setConstant(0.1);
    s.qtd.setConstant(0.2);
    s.w << 0.1, -0.2, 0.3;
    omni_mav::Input u;
    u.f.setConstant(P.fbar());
    for (auto method : {omni_mav::DynamicsMethod::ArticulatedBody, omni_mav::DynamicsMethod::MassMatrix}) {
      const double ns = nanosecondsPerCall(
          [&](int i) {
            s.qt[0] = 0.1 + 1e-9 * i;
            g_sink = g_sink + omni_mav::accelerations(P, s, u, method).p_dd[0];
          },
          200000);
      std::printf("%-56s %9.2f us\n",
                  ("omni " + omni_mav::designName(d) + " accelerations, " +
                   (method == omni_mav::DynamicsMethod::ArticulatedBody ? "ABA (22)-(26)" : "mass matrix (3)"))
                      .c_str(),
                  ns / 1000.0);
    }
    const omni_mav::DflController law(P);
    omni_mav::Setpoint sp;
    sp.p << 0, 1, 0;
    const double ns = nanosecondsPerCall(
        [&](int i) {
          s.qt[0] = 0.1 + 1e-9 * i;
          g_sink = g_sink + law.compute(s, u.f, sp, omni_mav::Vector6d::Zero()).f_dot[0];
        },
        5000);
    std::printf("%-56s %9.2f us\n", ("omni " + omni_mav::designName(d) + " DFL + backstepping law").c_str(),
                ns / 1000.0);
  }
  // The runtime: encode / decode of the two messages of every tick, and one message through
  // the in-process bus (Publisher -> DirectTransport -> Inbox: encode, copy, decode, seq check).
  {
    plant_state_t m{};
    m.nq = 4;
    m.q.assign(4, 0.1);
    m.nv = 4;
    m.v.assign(4, 0.2);
    m.nu = 3;
    m.u_cmd.assign(3, 1.0);
    m.u_applied.assign(3, 1.0);
    m.saturated.assign(3, 0);
    m.input_power.assign(3, 0.0);
    m.work.assign(3, 0.0);
    m.n_extra = 2;
    m.extra.assign(2, 0.0);
    tick_t t{};
    for (const char* ch : {"ACTUATOR_CMD", "DONE_CONTROLLER", "DONE_LOGGER", "DONE_SENSOR", "HEALTH", "PLANT_STATE",
                           "REFERENCE", "SENSOR_ATTITUDE", "SENSOR_JOINT", "SENSOR_POSITION", "TICK"}) {
      t.channel.push_back(ch);
      t.last_seq.push_back(12345);
    }
    t.n_channels = static_cast<int32_t>(t.channel.size());
    std::string buf;
    auto encodeDecode = [&](auto& msg, const char* name) {
      buf.resize(static_cast<std::size_t>(msg.getEncodedSize()));
      const double enc = nanosecondsPerCall(
          [&](int) { g_sink = g_sink + msg.encode(buf.data(), 0, static_cast<int>(buf.size())); }, 200000);
      auto copy = msg;
      const double dec = nanosecondsPerCall(
          [&](int) { g_sink = g_sink + copy.decode(buf.data(), 0, static_cast<int>(buf.size())); }, 200000);
      std::printf("%-56s %9.1f ns\n", (std::string(name) + " encode (" + std::to_string(buf.size()) + " B)").c_str(),
                  enc);
      std::printf("%-56s %9.1f ns\n", (std::string(name) + " decode").c_str(), dec);
    };
    encodeDecode(m, "plant_state_t");
    encodeDecode(t, "tick_t, 11 channels");
    DirectTransport bus;
    Publisher pub(bus, "plant", 1);
    Inbox inbox(bus);
    inbox.expectRun(1);
    inbox.on<plant_state_t>("PLANT_STATE", [](const plant_state_t& s) { g_sink = g_sink + s.q[0]; });
    const std::string channel = "PLANT_STATE";
    const double ns = nanosecondsPerCall(
        [&](int i) {
          pub.publish(channel, m, i, i);
          while (bus.handleTimeout(0) > 0) {
          }
        },
        200000);
    std::printf("%-56s %9.1f ns\n", "plant_state_t through the in-process bus", ns);
  }
  std::printf(
      "\nwhole runs: aerocosim bench (docs/performance.md); bench/run_benchmarks.sh (in-process and multi-process "
      "real-time factors)\n");
  return 0;
}
