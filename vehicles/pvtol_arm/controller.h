#pragma once
/// @file
/// The PVTOL's controller core: builds the measured state from the sensor messages
/// (zero-order hold of the slower ones), runs the DFL law of its case (RC, RG, EC, EG) with
/// the nominal parameters, integrates the dynamic extension (and the EG compensator), and
/// publishes the command (ACTUATOR_CMD) and the reference (REFERENCE).
///
/// Split (controller.processes: split): the law alone. The reference comes from the reference
/// process (ReferenceStage) on REFERENCE, y and its first four derivatives valid at the tick it is
/// stamped with; the law carries the newest one it has to the time it needs (the middle of the
/// hold interval) by its Taylor polynomial (extrapolation, not a hold), and says on REFERENCE_AGE
/// how old it was.

#include <optional>

#include <Eigen/Core>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/reference_age_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "controller/pvtol_arm/dfl_law.h"
#include "cosim/reference_sample.h"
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
  /// The reference at sim time t [s]: the trajectory's own (single), the heard one carried there (split).
  FlatOutputReference referenceAt(double t) const;
  /// The controller's own states and last new input where the flatness map of the reference
  /// puts them at A_0 (the hover input, for a reference that starts at rest).
  void startOnReference();

  const Config& config_;
  double step_s_, delay_s_, period_s_;
  std::optional<Reference> trajectory_;  ///< single: the law evaluates the reference itself
  ReferenceSample heard_;                ///< split: the newest REFERENCE of the reference process
  bool started_ = false;                 ///< ext_ and ubar_prev_ set from the reference
  reference_age_t age_;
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
