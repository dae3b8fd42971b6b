#include "tools/sweep/sweep_plan.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cosim/output_file.h"
#include "cosim/run_identity.h"
#include "cosim/scenario.h"
#include "tools/cli/cli_util.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;

/// The cartesian product of the axes' values, first axis slowest.
std::vector<std::vector<std::string>> gridOf(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<std::string>> combos{{}};
  for (const auto& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos)
      for (const auto& v : axis.values) {
        auto d = c;
        d.push_back(v);
        next.push_back(d);
      }
    combos = next;
  }
  return combos;
}

nlohmann::json toJson(const SweepSpec& s) {
  nlohmann::json j;
  j["scenario"] = s.scenario_path;
  j["axes"] = nlohmann::json::array();
  for (const auto& a : s.axes) j["axes"].push_back({{"key", a.key}, {"values", a.values}});
  j["set"] = nlohmann::json::array();
  for (const auto& f : s.fixed) j["set"].push_back({{"key", f.key}, {"value", f.value}});
  j["seeds"] = s.seeds;
  j["multiprocess"] = s.multiprocess;
  j["netns"] = s.netns;
  j["keep_logs"] = s.keep_logs;
  j["controller_cmd"] = s.controller_cmd;
  j["realtime"] = s.realtime;
  j["unstable_error_m"] = s.unstable_error_m;
  return j;
}

SweepSpec specFromJson(const nlohmann::json& j) {
  SweepSpec s;
  s.scenario_path = j.at("scenario").get<std::string>();
  for (const auto& a : j.at("axes")) s.axes.push_back({a.at("key"), a.at("values").get<std::vector<std::string>>()});
  for (const auto& f : j.at("set")) s.fixed.push_back({f.at("key"), f.at("value")});
  s.seeds = j.at("seeds").get<std::vector<uint64_t>>();
  s.multiprocess = j.at("multiprocess");
  s.netns = j.at("netns");
  s.keep_logs = j.at("keep_logs");
  s.controller_cmd = j.value("controller_cmd", std::string());  // absent in plans written before it
  s.realtime = j.value("realtime", 0.0);                        // the same
  s.unstable_error_m = j.at("unstable_error_m");
  return s;
}

}  // namespace

std::string pointLcmUrl(uint64_t base, std::size_t index) {
  const uint64_t g = (base + index) % (254 * 254);
  const uint64_t port = 20000 + ((base >> 16) + index) % 40000;
  return "udpm://239.255." + std::to_string(1 + g / 254) + "." + std::to_string(1 + g % 254) + ":" +
         std::to_string(port) + "?ttl=0&recv_buf_size=4194304";
}

