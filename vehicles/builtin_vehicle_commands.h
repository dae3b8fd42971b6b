#pragma once
/// @file
/// Registers the vehicles' own commands (cosim/vehicle_commands.h; idempotent). Only the
/// `aerocosim` tool calls it: the processes never link what only a command needs.

namespace aerocosim {

void registerBuiltinVehicleCommands();

}  // namespace aerocosim
