#pragma once
/// @file
/// The true plant's parameters: the nominal ones with Table IV's deviations drawn from the
/// scenario seed (stream "plant.deviations"). Every component that needs the truth (plant,
/// sensors, the analysis) draws the same values.

#include "models/pvtol_arm/params.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim::pvtol_arm {

Params trueParameters(const Config& vehicle, uint64_t seed);
inline Params trueParameters(const Scenario& s) { return trueParameters(configOf(s), s.seed); }

}  // namespace aerocosim::pvtol_arm
