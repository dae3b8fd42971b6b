#include "plant/plant_component.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <Eigen/Core>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/health_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/run_meta_t.hpp"
#include "cosim/channels.h"
#include "cosim/run_identity.h"
#include "models/pvtol_arm/pvtol_arm_model.h"
#include "cosim/true_parameters.h"

#ifndef AEROCOSIM_REVISION
#define AEROCOSIM_REVISION "unknown"
#endif

namespace aerocosim {

PlantComponent::PlantComponent(lcm::LCM& lcm, const Scenario& scenario, std::vector<std::string> participants)
    : scenario_(scenario),
      truth_(trueParameters(scenario)),
      nq_(truth_.nq()),
      n_ticks_(scenario.numTicks()),
      step_ns_(scenario.stepNanoseconds()),
      health_every_(std::max<int64_t>(1, std::llround(scenario.rates.plant_hz))),
      inbox_(lcm),
      pub_(lcm, "plant", runIdOf(scenario)),
      master_(inbox_, pub_, std::move(participants), scenario.lockstep.timeout_s) {
  pub_.dropOneIn(scenario.lockstep.drop_one_in);
  inbox_.loseOneIn(scenario.lockstep.receive_drop_one_in);
  inbox_.on<actuator_cmd_t>(channels::kActuatorCmd, [this](const actuator_cmd_t& c) {
    commands_.push_back(Command{c.header.tick + scenario_.controller.delay_ticks, {c.u_t, c.u_r, c.tau}});
  });
  // Start hovering at the trajectory's first point (of P_M, or of the CoM for the RG/EG
  // laws), held by the true equilibrium input
  // (as if a controller had been flying the vehicle there before t = 0).
  const pvtol::Equilibrium eq =
      pvtol::hoverEquilibrium(truth_, scenario.trajectory.start, referenceIsCenterOfMass(scenario));
  for (int i = 0; i < nq_; ++i) x_[i] = eq.q[i];
  for (int j = 0; j < 3; ++j) u_cmd_[j] = u_applied_[j] = eq.u[j];
  integrator_ = std::make_unique<OdeIntegrator>(2 * nq_ + 3, &PlantComponent::rhs, this, scenario.integrator.method,
                                                scenario.stepSeconds(), scenario.integrator.rtol,
                                                scenario.integrator.atol);
  integrator_->reset(0.0, x_.data());
}

void PlantComponent::rhs(double /*t*/, const double* x, double* xdot, void* self) {
  auto* me = static_cast<PlantComponent*>(self);
  const int n = me->nq_;
  for (int i = 0; i < n; ++i) xdot[i] = x[n + i];
  pvtol::forwardDynamics(me->truth_, x, x + n, me->u_applied_.data(), xdot + n);
  // The work of each input is integrated with the state, so the energy balance of a run
  // (work in = energy change) holds to the integrator's accuracy, not a sampling one.
  pvtol::inputPower(me->truth_, x, x + n, me->u_applied_.data(), xdot + 2 * n);
}

void PlantComponent::poll() {
  switch (phase_) {
    case Phase::WaitHellos:
      if (master_.allPresent()) {
        start();
      } else {
        master_.checkTimeout("start-up");
      }
      return;
    case Phase::WaitDone:
      if (!master_.tickComplete()) {
        master_.repairIfStalled();
        master_.checkTimeout("lockstep");
        return;
      }
      if (tick_ >= n_ticks_) {
        master_.publishShutdown(tick_, tick_ * step_ns_);
        wall_end_ = WallClock::now();
        phase_ = Phase::Finished;
        return;
      }
      step();
      runToBarrier();
      return;
    case Phase::Finished:
      return;
  }
}

void PlantComponent::start() {
  run_meta_t meta;
  meta.scenario_yaml = dumpScenario(scenario_);
  meta.seed = static_cast<int64_t>(scenario_.seed);
  meta.revision = AEROCOSIM_REVISION;
  meta.case_name = caseName(scenario_.plant_case);
  meta.step_s = scenario_.stepSeconds();
  meta.n_ticks = n_ticks_;
  pub_.publish(channels::kRunMeta, meta, 0, 0);
  wall_start_ = WallClock::now();
  runToBarrier();
}

void PlantComponent::runToBarrier() {
  for (;;) {
    if (pace_ > 0.0)  // real-time pacing: tick k is not published before t_k / pace of wall time
      std::this_thread::sleep_until(wall_start_ + std::chrono::duration_cast<WallClock::duration>(
                                                      std::chrono::duration<double>(tick_ * scenario_.stepSeconds() / pace_)));
    publishState();
    const bool final = tick_ >= n_ticks_;
    if (final || tick_ % health_every_ == 0) publishHealth(final ? "finished" : "running");
    if (master_.isBarrier(tick_, final)) {
      master_.publishTick(tick_, tick_ * step_ns_, final);
      phase_ = Phase::WaitDone;
      return;
    }
    step();
  }
}

void PlantComponent::step() {
  // The command in force over [t_k, t_k+1]: the latest one whose application tick has come.
  bool changed = false;
  while (!commands_.empty() && commands_.front().apply_tick <= tick_) {
    u_cmd_ = commands_.front().u;
    commands_.pop_front();
    changed = true;
  }
  if (changed) {
    const ActuatorLimits& L = scenario_.limits;
    const double lo[3] = {L.ut_min, -L.ur_max, -L.tau_max}, hi[3] = {L.ut_max, L.ur_max, L.tau_max};
    for (int j = 0; j < 3; ++j) {
      u_applied_[j] = std::clamp(u_cmd_[j], lo[j], hi[j]);
      saturated_[j] = u_applied_[j] != u_cmd_[j];
    }
    integrator_->reset(tick_ * scenario_.stepSeconds(), x_.data());  // input discontinuity
  }
  ++tick_;
  integrator_->advanceTo(tick_ * scenario_.stepSeconds(), x_.data());
  for (int i = 0; i < 2 * nq_; ++i)
    if (!std::isfinite(x_[i]) || std::fabs(x_[i]) > 1e4)
      throw LockstepError("plant: the state diverged at t = " + std::to_string(tick_ * scenario_.stepSeconds()) +
                          " s (coordinate " + std::to_string(i) + " = " + std::to_string(x_[i]) + ")");
}

void PlantComponent::publishState() {
  plant_state_t m;
  m.nq = nq_;
  m.q.assign(x_.begin(), x_.begin() + nq_);
  m.qd.assign(x_.begin() + nq_, x_.begin() + 2 * nq_);
  for (int j = 0; j < 3; ++j) {
    m.u_cmd[j] = u_cmd_[j];
    m.u_applied[j] = u_applied_[j];
    m.saturated[j] = saturated_[j];
  }
  const Eigen::Map<const Eigen::VectorXd> q(x_.data(), nq_), qd(x_.data() + nq_, nq_);
  m.kinetic_energy = pvtol::kineticEnergy(truth_, q, qd);
  const bool elastic = truth_.joint == JointType::Elastic;
  m.spring_deflection = elastic ? q[3] - q[4] : 0.0;
  m.spring_torque = elastic ? truth_.ke * m.spring_deflection : 0.0;
  m.elastic_energy = 0.5 * m.spring_torque * m.spring_deflection;
  m.gravity_energy = pvtol::potentialEnergy(truth_, q) - m.elastic_energy;
  m.energy = m.kinetic_energy + m.gravity_energy + m.elastic_energy;
  pvtol::inputPower(truth_, x_.data(), x_.data() + nq_, u_applied_.data(), m.input_power);
  for (int j = 0; j < 3; ++j) m.work[j] = x_[2 * nq_ + j];
  pub_.publish(channels::kPlantState, m, tick_, tick_ * step_ns_);
}

void PlantComponent::publishHealth(const std::string& status) {
  const PlantReport r = report();
  health_t h;
  h.participant = "plant";
  h.wall_elapsed_s = r.wall_s;
  h.real_time_factor = r.real_time_factor;
  h.ticks_done = tick_;
  h.n_ticks = n_ticks_;
  h.repaired_gaps = inbox_.repairedGaps();
  h.status = status;
  pub_.publish(channels::kHealth, h, tick_, tick_ * step_ns_);
}

PlantReport PlantComponent::report() const {
  PlantReport r;
  r.ticks_done = tick_;
  const auto end = phase_ == Phase::Finished ? wall_end_ : WallClock::now();
  r.wall_s = phase_ == Phase::WaitHellos ? 0.0 : std::chrono::duration<double>(end - wall_start_).count();
  r.real_time_factor = r.wall_s > 0 ? tick_ * scenario_.stepSeconds() / r.wall_s : 0.0;
  r.rhs_evaluations = integrator_->rhsEvaluations();
  return r;
}

}  // namespace aerocosim