SweepPlan planSweep(const SweepSpec& spec, const std::string& out_dir) {
  if (spec.axes.empty() && spec.seeds.empty())
    throw std::invalid_argument(
        "nothing to sweep: give at least one axis (--vary KEY=V1,V2,... or `grid:`) or "
        "seeds (--seeds N or `seeds:`)");
  if (fs::exists(out_dir))
    throw std::invalid_argument(out_dir + " already exists; choose another --out (nothing was overwritten)");
  SweepPlan plan;
  plan.dir = fs::absolute(out_dir).lexically_normal().string();
  plan.spec = spec;
  plan.spec.scenario_path = fs::absolute(spec.scenario_path).lexically_normal().string();
  // The resolved scenario: every key is there to be set.
  const std::string base_text =
      applyOverrides(dumpScenario(loadScenarioFile(plan.spec.scenario_path), true, true), spec.fixed);
  // The size first: a grid of 10^10 points is refused, not allocated.
  double points = spec.seeds.empty() ? 1.0 : static_cast<double>(spec.seeds.size());
  std::string sizes;
  for (const auto& axis : spec.axes) {
    points *= static_cast<double>(axis.values.size());
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(axis.values.size());
  }
  if (points > static_cast<double>(kMaxSweepPoints))
    throw std::invalid_argument("the sweep has " + shortestNumber(points) + " points (" +
                                (sizes.empty() ? std::string() : sizes + " grid values") +
                                (spec.seeds.empty() ? "" : ", " + std::to_string(spec.seeds.size()) + " seeds") +
                                "), over the limit of " + std::to_string(kMaxSweepPoints) +
                                "; split it into smaller sweeps");
  const auto grid = gridOf(spec.axes);
  plan.grid_points = grid.size();
  const std::size_t per_grid_point = spec.seeds.empty() ? 1 : spec.seeds.size();
  const uint64_t url_base = static_cast<uint64_t>(newRunId());
  // Every point is valid before anything is written or run.
  std::vector<std::string> texts;
  for (std::size_t g = 0; g < grid.size(); ++g)
    for (std::size_t k = 0; k < per_grid_point; ++k) {
      PlannedPoint p;
      const std::size_t i = plan.points.size();
      char name[32];
      std::snprintf(name, sizeof(name), "point-%03zu", i);
      p.name = name;
      p.grid_point = g;
      p.values = grid[g];
      std::vector<Override> sets;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) sets.push_back(Override{spec.axes[a].key, grid[g][a]});
      if (!spec.seeds.empty()) {
        p.seed = spec.seeds[k];
        sets.push_back(Override{"seed", std::to_string(*p.seed)});
      }
      if (spec.multiprocess) p.lcm_url = pointLcmUrl(url_base, i);
      // Checked as the scenario file itself would be (a relative path in a --vary value, e.g. a
      // throw plan, is relative to its folder, as with `run --set`), and written resolved: the
      // point's run reads what was checked, wherever its directory is.
      try {
        texts.push_back(dumpScenario(parseScenario(applyOverrides(base_text, sets), plan.spec.scenario_path), false));
      } catch (const ScenarioError& e) {
        throw ScenarioError(std::string(e.what()) + " (sweep point " + std::to_string(i) + ": " +
                            (sets.empty() ? std::string("no override") : describe(sets)) + ")");
      }
      plan.points.push_back(p);
    }
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    fs::create_directories(plan.pointDir(i));  // throws filesystem_error naming the path
    std::ofstream in(plan.pointDir(i) + "/scenario-in.yaml");
    in << texts[i];
    closeOrThrow(in, plan.pointDir(i) + "/scenario-in.yaml");
  }
  nlohmann::json j;
  j["spec"] = toJson(plan.spec);
  j["grid_points"] = plan.grid_points;
  j["points"] = nlohmann::json::array();
  for (const auto& p : plan.points) {
    nlohmann::json e = {{"name", p.name}, {"grid_point", p.grid_point}, {"values", p.values}};
    if (p.seed) e["seed"] = *p.seed;
    if (!p.lcm_url.empty()) e["lcm_url"] = p.lcm_url;
    j["points"].push_back(e);
  }
  OutputFile out(plan.dir + "/plan.json");
  out.stream() << j.dump(2) << "\n";
  out.commit();
  return plan;
}

SweepPlan loadSweepPlan(const std::string& dir) {
  const std::string path = dir + "/plan.json";
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + " not found: " + dir + " is not a sweep directory (`aerocosim sweep` writes one)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    SweepPlan plan;
    plan.dir = fs::absolute(dir).lexically_normal().string();
    plan.spec = specFromJson(j.at("spec"));
    plan.grid_points = j.at("grid_points");
    for (const auto& e : j.at("points")) {
      PlannedPoint p;
      p.name = e.at("name");
      p.grid_point = e.at("grid_point");
      p.values = e.at("values").get<std::vector<std::string>>();
      if (e.contains("seed")) p.seed = e["seed"].get<uint64_t>();
      p.lcm_url = e.value("lcm_url", "");
      plan.points.push_back(p);
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a sweep plan (" + e.what() + ")");
  }
}

}  // namespace aerocosim
