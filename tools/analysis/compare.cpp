#include "tools/analysis/compare.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cosim/metrics_json.h"
#include "cosim/vehicle_commands.h"
#include "tools/analysis/log_analysis.h"
#include "tools/cli/cli_util.h"

namespace aerocosim {
namespace {

/// Names the runs whose logs end early (their figures cover only what was logged); 1 if any.
int reportIncomplete(const std::vector<nlohmann::json>& runs) {
  int code = 0;
  for (const nlohmann::json& run : runs)
    if (!run.value("complete", true)) {
      std::fprintf(stderr, "aerocosim compare: %s is incomplete (ends at tick %lld of %lld)\n",
                   run.value("run", "").c_str(), static_cast<long long>(run.value("last_tick", 0)),
                   static_cast<long long>(run.value("expected_ticks", 0)));
      code = 1;
    }
  return code;
}

/// Every numeric metric, flattened to a dotted key ("rms_error.x"), in first-seen order.
void flatten(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& keys) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      flatten(*it, key, keys);
    } else if (it->is_number() && std::find(keys.begin(), keys.end(), key) == keys.end()) {
      keys.push_back(key);
    }
  }
}

/// The generic table: a row per numeric metric, a column per run ("-" where a run has none).
void printMetricRows(const std::vector<nlohmann::json>& runs) {
  std::vector<std::string> keys;
  for (const auto& run : runs) flatten(run, "", keys);
  std::printf("%-40s", "metric");
  for (const auto& run : runs) std::printf(" %28s", shortRunName(run.value("run", "")).c_str());
  std::printf("\n");
  for (const auto& key : keys) {
    std::printf("%-40s", key.c_str());
    const nlohmann::json::json_pointer pointer("/" + [&] {
      std::string p = key;
      for (auto& c : p)
        if (c == '.') c = '/';
      return p;
    }());
    for (const auto& run : runs) {
      if (run.contains(pointer) && run[pointer].is_number())
        std::printf(" %28s", shortestNumber(run[pointer].get<double>()).c_str());
      else
        std::printf(" %28s", "-");
    }
    std::printf("\n");
  }
}

}  // namespace

int compareCommand(const std::vector<std::string>& run_dirs, bool json, const std::string& table) {
  std::vector<nlohmann::json> runs;
  try {
    for (const auto& d : run_dirs) {
      runs.push_back(analyzeRun(d).json);
      runs.back()["run"] = d;
    }
  } catch (const std::exception& e) {
    std::cerr << "aerocosim compare: " << e.what() << std::endl;
    return 1;
  }
  const std::string vehicle = runs[0].value("vehicle", "");
  if (!table.empty() || !json) {
    for (std::size_t i = 1; i < runs.size(); ++i)
      if (runs[i].value("vehicle", "") != vehicle) {
        std::cerr << "aerocosim compare: " << run_dirs[0] << " is a " << vehicle << " run, " << run_dirs[i] << " a "
                  << runs[i].value("vehicle", "") << " run; compare runs of one vehicle (or use --json)" << std::endl;
        return 2;
      }
  }
  const VehicleCommands* commands = findVehicleCommands(vehicle);
  if (!table.empty()) {
    std::vector<std::string> names;
    if (commands)
      for (const auto& t : commands->compareTables()) names.push_back(t.name);
    if (std::find(names.begin(), names.end(), table) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      std::cerr << "aerocosim compare: --table " << table << ": " << vehicle << " runs have "
                << (names.empty() ? "no named tables" : "the tables " + list) << didYouMean(table, names) << std::endl;
      return 2;
    }
  }
  if (commands) {
    // A named table judges incomplete runs itself (Table VI: such a run loses its task).
    if (const auto code = commands->printCompareTable(table, runs, json))
      return table.empty() && !json ? std::max(*code, reportIncomplete(runs)) : *code;
  }
  if (json) {
    std::cout << nlohmann::json(runs).dump(2) << "\n";
    return 0;
  }
  printMetricRows(runs);
  return reportIncomplete(runs);
}

}  // namespace aerocosim
