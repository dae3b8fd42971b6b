#pragma once
/// @file
/// Identities: the run id that tells one launch from every other on a bus, the scenario
/// hash that says which experiment it was, and the seeds of every random stream, derived
/// from the scenario seed and the stream's name.

#include <cstdint>
#include <string>

#include "cosim/scenario.h"

namespace aerocosim {

/// FNV-1a 64-bit hash.
uint64_t hash64(const std::string& text);
/// Hash of the resolved scenario without its run id (same experiment, same hash), positive.
int64_t scenarioHash(const Scenario& scenario);
/// The run id messages carry: the launch's (scenario.run_id), or the scenario hash when the
/// scenario was never launched (components built directly, in tests).
int64_t runIdOf(const Scenario& scenario);
/// "<name> (<vehicle type>)": the scenario as messages name it.
std::string scenarioLabel(const Scenario& scenario);
/// Where two resolved scenarios (dumpScenario texts) first differ, e.g. "line 12: 'seed: 1'
/// here, 'seed: 2' there"; "" if they are equal.
std::string firstDifference(const std::string& here, const std::string& there);
/// A fresh positive run id for a launch: different for every call, in every process.
int64_t newRunId();
/// Seed of a named random stream ("plant.deviations", "sensor.noise", ...).
uint64_t streamSeed(uint64_t scenario_seed, const std::string& stream);

}  // namespace aerocosim
