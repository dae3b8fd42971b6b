#include "plant/plant_component.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <utility>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/event_t.hpp"
#include "aerocosim/health_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/realtime_t.hpp"
#include "aerocosim/run_meta_t.hpp"

#include "cosim/channels.h"
#include "cosim/progress.h"
#include "cosim/provenance.h"
#include "cosim/run_identity.h"
#include "cosim/verbosity.h"

namespace aerocosim {

PlantComponent::PlantComponent(BusRef bus, const Scenario& scenario, std::vector<std::string> participants)
    : scenario_(scenario),
      model_(scenario.vehiclePackage().makePlant(scenario)),
      nx_(model_->stateSize()),
      nu_(model_->inputSize()),
      n_ticks_(scenario.numTicks()),
      step_ns_(scenario.stepNanoseconds()),
      health_every_(std::max<int64_t>(1, std::llround(scenario.rates.plant_hz))),
      command_period_ticks_(scenario.controllerPeriodTicks()),
      max_late_ticks_(std::llround(kMaxCommandLatenessS * scenario.rates.plant_hz)),
      inbox_(bus),
      pub_(bus, "plant", runIdOf(scenario)),
      state_channel_(bus->channelId(channels::kPlantState)),
      health_channel_(bus->channelId(channels::kHealth)),
      master_(inbox_, pub_, std::move(participants), scenario.lockstep.timeout_s,
              {scenarioHash(scenario), scenarioLabel(scenario)}) {
  command_line_ = launchCommandLine({});  // the launch `aerocosim run` recorded, if any
  pub_.dropOneIn(scenario.lockstep.drop_one_in);
  inbox_.loseOneIn(scenario.lockstep.receive_drop_one_in);
  inbox_.on<actuator_cmd_t>(channels::kActuatorCmd, [this](const actuator_cmd_t& c) {
    // A command is never integrated unless it is the model's size, finite and stamped within
    // the window a controller can act in: otherwise the last valid one stays held, and the
    // refusal is counted.
    const std::string bad = whyRefused(c);
    if (!bad.empty()) {
      const bool stop = scenario_.plant.on_bad_command == BadCommandPolicy::Stop;
      if (rejected_commands_++ == 0) {
        const std::string then = stop ? "the run stops at the next tick (plant.on_bad_command: stop)"
                                      : "the last valid command stays held (plant.on_bad_command: hold)";
        logWarning("aerocosim-plant: %s at tick %lld; %s\n", bad.c_str(), static_cast<long long>(tick_), then.c_str());
        // A fault event in the log, once; the count is in HEALTH.
        publishEvent("command_rejected", bad + "; " + then, static_cast<double>(c.header.tick));
        // Stop: the next tick becomes the final one, so every participant finishes it and the
        // log holds everything up to it (the event included); the run then reports failure.
        if (stop) {
          failure_ = bad + " at tick " + std::to_string(tick_) + " (plant.on_bad_command: stop)";
          n_ticks_ = std::min(n_ticks_, tick_ + 1);
        }
      }
      return;
    }
    ++accepted_commands_;
    if (commands_count_ == commands_.size()) {  // full: grow, keeping the order (start-up only)
      std::vector<Command> bigger(std::max<std::size_t>(8, 2 * commands_.size()));
      for (std::size_t i = 0; i < commands_count_; ++i)
        bigger[i] = std::move(commands_[(commands_head_ + i) % commands_.size()]);
      commands_.swap(bigger);
      commands_head_ = 0;
    }
    if (realtime_) realtime_->commandArrived(c.header.tick, tick_);
    Command& next = commands_[(commands_head_ + commands_count_++) % commands_.size()];
    next.apply_tick = c.header.tick + scenario_.controller_delay_ticks;
    next.u.assign(c.u.begin(), c.u.end());
  });
  x_.assign(nx_, 0.0);
  u_cmd_.assign(nu_, 0.0);
  saturated_.assign(nu_, 0);
  model_->initialState(x_.data(), u_cmd_.data());
  u_applied_ = u_cmd_;
  integrator_ =
      std::make_unique<OdeIntegrator>(nx_, &PlantComponent::rhs, this, scenario.integrator.method,
                                      scenario.stepSeconds(), scenario.integrator.rtol, scenario.integrator.atol);
  integrator_->reset(0.0, x_.data());
  floor_ = RecordedOutputs::fromEnvironment("plant");
  overlap_ = plantOverlapFromEnvironment();
}

bool plantOverlapFromEnvironment() {
  const char* overlap = std::getenv("AEROCOSIM_PLANT_OVERLAP");
  if (!overlap) return true;
  if (std::string(overlap) != "0" && std::string(overlap) != "1")
    throw std::invalid_argument(std::string("AEROCOSIM_PLANT_OVERLAP='") + overlap +
                                "': give 1 (integrate during the barrier's wait, the default) or 0 (after it)");
  return std::string(overlap) == "1";
}

std::string PlantComponent::whyRefused(const actuator_cmd_t& c) const {
  if (c.nu != nu_) return "a command has " + std::to_string(c.nu) + " inputs, the plant " + std::to_string(nu_);
  for (int j = 0; j < nu_; ++j)
    if (!std::isfinite(c.u[j])) return "a command input is not finite";
  // A controller acts on what the plant published up to its current tick: a command stamped
  // further ahead than one controller period cannot be one of this run's (it would wait for
  // ever), and one stamped more than kMaxCommandLatenessS behind comes from another time (it
  // would be applied at once, as if it were new).
  const int64_t ahead = c.header.tick - tick_;
  if (ahead > command_period_ticks_)
    return "a command stamped for tick " + std::to_string(c.header.tick) + ", " + std::to_string(ahead) +
           " ticks ahead of the plant (at most one controller period, " + std::to_string(command_period_ticks_) +
           " ticks, is possible)";
  if (-ahead > max_late_ticks_)
    return "a command stamped for tick " + std::to_string(c.header.tick) + ", " + std::to_string(-ahead) +
           " ticks behind the plant (at most " + std::to_string(max_late_ticks_) + " ticks, " +
           std::to_string(kMaxCommandLatenessS) + " s, are accepted)";
  return "";
}

void PlantComponent::checkAtFinalTick() {
  // A run that never integrated a controller's command did not test the controller: it fails.
  if (accepted_commands_ == 0 && failure_.empty())
    failure_ = "the plant received no valid command in " + std::to_string(tick_) + " ticks (" +
               (rejected_commands_ > 0 ? std::to_string(rejected_commands_) + " refused" : "none arrived") +
               "): no controller acted";
}

void PlantComponent::rhs(double t, const double* x, double* xdot, void* self) {
  auto* me = static_cast<PlantComponent*>(self);
  me->model_->derivatives(t, x, me->u_applied_.data(), xdot);
}

void PlantComponent::setRealtime(double speed) {
  if (speed <= 0.0) return;
  realtime_ = std::make_unique<RealtimeStats>(speed, scenario_.stepSeconds(), command_period_ticks_,
                                              scenario_.controller_delay_ticks);
  realtime_channel_ = inbox_.bus().channelId(channels::kRealtime);
}

WallClock::time_point PlantComponent::nextDue() const {
  if (phase_ == Phase::Running) return realtime_->due(tick_);
  if (phase_ == Phase::Linger) return linger_until_;
  return WallClock::now();
}

void PlantComponent::poll() {
  switch (phase_) {
    case Phase::WaitHellos:
      if (!master_.scenarioMismatch().empty()) {
        // The other side hears the plant's scenario in RUN_META and stops too, naming the difference.
        publishRunMeta();
        throw LockstepError(master_.scenarioMismatch());
      }
      if (master_.allPresent()) {
        start();
      } else {
        master_.checkTimeout("start-up");
      }
      return;
    case Phase::Running: {
      const auto now = WallClock::now();
      if (now >= realtime_->due(tick_)) return realtimeTick();
      // A command held behind a lost datagram waits for its resend: ask again now and then.
      if (now - last_gap_request_ > kRepairAfter && inbox_.hasOpenGaps()) {
        inbox_.requestOpenGaps();
        last_gap_request_ = now;
      }
      return;
    }
    case Phase::Linger:
      if (WallClock::now() < linger_until_) return;
      if (!shutdown_sent_) {
        // Then a while longer, serving resends: a participant that lost the final TICK holds
        // the shutdown behind that gap until the repair comes.
        master_.publishShutdown(tick_, tick_ * step_ns_);
        shutdown_sent_ = true;
        linger_until_ = WallClock::now() + std::chrono::milliseconds(200);
        return;
      }
      phase_ = Phase::Finished;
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
      if (integrated_) {  // integrated while the participants worked
        integrated_ = false;
        if (step_error_) std::rethrow_exception(std::exchange(step_error_, nullptr));
        advance();
      } else {
        step();
      }
      runToBarrier();
      return;
    case Phase::Finished:
      return;
  }
}

void PlantComponent::start() {
  publishRunMeta();
  wall_start_ = WallClock::now();
  if (realtime_) {
    phase_ = Phase::Running;
    return;
  }
  runToBarrier();
}

void PlantComponent::publishRunMeta() {
  run_meta_t meta;
  meta.scenario_yaml = dumpScenario(scenario_, false);
  meta.scenario_hash = scenarioHash(scenario_);
  meta.seed = static_cast<int64_t>(scenario_.seed);
  meta.vehicle = scenario_.vehicle->type();
  meta.case_name = scenario_.vehicle->variant();
  meta.step_s = scenario_.stepSeconds();
  meta.n_ticks = scenario_.numTicks();  // as planned (a stopped run ends before)
  meta.q_names = model_->configurationNames();
  meta.nq = static_cast<int32_t>(meta.q_names.size());
  meta.v_names = model_->velocityNames();
  meta.nv = static_cast<int32_t>(meta.v_names.size());
  meta.input_names = model_->inputNames();
  meta.nu = static_cast<int32_t>(meta.input_names.size());
  meta.extra_names = model_->extraNames();
  meta.n_extra = static_cast<int32_t>(meta.extra_names.size());
  const Provenance p = currentProvenance(command_line_);
  meta.revision = p.revision;
  meta.revision_dirty = p.dirty;
  meta.version = p.version;
  meta.build_type = p.build_type;
  meta.build_date = p.build_date;
  meta.host = p.host;
  meta.command_line = p.command_line;
  meta.started_utc = p.started_utc;
  pub_.publish(channels::kRunMeta, meta, 0, 0);
}

void PlantComponent::realtimeTick() {
  realtime_->tickStarted(tick_);
  publishState();
  const bool final = tick_ >= n_ticks_;
  if (final) checkAtFinalTick();
  if (final || tick_ % health_every_ == 0) {
    publishHealth(!final ? "running" : failure_.empty() ? "finished" : "failed: " + failure_);
    realtime_->fill(realtime_msg_);
    pub_.publish(realtime_channel_, realtime_msg_, tick_, tick_ * step_ns_);
  }
  if (master_.isBarrier(tick_, final)) master_.publishClock(tick_, tick_ * step_ns_, final);
  if (final) {
    wall_end_ = WallClock::now();
    // What the participants send on the final tick (their last HEALTH_*) still reaches the
    // logger before the plant says the run is over.
    linger_until_ = wall_end_ + std::chrono::milliseconds(300);
    phase_ = Phase::Linger;
    return;
  }
  realtime_->inputChosen(tick_);
  step();
}

void PlantComponent::runToBarrier() {
  for (;;) {
    if (pace_ > 0.0)  // real-time pacing: tick k is not published before t_k / pace of wall time
      std::this_thread::sleep_until(wall_start_ +
                                    std::chrono::duration_cast<WallClock::duration>(
                                        std::chrono::duration<double>(tick_ * scenario_.stepSeconds() / pace_)));
    publishState();
    const bool final = tick_ >= n_ticks_;
    if (final) checkAtFinalTick();
    if (final || tick_ % health_every_ == 0)
      publishHealth(!final ? "running" : failure_.empty() ? "finished" : "failed: " + failure_);
    if (master_.isBarrier(tick_, final)) {
      master_.publishTick(tick_, tick_ * step_ns_, final);
      phase_ = Phase::WaitDone;
      // The commands the participants compute now apply from k + controller_delay_ticks, so
      // with a delay the step [t_k, t_k+1] is known: integrate it while they work (on another
      // core, across processes). A failure is raised where it was before, after their answers.
      if (!final && overlap_ && scenario_.controller_delay_ticks >= 1) {
        try {
          integrate();
        } catch (...) {
          step_error_ = std::current_exception();
        }
        integrated_ = true;
      }
      return;
    }
    step();
  }
}

void PlantComponent::step() {
  integrate();
  advance();
}

void PlantComponent::integrate() {
  // The command in force over [t_k, t_k+1]: the latest one whose application tick has come.
  bool changed = false;
  while (commands_count_ > 0 && commands_[commands_head_].apply_tick <= tick_) {
    u_cmd_.assign(commands_[commands_head_].u.begin(), commands_[commands_head_].u.end());
    commands_head_ = (commands_head_ + 1) % commands_.size();
    --commands_count_;
    changed = true;
  }
  if (changed) {
    model_->applyLimits(u_cmd_.data(), u_applied_.data(), saturated_.data());
    integrator_->reset(tick_ * scenario_.stepSeconds(), x_.data());  // input discontinuity
  }
  noteProgress(tick_);
  stallIfInjected("plant", tick_);
  if (floor_) return;  // the protocol floor: no math
  const double t = (tick_ + 1) * scenario_.stepSeconds();
  integrator_->advanceTo(t, x_.data());
  try {
    // Projected onto its manifold, or the model switched (a grasp): restart from here.
    if (model_->afterStep(t, x_.data())) integrator_->reset(t, x_.data());
  } catch (const std::runtime_error& e) {
    throw LockstepError(e.what());
  }
  for (PlantModel::Event& e : model_->takeEvents()) pending_events_.push_back(std::move(e));
}

void PlantComponent::advance() {
  ++tick_;
  for (const PlantModel::Event& e : pending_events_) publishEvent(e.kind, e.detail, e.value);
  pending_events_.clear();
}

void PlantComponent::publishEvent(const std::string& kind, const std::string& detail, double value) {
  event_t e;
  e.source = "plant";
  e.kind = kind;
  e.detail = detail;
  e.value = value;
  const std::string channel = channels::forParticipant(channels::kEventPrefix, "plant");
  pub_.publish(channel, e, tick_, tick_ * step_ns_);
  if (named_) named_->onDecoded(channel, e);  // a grasp changes what the named state computes
}

void PlantComponent::setNamedRate(double hz) {
  if (!(hz > 0) || floor_) return;  // the protocol floor republishes what the log holds
  named_ = scenario_.vehiclePackage().makeNamedState(scenario_, inbox_);
  if (named_) named_period_ = std::max<int64_t>(1, std::llround(scenario_.rates.plant_hz / hz));
}

void PlantComponent::publishState() {
  if (floor_) {
    floor_->publishAt(tick_, tick_ * step_ns_, pub_);
    return;
  }
  plant_state_t& m = state_msg_;  // reused: its arrays keep their capacity
  m.nu = nu_;
  m.u_cmd.assign(u_cmd_.begin(), u_cmd_.end());
  m.u_applied.assign(u_applied_.begin(), u_applied_.end());
  m.saturated.assign(saturated_.begin(), saturated_.end());
  model_->fillState(x_.data(), u_applied_.data(), m);
  pub_.publish(state_channel_, m, tick_, tick_ * step_ns_);
  if (named_) {
    named_->observe(m);
    if (tick_ % named_period_ == 0) named_->publish(m, pub_);
  }
}

void PlantComponent::publishHealth(const std::string& status) {
  const PlantReport r = report();
  health_t h = busHealth("plant", inbox_, pub_);
  h.wall_elapsed_s = r.wall_s;
  h.real_time_factor = r.real_time_factor;
  h.ticks_done = tick_;
  h.n_ticks = n_ticks_;
  h.rejected_commands = rejected_commands_;
  h.status = status;
  pub_.publish(health_channel_, h, tick_, tick_ * step_ns_);
}

PlantReport PlantComponent::report() const {
  PlantReport r;
  r.ticks_done = tick_;
  const auto end = phase_ == Phase::Finished || phase_ == Phase::Linger ? wall_end_ : WallClock::now();
  r.wall_s = phase_ == Phase::WaitHellos ? 0.0 : std::chrono::duration<double>(end - wall_start_).count();
  r.real_time_factor = r.wall_s > 0 ? tick_ * scenario_.stepSeconds() / r.wall_s : 0.0;
  r.rhs_evaluations = integrator_->rhsEvaluations();
  return r;
}

}  // namespace aerocosim
