#pragma once
/// @file
/// Where an omni run starts (OmniInitialState): the plant's initial state and the command held
/// before the controller's first one, which is also where the controller's precompensator
/// starts (Sec. V: f(0) = thrust_scale * f_e with f_e = fbar (49), u_v = 0).

#include <array>

#include "models/omni_mav/omni_mav_params.h"
#include "vehicles/omni_mav/omni_config.h"

namespace aerocosim {

struct OmniStart {
  std::array<double, 27> x{};  ///< OmniPlantModel's mechanical state
  std::array<double, 6> u{};   ///< f2..f5 [N], u_v [rad/s]
};

/// P: the plant's true parameters, or the controller's nominal ones (fbar differs by 5 %).
OmniStart omniStart(const OmniInitialState& initial, const omni::OmniMavParams& P);

}  // namespace aerocosim
