#pragma once
/// @file
/// The plant host: integrates any vehicle's plant model (cosim/vehicle.h) with SUNDIALS one
/// plant step at a time, applies the actuator limits as hard thresholds, publishes the truth
/// every step, and is the lockstep time master.

#include <deque>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "aerocosim/actuator_cmd_t.hpp"

#include "cosim/bus.h"
#include "cosim/lockstep.h"
#include "cosim/named_state.h"
#include "cosim/protocol_floor.h"
#include "cosim/realtime.h"
#include "cosim/scenario.h"
#include "cosim/vehicle.h"
#include "integrators/ode_integrator.h"

namespace aerocosim {

struct PlantReport {
  int64_t ticks_done = 0;
  double wall_s = 0.0;            ///< from tick 0 to the end
  double real_time_factor = 0.0;  ///< sim time / wall time
  long rhs_evaluations = 0;
};

/// AEROCOSIM_PLANT_OVERLAP: 1 or unset, the plant integrates a barrier's step while the
/// participants work (docs/lockstep.md); 0, after their answers. std::invalid_argument otherwise.
bool plantOverlapFromEnvironment();

class PlantComponent {
 public:
  /// participants: names that must say hello before tick 0 (e.g. sensor, controller, logger).
  PlantComponent(BusRef bus, const Scenario& scenario, std::vector<std::string> participants);

  /// Advances as far as the protocol allows; throws LockstepError on a timeout.
  void poll();
  bool finished() const { return phase_ == Phase::Finished; }
  PlantReport report() const;
  const PlantModel& model() const { return *model_; }
  /// Commands refused (not finite, or not of the model's input size): the last valid one stayed held.
  int64_t rejectedCommands() const { return rejected_commands_; }
  /// Why the run ended early (plant.on_bad_command: stop), or empty: the run is then a failure,
  /// though every participant finished its final tick and the log is whole up to it.
  const std::string& failure() const { return failure_; }
  /// Pace the run to `speed` times real time at most (0: as fast as possible). The lockstep
  /// and every payload stay the same; only the wall clock changes (live watching, lcm-spy).
  void setPace(double speed) { pace_ = speed; }
  /// Real time (cosim/realtime.h, docs/realtime.md): tick k starts at t_k / speed of wall time
  /// after tick 0 whether or not anyone has answered; the newest command that has arrived is
  /// applied, the last one held otherwise (a deadline miss, counted on REALTIME). Call before
  /// the first poll(). speed 0: lockstep.
  void setRealtime(double speed);
  /// Publish the vehicle's state with named fields (cosim/named_state.h, for lcm-spy) at this
  /// rate [Hz] of sim time, on ticks that are multiples of plant_hz / hz (0: never, the
  /// default). Call before the first poll().
  void setNamedRate(double hz);
  /// When poll() has its next thing to do on the wall clock (now, if it waits for messages):
  /// what a paced loop sleeps until.
  WallClock::time_point nextDue() const;
  /// The launch's command line, recorded in RUN_META's provenance (default: the one
  /// `aerocosim run` recorded for its processes, see cosim/provenance.h).
  void setCommandLine(std::string command_line) { command_line_ = std::move(command_line); }

 private:
  /// Running and Linger: real time only (ticks on the wall clock; after the final tick, the
  /// participants' last messages reach the logger before the plant says the run is over).
  enum class Phase { WaitHellos, WaitDone, Running, Linger, Finished };
  struct Command {
    int64_t apply_tick;
    std::vector<double> u;
  };
  /// How far behind the plant's tick a command may be stamped and still be applied [s]:
  /// real-time runs deliver late commands (counted as deadline misses), nothing is that late.
  static constexpr double kMaxCommandLatenessS = 0.5;
  static void rhs(double t, const double* x, double* xdot, void* self);
  /// Why a command is refused ("" if it is applied): its size, a non-finite input, a tick
  /// stamp outside [tick - kMaxCommandLatenessS, tick + one controller period].
  std::string whyRefused(const actuator_cmd_t& c) const;
  /// At the final tick: a run in which no command was applied fails.
  void checkAtFinalTick();
  void start();
  /// RUN_META: the resolved scenario, the model's names, the build and the launch.
  void publishRunMeta();
  void runToBarrier();
  /// One step [t_k, t_k+1]: integrate() then advance(). At a barrier whose commands cannot
  /// change [t_k, t_k+1] (controller_delay_ticks >= 1) the plant integrates as soon as it has
  /// published the tick, while the participants work, and advances once they have answered:
  /// what it publishes, and when in the protocol, stays the same.
  void step();
  /// The command in force over [t_k, t_k+1], and the state at t_k+1 (tick_ stays k; the
  /// model's events wait in pending_events_).
  void integrate();
  /// tick_ = k + 1, and the step's events published.
  void advance();
  void publishEvent(const std::string& kind, const std::string& detail, double value);
  void publishState();
  void publishHealth(const std::string& status);
  /// Real time: one tick on the wall clock (state, health, clock, input, step).
  void realtimeTick();

  const Scenario& scenario_;
  std::unique_ptr<PlantModel> model_;
  int nx_, nu_;
  int64_t n_ticks_, step_ns_, health_every_;
  int64_t command_period_ticks_;  ///< a command may be stamped this far ahead of the plant
  int64_t max_late_ticks_;        ///< ... and this far behind (kMaxCommandLatenessS)
  Inbox inbox_;
  Publisher pub_;
  ChannelId state_channel_, health_channel_;
  LockstepMaster master_;
  std::unique_ptr<OdeIntegrator> integrator_;
  std::vector<double> x_;  ///< the model's state
  std::vector<double> u_cmd_, u_applied_;
  std::vector<int8_t> saturated_;
  int64_t rejected_commands_ = 0, accepted_commands_ = 0;
  std::string failure_;  ///< refused commands with on_bad_command: stop, or no command at all
  plant_state_t state_msg_;
  /// Commands not yet applied, oldest first: a ring whose vectors keep their capacity (no
  /// allocation per command).
  std::vector<Command> commands_;
  std::size_t commands_head_ = 0, commands_count_ = 0;
  int64_t tick_ = 0;
  Phase phase_ = Phase::WaitHellos;
  WallClock::time_point wall_start_, wall_end_;
  double pace_ = 0.0;
  std::unique_ptr<RealtimeStats> realtime_;  ///< real time only
  ChannelId realtime_channel_ = -1;
  realtime_t realtime_msg_;
  WallClock::time_point linger_until_, last_gap_request_;
  bool shutdown_sent_ = false;
  std::string command_line_;
  /// The protocol floor (cosim/protocol_floor.h): no integration, the logged truth republished.
  std::unique_ptr<RecordedOutputs> floor_;
  std::unique_ptr<NamedState> named_;  ///< the vehicle's named state for lcm-spy (setNamedRate)
  int64_t named_period_ = 0;           ///< published every this many ticks (0: never)
  bool overlap_ = true;                ///< integrate during the barrier's wait (AEROCOSIM_PLANT_OVERLAP=0: after)
  bool integrated_ = false;            ///< the pending barrier's step is integrated, not yet advanced
  std::exception_ptr step_error_;      ///< what that integration threw, raised when the wait ends
  std::vector<PlantModel::Event> pending_events_;
};

}  // namespace aerocosim
