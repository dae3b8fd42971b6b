#pragma once
/// @file
/// The true plant's parameters: the nominal ones with the seeded deviations of
/// vehicle.deviations (stream "plant.deviations"). The plant, the sensors and the analysis
/// each draw them and get the same values.

#include <cstdint>

#include "models/planar_quadrotor/params.h"
#include "vehicles/planar_quadrotor/config.h"

namespace aerocosim::planar_quadrotor {

Params trueParameters(const Config& vehicle, uint64_t seed);
inline Params trueParameters(const Scenario& s) { return trueParameters(configOf(s), s.seed); }

}  // namespace aerocosim::planar_quadrotor
