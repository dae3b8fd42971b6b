#pragma once
/// @file
/// The plant's true parameters: nominal + Table IV deviations, drawn from the scenario seed.

#include "cosim/scenario.h"

namespace aerocosim {

/// Each deviation is drawn uniformly in [-value, +value] (relative ones scale the nominal
/// value) from the stream "plant.deviations"; disabled deviations return the nominal set.
PvtolArmParams trueParameters(const Scenario& s);

}  // namespace aerocosim
