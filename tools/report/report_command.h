#pragma once
/// @file
/// `aerocosim report`.

#include "tools/cli/command.h"

namespace aerocosim {

void registerReportCommand(CLI::App& app, Commands& commands);

}  // namespace aerocosim
