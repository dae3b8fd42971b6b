#pragma once
/// @file
/// The omni MAV's controller core: the measured state from the sensor messages (zero-order
/// hold of the 30 Hz position), the DFL + backstepping law on SE(3) of the omni MAV paper
/// (controller/omni_mav/dfl_controller.h) with the nominal parameters, the precompensator
/// z = f and the integral of (108) as its own states; publishes the command (f = z over the
/// hold interval, u_v) on ACTUATOR_CMD and the set-point on OMNI_SETPOINT.
///
/// Delay compensation. The law cancels the dynamics exactly, and it does not tolerate acting
/// on an old state: 2 ms of sample age alone make the Sec. V run diverge within a second. So,
/// as the PVTOL controller does, the measured state (of the attitude / joint sample; the 30 Hz
/// position carried to that time with its velocity) is predicted forward to the tick where the
/// new command starts to act, by the nominal model under the commands the controller itself
/// sent for that interval (RK4 at the plant step), and the law is evaluated there.
///
/// Cascade (controller.processes: split): the dynamic loop alone. The kinematic command zeta_1e
/// (92) and its derivatives come from the outer loop (OuterStage) on OMNI_TWIST_COMMAND, with the
/// set-point; the law carries the newest one it has to the tick its command acts from by its
/// Taylor series, and says on REFERENCE_AGE how old it was.

#include <array>
#include <deque>
#include <optional>

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_joints_t.hpp"
#include "aerocosim/omni_position_t.hpp"
#include "aerocosim/omni_twist_command_t.hpp"
#include "aerocosim/reference_age_t.hpp"

#include "controller/omni_mav/dfl_controller.h"
#include "cosim/vehicle.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {

/// The law's gains from the scenario's controller section (both loops of the cascade use them).
ControllerGains gainsOf(const ControllerConfig& c);

/// The base's part of the measured state (Plant's entries 0-12: p, quat, v, world omega) at the
/// attitude sample's time: the 30 Hz position carried there with its velocity.
void measuredBase(const omni_position_t& position, const omni_attitude_t& attitude, double* x);

/// The scenario's set-point at sim time t [s] and the index of its phase; when a phase other than
/// `last_phase` begins (after the first), says so on ctx (a "phase" event) and updates last_phase.
int setpointAt(const Config& c, double t, int& last_phase, ControllerContext& ctx, Setpoint& sp);

/// The command of a kinematic reference carried h seconds on by its Taylor series (second order).
KinematicReference carried(const KinematicReference& r, double h);

class Controller : public ControllerCore {
 public:
  explicit Controller(const Scenario& s);
  void subscribe(Inbox& inbox) override;
  void act(const tick_t& tick, ControllerContext& ctx) override;

 private:
  using Command = std::array<double, 6>;
  /// x (Plant's first 27 entries) at the attitude sample's tick; returns that tick.
  int64_t measuredState(double* x) const;
  /// Advances x from tick `from` to tick `to` with the nominal model and the commands sent.
  /// vdot_bias_ (spatial, about o) is added to the base accelerations.
  void predict(double* x, int64_t from, int64_t to, const Eigen::Vector3d& o) const;
  const Command& commandAt(int64_t tick) const;

  const Config& config_;
  double period_s_, step_s_;
  int64_t period_ticks_, delay_ticks_;
  Command initial_command_;
  std::deque<std::pair<int64_t, Command>> sent_;  ///< (first tick it acts, command), oldest first
  DflController law_;
  Eigen::Vector4d z_;                                         ///< precompensator (16): the thrusts [N]
  omni_mav::Vector6d integral_ = omni_mav::Vector6d::Zero();  ///< of (108)
  /// Disturbance observer: Vdot_1(true) - Vdot_1(nominal) about o, from the innovation of the
  /// prediction between consecutive samples (see vehicles/omni_mav/controller.cpp).
  omni_mav::Vector6d vdot_bias_ = omni_mav::Vector6d::Zero();
  /// The same for the passive joints' accelerations q_t'' [rad/s^2] (the nominal pendula's
  /// equilibrium is not the true one at a tilted attitude: PJD2's spring, the +5 % masses).
  omni_mav::Vector6d qtdd_bias_ = omni_mav::Vector6d::Zero();
  std::array<double, 27> prev_x_{};
  int64_t prev_sample_tick_ = -1;
  /// The state that the last command's prediction (from the sample at `from`, with these biases
  /// and origin) passed at tick `at`, where the next sample is expected: the observer's next
  /// prediction is exactly that (same numbers, 40 % fewer model calls).
  struct Prediction {
    int64_t from = -1, at = -1;
    std::array<double, 27> x{};
    omni_mav::Vector6d vdot_bias, qtdd_bias;
    Eigen::Vector3d origin;
  };
  Prediction last_prediction_;
  int phase_ = -1;
  bool guard_active_ = false;
  std::optional<omni_position_t> position_;
  std::optional<omni_attitude_t> attitude_;
  std::optional<omni_joints_t> joints_;
  bool cascade_ = false;                       ///< split: the outer loop's command comes on the bus
  std::optional<omni_twist_command_t> outer_;  ///< cascade: the newest one heard
  reference_age_t age_;
};

}  // namespace aerocosim::omni_mav
