#pragma once
/// @file
/// `aerocosim run`, `aerocosim scenarios` and `aerocosim rerun-controller`.

#include "tools/cli/command.h"

namespace aerocosim {

/// argv: the whole command line (a run records it in its provenance).
void registerRunCommands(CLI::App& app, Commands& commands, int argc, char** argv);

}  // namespace aerocosim
