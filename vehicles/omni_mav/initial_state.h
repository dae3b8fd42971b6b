#pragma once
/// @file
/// Where an omni run starts (InitialState): the plant's initial state and the command held
/// before the controller's first one, which is also where the controller's precompensator
/// starts (Sec. V: f(0) = thrust_scale * f_e with f_e = fbar (49), u_v = 0).

#include <array>

#include "models/omni_mav/params.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {

struct Start {
  std::array<double, 27> x{};  ///< Plant's mechanical state
  std::array<double, 6> u{};   ///< f2..f5 [N], u_v [rad/s]
};

/// P: the plant's true parameters, or the controller's nominal ones (fbar differs by 5 %).
Start startOf(const InitialState& initial, const Params& P);

}  // namespace aerocosim::omni_mav
