#pragma once
/// @file
/// Deterministic identities: the run id (hash of the resolved scenario) and the seeds of
/// every random stream, derived from the scenario seed and the stream's name.

#include <cstdint>
#include <string>

#include "cosim/scenario.h"

namespace aerocosim {

/// FNV-1a 64-bit hash.
uint64_t hash64(const std::string& text);
/// Run id of a resolved scenario text (which contains the seed), as a positive int64.
int64_t runIdOf(const std::string& resolved_scenario_yaml);
/// The same of a scenario (through its resolved text).
int64_t runIdOf(const Scenario& scenario);
/// Seed of a named random stream ("plant.deviations", "sensor.noise", ...).
uint64_t streamSeed(uint64_t scenario_seed, const std::string& stream);

}  // namespace aerocosim
