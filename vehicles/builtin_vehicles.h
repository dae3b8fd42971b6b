#pragma once
/// @file
/// Registers the vehicles of this build (idempotent). Every executable calls it first.

namespace aerocosim {

void registerBuiltinVehicles();

}  // namespace aerocosim
