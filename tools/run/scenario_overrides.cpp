#include "tools/run/scenario_overrides.h"

#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "tools/cli/cli_util.h"

namespace aerocosim {
namespace {

std::vector<std::string> keysOf(const YAML::Node& map, const std::string& prefix) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(prefix + kv.first.as<std::string>());
  return keys;
}

/// The node at a dotted path with optional [i] indices; throws ScenarioError naming the path.
YAML::Node nodeAt(YAML::Node root, const std::string& key) {
  YAML::Node node = root;
  std::stringstream ss(key);
  std::string part, walked;
  while (std::getline(ss, part, '.')) {
    long index = -1;
    const auto br = part.find('[');
    std::string name = part;
    if (br != std::string::npos) {
      name = part.substr(0, br);
      const auto close = part.find(']', br);
      const std::string digits = part.substr(br + 1, close == std::string::npos ? std::string::npos : close - br - 1);
      if (close != part.size() - 1 || digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        throw ScenarioError("key '" + key + "': '" + part + "' is not NAME or NAME[INDEX] (e.g. d1[0])");
      index = std::stol(digits);
    }
    const std::string prefix = walked.empty() ? "" : walked + ".";
    walked = prefix + name;
    if (!node.IsMap() || !node[name]) {
      const std::string hint = node.IsMap() ? didYouMean(walked, keysOf(node, prefix)) : "";
      throw ScenarioError("no key '" + walked + "' in the scenario" + hint +
                          "; keys are those of the resolved scenario.yaml of a run");
    }
    node.reset(node[name]);
    if (index >= 0) {
      if (!node.IsSequence() || index >= static_cast<long>(node.size()))
        throw ScenarioError("'" + walked + "' has no element [" + std::to_string(index) + "]" +
                            (node.IsSequence() ? " (it has " + std::to_string(node.size()) + ")" : " (not a list)"));
      node.reset(node[index]);
    }
  }
  return node;
}

}  // namespace

Override parseOverride(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= text.size())
    throw std::invalid_argument(option + " needs KEY=VALUE (e.g. vehicle.params.d1[0]=0.05 or seed=3), got '" + text +
                                "'");
  return Override{text.substr(0, eq), text.substr(eq + 1)};
}

std::string describe(const std::vector<Override>& overrides) {
  std::string s;
  for (const auto& o : overrides) s += (s.empty() ? "" : ", ") + o.key + "=" + o.value;
  return s;
}

std::string applyOverrides(const std::string& resolved_yaml, const std::vector<Override>& overrides) {
  YAML::Node root = YAML::Load(resolved_yaml);
  for (const auto& o : overrides) {
    YAML::Node target = nodeAt(root, o.key);
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw ScenarioError(o.key + "=" + o.value + ": the value is not YAML (" + e.msg + ")");
    }
    if (!value || value.IsNull())
      throw ScenarioError(o.key + "=" + o.value + ": no value (give a number, a word or a list such as [0, 0.1])");
    target = value;
  }
  YAML::Emitter em;
  em << root;
  return std::string(em.c_str()) + "\n";
}

Scenario loadScenarioWithOverrides(const std::string& path, const std::vector<Override>& overrides) {
  Scenario s = loadScenarioFile(path);
  if (overrides.empty()) return s;
  return parseScenario(applyOverrides(dumpScenario(s, true, true), overrides), path + " with " + describe(overrides));
}

}  // namespace aerocosim
