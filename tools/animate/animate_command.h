#pragma once
/// @file
/// `aerocosim animate`.

#include "tools/cli/command.h"

namespace aerocosim {

void registerAnimateCommand(CLI::App& app, Commands& commands);

}  // namespace aerocosim
