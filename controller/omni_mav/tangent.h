#pragma once
/// @file
/// The omni model's first-order forward-mode dual numbers: the project's Tangent
/// (models/math/tangent.h), under the name the omni code has always used.

#include "models/math/tangent.h"

namespace aerocosim::omni_mav {
using aerocosim::Tangent;
}  // namespace aerocosim::omni_mav
