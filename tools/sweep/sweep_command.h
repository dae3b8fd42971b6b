#pragma once
/// @file
/// `aerocosim sweep` (and `sweep collect`, `sweep run-point`).

#include "tools/cli/command.h"

namespace aerocosim {

void registerSweepCommands(CLI::App& app, Commands& commands);

}  // namespace aerocosim
