#include "tools/sweep/sweep_collect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "cosim/metrics_json.h"
#include "tools/cli/cli_util.h"
#include "tools/cli/text_table.h"

namespace aerocosim {
namespace {

struct PointResult {
  int exit_code = -1;  ///< -1: no result
  double wall_s = 0;
  std::string status;      ///< stable, unstable, diverged, failed
  std::string error;       ///< why it is not stable/unstable
  nlohmann::json summary;  ///< the run's summary.json (null when there is none)
};

std::string lastLineOf(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

/// Stable or unstable: the run completed, and its largest position error says which. Diverged:
/// the run ended as failed because of what the simulation did (the plant stopped it, or the
/// integrator gave up on a state that ran away): a result of the sweep, not a fault. Failed:
/// anything else (no result, a crash, a signal, bad input, a component that died or hung).
PointResult resultOf(const SweepPlan& plan, std::size_t i) {
  const std::string dir = plan.pointDir(i);
  PointResult r;
  const nlohmann::json point = jsonFileOrNull(dir + "/point.json");
  if (point.is_null()) {
    r.status = "failed";
    r.error = "no result (" + dir + "/point.json): the run has not ended, never started, or its task was lost";
    return r;
  }
  r.exit_code = point.value("exit_code", -1);
  r.wall_s = point.value("wall_s", 0.0);
  r.summary = jsonFileOrNull(dir + "/run/summary.json");
  if (r.exit_code == 0 && r.summary.is_object() && r.summary.value("status", "") == "complete") {
    const auto it = r.summary.find("tracking_error_m");  // null: a failed metric, never a stable run
    const double e =
        it != r.summary.end() && it->is_number() ? it->get<double>() : std::numeric_limits<double>::quiet_NaN();
    r.status = std::isfinite(e) && e <= plan.spec.unstable_error_m ? "stable" : "unstable";
    return r;
  }
  const std::string reason = r.summary.is_object() ? r.summary.value("reason", "") : "";
  r.error = !reason.empty() ? reason : lastLineOf(dir + "/run.txt");
  if (r.error.empty()) r.error = "exit code " + std::to_string(r.exit_code) + ", no output (" + dir + "/run.txt)";
  const bool by_the_plant = r.summary.is_object() && r.summary.value("plant_status", "").rfind("failed", 0) == 0;
  const bool ran_away =
      r.error.find("integrat") != std::string::npos || r.error.find("not finite") != std::string::npos;
  r.status = r.exit_code == 1 && (by_the_plant || ran_away) ? "diverged" : "failed";
  return r;
}

/// (name[unit], json pointer) of the metrics every completed run's summary has.
std::vector<std::pair<std::string, std::string>> metricColumns(const std::vector<PointResult>& results) {
  std::vector<std::pair<std::string, std::string>> columns;
  for (const auto& r : results) {
    if (r.status != "stable" && r.status != "unstable") continue;
    const auto& headline = r.summary["headline"];
    for (std::size_t i = 0; i < headline.size(); ++i)
      columns.emplace_back(headline[i]["name"].get<std::string>() + "[" + headline[i]["unit"].get<std::string>() + "]",
                           "/headline/" + std::to_string(i) + "/value");
    for (auto it = r.summary["effort"].begin(); it != r.summary["effort"].end(); ++it)
      columns.emplace_back("effort_" + it.key(), "/effort/" + it.key());
    for (auto it = r.summary["saturation_s"].begin(); it != r.summary["saturation_s"].end(); ++it)
      columns.emplace_back("saturated_" + it.key() + "[s]", "/saturation_s/" + it.key());
    break;
  }
  return columns;
}

/// How many of the columns are the vehicle's headline metrics (they come first).
std::size_t headlineCount(const std::vector<PointResult>& results) {
  for (const auto& r : results)
    if (r.status == "stable" || r.status == "unstable") return r.summary["headline"].size();
  return 0;
}

bool completed(const PointResult& r) { return r.status == "stable" || r.status == "unstable"; }

double metric(const PointResult& r, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  return r.summary.contains(p) && r.summary.at(p).is_number() ? r.summary.at(p).get<double>()
                                                              : std::numeric_limits<double>::quiet_NaN();
}

struct Spread {
  double mean = NAN, std = NAN, min = NAN, max = NAN;
  int n = 0;
};

/// Over the finite values; std is the sample standard deviation (NaN for fewer than two).
Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  double sum = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    s.min = s.n == 0 ? v : std::min(s.min, v);
    s.max = s.n == 0 ? v : std::max(s.max, v);
    sum += v;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0;
    for (double v : values)
      if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

std::string cell(double v) { return std::isfinite(v) ? shortestNumber(v) : ""; }

}  // namespace

int collectSweep(const SweepPlan& plan) {
  const SweepSpec& spec = plan.spec;
  const bool monte_carlo = !spec.seeds.empty();
  std::vector<PointResult> results;
  for (std::size_t i = 0; i < plan.points.size(); ++i) results.push_back(resultOf(plan, i));
  const auto columns = metricColumns(results);
  try {
    // One row per run.
    nlohmann::json all = nlohmann::json::array();
    OutputFile csv_file(plan.dir + "/sweep.csv");  // the tables appear whole, or not at all
    std::ostream& csv = csv_file.stream();
    csv << "point";
    if (monte_carlo) csv << ",grid_point";
    for (const auto& a : spec.axes) csv << "," << a.key;
    if (monte_carlo) csv << ",seed";
    csv << ",status";
    for (const auto& c : columns) csv << "," << c.first;
    csv << "\n";
    for (std::size_t i = 0; i < plan.points.size(); ++i) {
      const PlannedPoint& p = plan.points[i];
      const PointResult& r = results[i];
      nlohmann::json row;
      row["point"] = p.name;
      row["grid_point"] = p.grid_point;
      row["values"] = nlohmann::json::object();
      for (std::size_t a = 0; a < spec.axes.size(); ++a) row["values"][spec.axes[a].key] = p.values[a];
      if (p.seed) row["seed"] = *p.seed;
      row["status"] = r.status;
      row["exit_code"] = r.exit_code;
      row["wall_s"] = r.wall_s;
      if (completed(r))
        row["summary"] = r.summary;
      else
        row["error"] = r.error;
      all.push_back(row);
      char name[32];
      std::snprintf(name, sizeof(name), "%03zu", i);
      csv << name;
      if (monte_carlo) csv << "," << p.grid_point;
      for (const auto& v : p.values) csv << ",\"" << v << "\"";
      if (monte_carlo) csv << "," << *p.seed;
      csv << "," << r.status;
      for (const auto& c : columns) csv << "," << (completed(r) ? cell(metric(r, c.second)) : "");
      csv << "\n";
    }
    // One row per grid point: the spread over its seeds (the completed runs).
    OutputFile agg_file(plan.dir + "/aggregate.csv");
    std::ostream& agg = agg_file.stream();
    agg << "grid_point";
    for (const auto& a : spec.axes) agg << "," << a.key;
    agg << ",runs,stable,unstable,diverged,failed";
    for (const auto& c : columns)
      for (const char* s : {":mean", ":std", ":min", ":max"}) agg << "," << c.first << s;
    agg << "\n";
    std::vector<std::vector<Spread>> spreads(plan.grid_points);
    for (std::size_t g = 0; g < plan.grid_points; ++g) {
      std::map<std::string, int> counts;
      int runs = 0;
      const std::vector<std::string>* values = nullptr;
      for (std::size_t i = 0; i < plan.points.size(); ++i)
        if (plan.points[i].grid_point == g) ++runs, ++counts[results[i].status], values = &plan.points[i].values;
      agg << g;
      for (const auto& v : *values) agg << ",\"" << v << "\"";
      agg << "," << runs;
      for (const char* s : {"stable", "unstable", "diverged", "failed"}) agg << "," << counts[s];
      for (const auto& c : columns) {
        std::vector<double> xs;
        for (std::size_t i = 0; i < plan.points.size(); ++i)
          if (plan.points[i].grid_point == g && completed(results[i])) xs.push_back(metric(results[i], c.second));
        const Spread s = spreadOf(xs);
        spreads[g].push_back(s);
        agg << "," << cell(s.mean) << "," << cell(s.std) << "," << cell(s.min) << "," << cell(s.max);
      }
      agg << "\n";
    }
    OutputFile json_file(plan.dir + "/sweep.json");
    json_file.stream() << all.dump(2) << "\n";
    csv_file.commit();
    agg_file.commit();
    json_file.commit();

    // On the terminal: the runs, or for a Monte-Carlo each grid point's mean and spread of the
    // vehicle's headline metrics (every metric is in the files), headers never cut.
    const auto number = [](double v) {
      char text[32];
      std::snprintf(text, sizeof(text), "%.6g", v);
      return std::string(text);
    };
    if (!monte_carlo) {
      std::vector<std::string> header = {"point"};
      for (const auto& a : spec.axes) header.push_back(a.key);
      header.push_back("status");
      for (const auto& c : columns) header.push_back(c.first);
      TextTable table(header, 2 + spec.axes.size());
      for (std::size_t i = 0; i < plan.points.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof(name), "%03zu", i);
        std::vector<std::string> row = {name};
        for (const auto& v : plan.points[i].values) row.push_back(v);
        row.push_back(results[i].status);
        if (completed(results[i]))
          for (const auto& c : columns) row.push_back(number(metric(results[i], c.second)));
        else
          row.push_back(results[i].error);
        table.add(row);
      }
      table.print();
    } else {
      std::vector<std::string> header = {"grid"};
      for (const auto& a : spec.axes) header.push_back(a.key);
      header.push_back("ok/runs");
      const std::size_t shown = headlineCount(results);
      for (std::size_t c = 0; c < shown; ++c) header.push_back(columns[c].first + " mean +- std");
      TextTable table(header, 1 + spec.axes.size());
      for (std::size_t g = 0; g < plan.grid_points; ++g) {
        std::vector<std::string> row = {std::to_string(g)};
        int ok = 0, runs = 0;
        for (std::size_t i = 0; i < plan.points.size(); ++i) {
          if (plan.points[i].grid_point != g) continue;
          ++runs;
          ok += completed(results[i]);
          if (runs == 1) row.insert(row.end(), plan.points[i].values.begin(), plan.points[i].values.end());
        }
        row.push_back(std::to_string(ok) + "/" + std::to_string(runs));
        for (std::size_t c = 0; c < shown; ++c)
          row.push_back(number(spreads[g][c].mean) + " +- " + number(spreads[g][c].std));
        table.add(row);
      }
      table.print();
      if (shown < columns.size()) std::printf("(effort and saturation over the seeds: aggregate.csv)\n");
    }
    int failed = 0, diverged = 0;
    for (const auto& r : results) failed += r.status == "failed", diverged += r.status == "diverged";
    if (failed > 0) {
      std::printf("%d of %zu runs FAILED (status failed in sweep.csv; each one's output is in its run.txt):\n", failed,
                  results.size());
      for (std::size_t i = 0; i < results.size(); ++i)
        if (results[i].status == "failed")
          std::printf("  %s (exit code %d): %s\n", plan.pointDir(i).c_str(), results[i].exit_code,
                      results[i].error.c_str());
    }
    if (diverged > 0)
      std::printf("%d of %zu runs diverged (the simulation ran away; see sweep.csv)\n", diverged, results.size());
    std::printf("sweep.csv, aggregate.csv, sweep.json and the point directories are in %s\n", plan.dir.c_str());
    return failed > 0 ? 1 : 0;
  } catch (const std::exception& e) {  // a table could not be written
    std::cerr << "aerocosim sweep: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace aerocosim
