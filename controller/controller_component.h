#pragma once
/// @file
/// The controller process' component: builds the measured state from the sensor messages
/// (zero-order hold of the slower ones), runs the DFL law of its case (RC, RG, EC, EG) with
/// the nominal parameters, integrates the dynamic extension (and the EG compensator), and
/// publishes the command and the reference.

#include <Eigen/Core>
#include <optional>

#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"
#include "controller/composite_trajectory.h"
#include "controller/dfl_law.h"
#include "controller/flatness_map.h"
#include "cosim/lockstep.h"
#include "cosim/scenario.h"

namespace aerocosim {

class ControllerComponent : public LockstepParticipant {
 public:
  ControllerComponent(lcm::LCM& lcm, const Scenario& scenario);
  /// Every plant_hz / controller_hz ticks, on the sensors' ticks (it uses the previous samples).
  static Schedule scheduleFor(const Scenario& s);

 private:
  void onTick(const tick_t& tick) override;
  void raiseEvent(const tick_t& tick, const std::string& kind, const std::string& detail, double value);
  /// (q, qd) from the latest samples, in the law's canonical coordinates.
  void measuredState(DflState& x) const;

  const Scenario& scenario_;
  CompositeTrajectory trajectory_;
  DflLaw law_;
  DflState ext_;  ///< extension and compensator at the start of the next application interval
  Eigen::Vector3d ubar_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d integral_e_ = Eigen::Vector3d::Zero();
  double period_s_;
  std::optional<sensor_position_t> position_;
  std::optional<sensor_attitude_t> attitude_;
  std::optional<sensor_joint_t> joint_;
  bool guard_active_ = false;
};

}  // namespace aerocosim
