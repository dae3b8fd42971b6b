#pragma once
/// @file
/// The offline commands on run directories: `info`, `analyze`, `export`, `compare`, `diff`.

#include "tools/cli/command.h"

namespace aerocosim {

void registerAnalysisCommands(CLI::App& app, Commands& commands);

}  // namespace aerocosim
