#pragma once
/// @file
/// The planar quadrotor's controller core: the measured state from the sensor messages, the
/// flatness-based DFL law (controller/planar_quadrotor/dfl_law.h) on the nominal parameters,
/// its own states (the thrust's double integrator u_t, u_t' and each output's error integral);
/// publishes the command (ACTUATOR_CMD) and the reference (PQ_REFERENCE).
///
/// Timing, as the PVTOL controller does it: the command computed at tick t_k acts over
/// [A_k, A_k + T], A_k = t_k + delay, T the controller period. The measured state (of the
/// attitude sample's time) is predicted by the law's model to A_k and to the middle of the
/// interval under the previous new input, the law is evaluated there, and the thrust sent is the
/// extension's at the interval's middle. The 30 Hz position is carried to the attitude sample's
/// time with its velocity and the model's acceleration: held as it is, it lags by up to 33 ms,
/// 17 mm at the 0.5 m/s of pq_tracking's moves.

#include <optional>

#include <Eigen/Core>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "controller/planar_quadrotor/dfl_law.h"
#include "controller/planar_quadrotor/reference.h"
#include "cosim/vehicle.h"
#include "vehicles/planar_quadrotor/config.h"

namespace aerocosim::planar_quadrotor {

/// The scenario's reference (its start and moves).
Reference referenceOf(const Config& c);

class Controller : public ControllerCore {
 public:
  explicit Controller(const Scenario& s);
  void subscribe(Inbox& inbox) override;
  void act(const tick_t& tick, ControllerContext& ctx) override;

 private:
  /// (q, q') at the attitude sample's time from the latest samples; x.ut is the thrust there.
  void measuredState(ExtendedState& x) const;

  const Config& config_;
  double delay_s_, period_s_;
  Reference reference_;
  DflLaw law_;
  ExtendedState ext_;  ///< the extension (u_t, u_t') at A_k, where the next command starts to act
  Eigen::Vector2d ubar_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d integral_e_ = Eigen::Vector2d::Zero();
  std::optional<sensor_position_t> position_;
  std::optional<sensor_attitude_t> attitude_;
  bool guard_active_ = false;
  actuator_cmd_t cmd_;  ///< reused: its array keeps its capacity (no allocation per tick)
};

}  // namespace aerocosim::planar_quadrotor
