#pragma once
/// @file
/// The commands that put a run on a live bus: `spy` (lcm-spy), `replay`, `logplayer-gui`.

#include "tools/cli/command.h"

namespace aerocosim {

void registerLiveCommands(CLI::App& app, Commands& commands);

}  // namespace aerocosim
