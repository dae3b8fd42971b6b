#pragma once
/// @file
/// `aerocosim compare`: runs of one vehicle side by side. The vehicle's package prints its own
/// table (and the named tables of `--table`, cosim/vehicle_commands.h); a vehicle without one
/// gets every numeric metric, a row each, a column per run.

#include <string>
#include <vector>

namespace aerocosim {

/// Prints the table (or JSON: every run's metrics); table: one of the vehicle's named tables,
/// "" for its default. Returns the exit code.
int compareCommand(const std::vector<std::string>& run_dirs, bool json, const std::string& table = "");

}  // namespace aerocosim
