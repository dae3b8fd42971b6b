#pragma once
/// @file
/// Provenance of a run: which build ran it (version, git revision and whether the tree was
/// dirty, build type and day), on which host, launched by which command line, and when. These
/// are facts of the launch, not of the experiment: like the run id they differ between two
/// runs of the same scenario and seed, so payload comparisons leave them out.

#include <string>
#include <vector>

namespace aerocosim {

struct Provenance {
  std::string version;
  std::string revision;
  bool dirty = false;
  std::string build_type;
  std::string build_date;    ///< YYYY-MM-DD (UTC)
  std::string host;          ///< host name of the process that recorded it
  std::string command_line;  ///< the launch as typed (see launchCommandLine)
  std::string started_utc;   ///< wall clock when recorded, ISO 8601 UTC ("2026-12-14T02:21:51Z")
};

/// This build's provenance, with this host, the given command line and the time now.
Provenance currentProvenance(const std::string& command_line);

/// "0.1.0 (revision 9123782abcde-dirty, Release build of 2026-12-14)".
std::string versionLine();

/// One word for the shell: as it is when it holds nothing the shell reads, else in single quotes.
std::string shellQuoted(const std::string& word);
/// The words of a command line joined, each shell-quoted where it needs to be.
std::string joinCommandLine(const std::vector<std::string>& words);

/// The command line that launched this run: the one `aerocosim run` recorded in the environment
/// (AEROCOSIM_LAUNCH, inherited by the processes it starts and by the inner launcher of a
/// --netns run), or else this process's own.
std::string launchCommandLine(const std::vector<std::string>& own_words);
/// Records this process's command line as the launch's for every process it starts, unless a
/// launch is already recorded (an outer launcher's).
void recordLaunchCommandLine(const std::vector<std::string>& words);

}  // namespace aerocosim
