#pragma once
/// @file
/// Where an omni run starts (OmniInitialState): the plant's initial state and the command held
/// before the controller's first one, which is also where the controller's precompensator
/// starts. With `on_zero_dynamics`, the thrusts and servo angles are those that keep the base
/// at rest, Vdot_1 = 0 (p_dd = 0, w_d = 0), at the initial joint angles and rates: the run
/// then starts on the zero-dynamics manifold of Theorem 1 (the Fig. 4 experiment), and the
/// controller keeps it there.

#include <array>

#include "models/omni_mav/omni_mav_params.h"
#include "vehicles/omni_mav/omni_config.h"

namespace aerocosim {

struct OmniStart {
  std::array<double, 27> x{};  ///< OmniPlantModel's mechanical state
  std::array<double, 6> u{};   ///< f2..f5 [N], u_v [rad/s]
};

/// P: the parameters that must balance (the plant's true ones; the controller's nominal ones
/// when it computes its own starting thrusts). Throws std::runtime_error if no balance is found.
OmniStart omniStart(const OmniInitialState& initial, const omni::OmniMavParams& P);

}  // namespace aerocosim
