#include "tools/sweep/sweep_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include <yaml-cpp/yaml.h>

#include "cosim/scenario.h"
#include "tools/cli/cli_util.h"
#include "tools/run/scenario_catalog.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kKeys = {"scenario",  "grid",           "set",          "seeds",
                                        "base_seed", "jobs",           "multiprocess", "netns",
                                        "keep_logs", "controller_cmd", "realtime",     "unstable_error_m",
                                        "out"};

/// A value as the YAML text an override takes: a scalar as written, a sequence in flow style.
std::string yamlText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

template <typename T>
T scalar(const YAML::Node& n, const std::string& where, const std::string& what) {
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw ScenarioError(where + ": must be " + what);
  }
}

}  // namespace

bool isSweepFile(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["scenario"];
  } catch (const YAML::Exception&) {
    // Not YAML: a sweep file by its top-level `scenario:` key (readSweepFile then names the
    // syntax error), else a scenario (the scenario loader says what is wrong with it).
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("scenario:", 0) == 0) return true;
    return false;
  }
}

SweepFile readSweepFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw ScenarioError(path + ": a sweep file is a map (scenario:, grid:, seeds:, ...)");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      throw ScenarioError(path + ": unknown key '" + key + "'" + didYouMean(key, kKeys) +
                          "; a sweep file takes scenario, grid, set, seeds, base_seed, jobs, multiprocess, netns, "
                          "keep_logs, controller_cmd, realtime, unstable_error_m, out");
  }
  SweepFile f;
  // The scenario: beside the sweep file, else as `run` finds it (a path or a name).
  const std::string scenario =
      scalar<std::string>(root["scenario"], path + ": scenario", "a file or a scenario's name");
  const fs::path beside = fs::path(path).parent_path() / scenario;
  std::error_code ec;
  f.spec.scenario_path = fs::is_regular_file(beside, ec) ? beside.string() : findScenario(scenario);
  if (const YAML::Node grid = root["grid"]) {
    if (!grid.IsMap()) throw ScenarioError(path + ": grid: must map scenario keys to lists of values");
    for (const auto& kv : grid) {
      SweepAxis axis{kv.first.as<std::string>(), {}};
      const std::string where = path + ": grid: " + axis.key;
      if (!kv.second.IsSequence() || kv.second.size() == 0)
        throw ScenarioError(where + ": must be a non-empty list of values (e.g. [3, 8, 30])");
      for (const auto& v : kv.second) axis.values.push_back(yamlText(v));
      f.spec.axes.push_back(axis);
    }
  }
  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap()) throw ScenarioError(path + ": set: must map scenario keys to values");
    for (const auto& kv : set) f.spec.fixed.push_back({kv.first.as<std::string>(), yamlText(kv.second)});
  }
  if (const YAML::Node seeds = root["seeds"]) {
    if (seeds.IsSequence()) {
      for (const auto& s : seeds) f.spec.seeds.push_back(scalar<uint64_t>(s, path + ": seeds", "integers >= 0"));
      if (f.spec.seeds.empty()) throw ScenarioError(path + ": seeds: an empty list (give N or a list of seeds)");
      if (root["base_seed"]) throw ScenarioError(path + ": base_seed goes with seeds: N, not with a list of seeds");
    } else {
      const int n = scalar<int>(seeds, path + ": seeds", "a count (1 or more) or a list of seeds");
      if (n < 1) throw ScenarioError(path + ": seeds: must be 1 or more, got " + std::to_string(n));
      if (static_cast<std::size_t>(n) > kMaxSweepPoints)
        throw ScenarioError(path + ": seeds: " + std::to_string(n) + " is over the limit of " +
                            std::to_string(kMaxSweepPoints) + " points a sweep may have");
      uint64_t base = 0;
      if (root["base_seed"])
        base = scalar<uint64_t>(root["base_seed"], path + ": base_seed", "an integer >= 0");
      else
        base = loadScenarioFile(f.spec.scenario_path).seed;
      f.spec.seeds = consecutiveSeeds(base, n);
    }
  } else if (root["base_seed"]) {
    throw ScenarioError(path + ": base_seed needs seeds: N");
  }
  if (root["jobs"]) {
    f.jobs = scalar<int>(root["jobs"], path + ": jobs", "a count of runs at a time (1 or more)");
    if (*f.jobs < 1) throw ScenarioError(path + ": jobs: must be 1 or more, got " + std::to_string(*f.jobs));
  }
  auto flag = [&](const char* key, bool& into) {
    if (root[key]) into = scalar<bool>(root[key], path + ": " + key, "true or false");
  };
  flag("multiprocess", f.spec.multiprocess);
  flag("netns", f.spec.netns);
  flag("keep_logs", f.spec.keep_logs);
  if (root["controller_cmd"])
    f.spec.controller_cmd = scalar<std::string>(root["controller_cmd"], path + ": controller_cmd", "a command");
  if (root["realtime"]) {
    f.spec.realtime = scalar<double>(root["realtime"], path + ": realtime", "a speed (sim s per wall s)");
    if (!(f.spec.realtime >= 1e-3 && f.spec.realtime <= 1e3))
      throw ScenarioError(path + ": realtime: give a speed from 0.001 to 1000 (sim s per wall s)");
  }
  if (root["unstable_error_m"]) {
    f.spec.unstable_error_m =
        scalar<double>(root["unstable_error_m"], path + ": unstable_error_m", "a distance [m] > 0");
    if (!(f.spec.unstable_error_m > 0)) throw ScenarioError(path + ": unstable_error_m: must be > 0");
  }
  if (root["out"]) f.out_dir = scalar<std::string>(root["out"], path + ": out", "a directory");
  return f;
}

}  // namespace aerocosim
