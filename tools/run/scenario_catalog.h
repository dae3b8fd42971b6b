#pragma once
/// @file
/// Scenarios by name: `aerocosim run rc_tracking` finds rc_tracking.yaml in the current
/// directory, then in the installed share directory (<prefix>/share/aerocosim/scenarios,
/// beside the executable's bin/), then in the source tree this build came from;
/// `aerocosim scenarios` lists them with their descriptions.

#include <string>
#include <vector>

namespace aerocosim {

struct ScenarioEntry {
  std::string name;  ///< file name without .yaml
  std::string path;
  std::string description;  ///< the first sentence of the file's leading comment
};

/// The directories searched, in order (those that exist).
std::vector<std::string> scenarioDirectories();

/// `arg` itself when it is a file; else the first NAME.yaml (or NAME when it ends in .yaml) in
/// scenarioDirectories(). Throws ScenarioError naming what was looked for, where, and the
/// nearest known name.
std::string findScenario(const std::string& arg);

/// Every scenario of scenarioDirectories(), each name once (the one findScenario would take),
/// sorted by name. In the current directory only YAML files that read as scenarios count.
std::vector<ScenarioEntry> listScenarios();

/// The first sentence of a file's leading comment block (its "# " lines joined, up to the first
/// full stop that ends a word, or the end of the paragraph), "" if there is none.
std::string leadingSentence(const std::string& path);

}  // namespace aerocosim
