#pragma once
/// @file
/// `aerocosim reproduce PAPER --out DIR [--quick]` on the command line (reproduce.h).

#include "tools/cli/command.h"

namespace aerocosim {

void registerReproduceCommand(CLI::App& app, Commands& commands);

}  // namespace aerocosim
