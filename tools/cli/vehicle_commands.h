#pragma once
/// @file
/// `aerocosim model TYPE PROBE` and `aerocosim plan ...`: the vehicles' own commands
/// (cosim/vehicle_commands.h), each under the subcommand its package names.

#include "tools/cli/command.h"

namespace aerocosim {

void registerVehicleHookCommands(CLI::App& app, Commands& commands);

}  // namespace aerocosim
