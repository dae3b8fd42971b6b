#pragma once
/// @file
/// The omni MAV's outer loop (controller.processes: split; aerocosim-outer): the kinematic pose
/// loop (92) of the omni MAV paper at its own rate (rates.outer_hz). From the measured pose and
/// twist (the 30 Hz position carried to the attitude sample with its velocity, as the law does)
/// and the scenario's set-point it computes the twist zeta_1e the base should have and its
/// derivatives (104) along the measured motion, carries them to its tick and publishes them on
/// OMNI_TWIST_COMMAND with the set-point. The dynamic loop (Controller, cascade) linearizes them.
///
/// zeta_1e'' needs the base's acceleration zeta_2, which the law takes from its model at the
/// thrusts it holds; the outer loop has neither, and takes zeta_2 = 0. What that drops is K_p
/// times the pose error's second derivative from the acceleration (K_p = 0.1 /s in Sec. V):
/// docs/controller_processes.md gives its effect.

#include <optional>

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_position_t.hpp"
#include "aerocosim/omni_twist_command_t.hpp"

#include "controller/omni_mav/dfl_controller.h"
#include "cosim/vehicle.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {

class OuterStage : public ControllerCore {
 public:
  explicit OuterStage(const Scenario& s);
  void subscribe(Inbox& inbox) override;
  void act(const tick_t& tick, ControllerContext& ctx) override;

 private:
  const Config& config_;
  DflController law_;  ///< for its gains and origin only (the kinematic law is a static member)
  int phase_ = -1;
  std::optional<omni_position_t> position_;
  std::optional<omni_attitude_t> attitude_;
  omni_twist_command_t command_;
};

}  // namespace aerocosim::omni_mav
