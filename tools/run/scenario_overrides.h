#pragma once
/// @file
/// Scenario values from the command line: `run --set KEY=VALUE` and `sweep --vary KEY=V1,V2`
/// name a key of the resolved scenario by its dotted path with [i] indices ("seed",
/// "vehicle.params.d1[0]", "vehicle.params.ke") and give YAML (a scalar or a flow sequence).

#include <string>
#include <vector>

#include "cosim/scenario.h"

namespace aerocosim {

struct Override {
  std::string key;
  std::string value;  ///< YAML
};

/// "KEY=VALUE" -> override; throws std::invalid_argument naming `option` and the text.
Override parseOverride(const std::string& text, const std::string& option);

/// "k1=v1, k2=v2", for messages.
std::string describe(const std::vector<Override>& overrides);

/// The resolved scenario text with each key's value replaced, in order. Throws ScenarioError
/// naming the key (and the nearest existing one) when the scenario has no such key.
std::string applyOverrides(const std::string& resolved_yaml, const std::vector<Override>& overrides);

/// Loads and validates a scenario file with the overrides applied (none: the file as it is);
/// throws ScenarioError naming the file, the key and the value that is not allowed.
Scenario loadScenarioWithOverrides(const std::string& path, const std::vector<Override>& overrides);

}  // namespace aerocosim
