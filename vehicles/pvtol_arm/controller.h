#pragma once
/// @file
/// The PVTOL's controller core: builds the measured state from the sensor messages
/// (zero-order hold of the slower ones), runs the DFL law of its case (RC, RG, EC, EG) with
/// the nominal parameters, integrates the dynamic extension (and the EG compensator), and
/// publishes the command (ACTUATOR_CMD) and the reference (REFERENCE).

#include <optional>

#include <Eigen/Core>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "controller/pvtol_arm/dfl_law.h"
#include "cosim/vehicle.h"
#include "vehicles/pvtol_arm/config.h"
#include "vehicles/pvtol_arm/reference.h"

namespace aerocosim::pvtol_arm {

class Controller : public ControllerCore {
 public:
  explicit Controller(const Scenario& s);
  void subscribe(Inbox& inbox) override;
  void act(const tick_t& tick, ControllerContext& ctx) override;

 private:
  /// (q, qd) from the latest samples, in the law's canonical coordinates.
  void measuredState(DflState& x) const;

  const Config& config_;
  double step_s_, delay_s_, period_s_;
  Reference trajectory_;
  DflLaw law_;
  DflState ext_;  ///< extension and compensator at the start of the next application interval
  Eigen::Vector3d ubar_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d integral_e_ = Eigen::Vector3d::Zero();
  std::optional<sensor_position_t> position_;
  std::optional<sensor_attitude_t> attitude_;
  std::optional<sensor_joint_t> joint_;
  bool guard_active_ = false;
  bool law_holds_object_ = false;  ///< the law models an object at P_E (grasped, or still to be thrown)
  actuator_cmd_t cmd_;
};

}  // namespace aerocosim::pvtol_arm
