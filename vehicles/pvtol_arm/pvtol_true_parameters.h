#pragma once
/// @file
/// The true plant's parameters: the nominal ones with Table IV's deviations drawn from the
/// scenario seed (stream "plant.deviations"). Every component that needs the truth (plant,
/// sensors, the analysis) draws the same values.

#include "models/pvtol_arm/pvtol_arm_params.h"
#include "vehicles/pvtol_arm/pvtol_config.h"

namespace aerocosim {

PvtolArmParams trueParameters(const PvtolConfig& vehicle, uint64_t seed);
inline PvtolArmParams trueParameters(const Scenario& s) { return trueParameters(pvtolConfig(s), s.seed); }

}  // namespace aerocosim
