#pragma once
/// @file
/// The omni MAV's controller core: the measured state from the sensor messages (zero-order
/// hold of the 30 Hz position), the DFL + backstepping law on SE(3) of paper 001
/// (controller/omni/omni_dfl_controller.h) with the nominal parameters, the precompensator
/// z = f and the integral of (108) as its own states; publishes the command (f = z over the
/// hold interval, u_v) on ACTUATOR_CMD and the set-point on OMNI_SETPOINT.

#include <optional>

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_joints_t.hpp"
#include "aerocosim/omni_position_t.hpp"
#include "controller/omni/omni_dfl_controller.h"
#include "cosim/vehicle.h"
#include "vehicles/omni_mav/omni_config.h"

namespace aerocosim {

class OmniController : public ControllerCore {
 public:
  explicit OmniController(const Scenario& s);
  void subscribe(Inbox& inbox) override;
  void act(const tick_t& tick, ControllerContext& ctx) override;

 private:
  omni::State measuredState() const;
  int phaseAt(double t) const;

  const OmniConfig& config_;
  double period_s_;
  omni::OmniDflController law_;
  Eigen::Vector4d z_;                          ///< precompensator (16): the thrusts [N]
  omni::Vector6d integral_ = omni::Vector6d::Zero();  ///< of (108)
  int phase_ = -1;
  bool guard_active_ = false;
  std::optional<omni_position_t> position_;
  std::optional<omni_attitude_t> attitude_;
  std::optional<omni_joints_t> joints_;
};

}  // namespace aerocosim
