#pragma once
/// @file
/// How much every aerocosim process says on stderr, through spdlog: `-q` errors and warnings
/// only, the default adds what a run is doing (info), `-v` debug, `-vv` trace. `aerocosim`
/// passes its own setting to the processes it starts. Messages keep their "who: what" text.

#include <string>
#include <vector>

namespace aerocosim {

/// verbose: how many -v; quiet: -q (wins over -v).
void setVerbosity(int verbose, bool quiet);
/// -q was given: a command leaves out what it would say beside its files (a run's summary).
bool quietVerbosity();
/// The flags that give a child process the same setting ({"-q"}, {"-v", "-v"}, or none).
std::vector<std::string> verbosityFlags();

/// printf-style messages at a level (the runtime's diagnostics are composed with printf).
void logWarning(const char* format, ...) __attribute__((format(printf, 1, 2)));
void logInfo(const char* format, ...) __attribute__((format(printf, 1, 2)));
void logDebug(const char* format, ...) __attribute__((format(printf, 1, 2)));
void logError(const std::string& message);

}  // namespace aerocosim
