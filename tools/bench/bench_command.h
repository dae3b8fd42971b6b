#pragma once
/// @file
/// `aerocosim bench`.

#include "tools/cli/command.h"

namespace aerocosim {

void registerBenchCommand(CLI::App& app, Commands& commands);

}  // namespace aerocosim
