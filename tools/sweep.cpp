#include "tools/sweep.h"

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "cosim/scenario.h"
#include "tools/cli_util.h"
#include "tools/launcher.h"
#include "tools/scenario_overrides.h"

namespace aerocosim {
namespace {

std::vector<std::string> splitTopLevel(const std::string& s) {
  // Commas split values, except inside [...] (flow sequences such as [0.04, 0.02]).
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

struct Point {
  std::vector<std::string> values;
  std::string dir;
  pid_t pid = -1;
  int exit_code = -1;
  nlohmann::json summary;
  std::string status;
};

std::string firstLineOf(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

SweepAxis parseSweepAxis(const std::string& text) {
  const Override o = parseOverride(text, "--vary");
  SweepAxis a;
  a.key = o.key;
  a.values = splitTopLevel(o.value);
  for (const auto& v : a.values)
    if (v.empty()) throw std::invalid_argument("--vary " + a.key + ": empty value in '" + text + "'");
  return a;
}

int sweepCommand(const SweepOptions& o) {
  std::vector<Point> points;
  std::string base_text;
  try {
    base_text = dumpScenario(loadScenarioFile(o.scenario_path));  // the resolved scenario: every key there
    if (o.axes.empty()) throw std::invalid_argument("give at least one --vary KEY=V1,V2,...");
    // The cartesian product of the axes, first axis slowest.
    std::vector<std::vector<std::string>> combos{{}};
    for (const auto& axis : o.axes) {
      std::vector<std::vector<std::string>> next;
      for (const auto& c : combos)
        for (const auto& v : axis.values) {
          auto d = c;
          d.push_back(v);
          next.push_back(d);
        }
      combos = next;
    }
    if (std::filesystem::exists(o.out_dir))
      throw std::invalid_argument(o.out_dir + " already exists; choose another --out (nothing was overwritten)");
    // Every point is valid before anything is written or run.
    std::vector<std::string> texts;
    for (std::size_t i = 0; i < combos.size(); ++i) {
      std::vector<Override> sets;
      for (std::size_t a = 0; a < o.axes.size(); ++a) sets.push_back(Override{o.axes[a].key, combos[i][a]});
      texts.push_back(applyOverrides(base_text, sets));
      char name[32];
      std::snprintf(name, sizeof(name), "point-%03zu", i);
      Point p;
      p.values = combos[i];
      p.dir = o.out_dir + "/" + name;
      parseScenario(texts.back(), o.scenario_path + ", sweep point " + std::to_string(i) + " (" + describe(sets) + ")");
      points.push_back(p);
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::filesystem::create_directories(points[i].dir);  // throws filesystem_error naming the path
      std::ofstream(points[i].dir + "/scenario-in.yaml") << texts[i];
    }
  } catch (const ScenarioError& e) {
    std::cerr << "aerocosim sweep: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aerocosim sweep: " << e.what() << std::endl;
    return 2;
  }

  // Run the points, `jobs` at a time, each `aerocosim run --inprocess` in its own process.
  const std::string self = executableDir() + "/aerocosim";
  const bool progress = o.progress && isatty(STDERR_FILENO);
  std::size_t next = 0, running = 0, done = 0;
  while (done < points.size()) {
    while (running < static_cast<std::size_t>(std::max(1, o.jobs)) && next < points.size()) {
      Point& p = points[next++];
      p.pid = fork();
      if (p.pid == 0) {
        const std::string log = p.dir + "/run.txt";
        if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) _exit(126);
        execl(self.c_str(), self.c_str(), "run", (p.dir + "/scenario-in.yaml").c_str(), "--inprocess", "--out",
              (p.dir + "/run").c_str(), "--no-progress", static_cast<char*>(nullptr));
        _exit(127);
      }
      ++running;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    for (auto& p : points) {
      if (p.pid != pid) continue;
      p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      --running;
      ++done;
      if (progress) std::fprintf(stderr, "\r  sweep: %zu / %zu points done ", done, points.size());
    }
  }
  if (progress) std::fprintf(stderr, "\n");

  // Tabulate: the vehicle's headline metrics (its analyzer names them), then the effort of
  // each input and the time it spent saturated, for every point; failed points keep their row, with the first error line.
  for (auto& p : points) {
    if (p.exit_code != 0) continue;
    std::ifstream in(p.dir + "/run/summary.json");
    in >> p.summary;
    p.status = p.summary.value("tracking_error_m", 0.0) > o.unstable_error_m ? "unstable" : "stable";
  }
  std::vector<std::pair<std::string, std::string>> columns;  // (name[unit], json pointer)
  for (const auto& p : points) {
    if (p.exit_code != 0) continue;
    const auto& headline = p.summary["headline"];
    for (std::size_t i = 0; i < headline.size(); ++i)
      columns.emplace_back(headline[i]["name"].get<std::string>() + "[" + headline[i]["unit"].get<std::string>() + "]",
                           "/headline/" + std::to_string(i) + "/value");
    for (auto it = p.summary["effort"].begin(); it != p.summary["effort"].end(); ++it)
      columns.emplace_back("effort_" + it.key(), "/effort/" + it.key());
    for (auto it = p.summary["saturation_s"].begin(); it != p.summary["saturation_s"].end(); ++it)
      columns.emplace_back("saturated_" + it.key() + "[s]", "/saturation_s/" + it.key());
    break;
  }
  try {
    nlohmann::json all = nlohmann::json::array();
    OutputFile csv_file(o.out_dir + "/sweep.csv");  // sweep.csv and sweep.json appear whole, or not at all
    std::ostream& csv = csv_file.stream();
    csv << "point";
    for (const auto& a : o.axes) csv << "," << a.key;
    csv << ",status";
    for (const auto& c : columns) csv << "," << c.first;
    csv << "\n";
    std::printf("%-6s", "point");
    for (const auto& a : o.axes) std::printf(" %16s", a.key.c_str());
    std::printf(" %-9s", "status");
    for (const auto& c : columns) std::printf(" %14.14s", c.first.c_str());
    std::printf("\n");
    for (std::size_t i = 0; i < points.size(); ++i) {
      Point& p = points[i];
      nlohmann::json row;
      for (std::size_t a = 0; a < o.axes.size(); ++a) row["values"][o.axes[a].key] = p.values[a];
      if (p.exit_code == 0) {
        row["summary"] = p.summary;
      } else {
        p.status = "diverged";
        row["error"] = firstLineOf(p.dir + "/run.txt");
      }
      row["status"] = p.status;
      all.push_back(row);
      if (!o.keep_logs) std::remove((p.dir + "/run/log.lcm").c_str());
      char name[32];
      std::snprintf(name, sizeof(name), "%03zu", i);
      csv << name;
      std::printf("%-6s", name);
      for (const auto& v : p.values) {
        csv << ",\"" << v << "\"";
        std::printf(" %16s", v.c_str());
      }
      csv << "," << p.status;
      std::printf(" %-9s", p.status.c_str());
      if (p.exit_code != 0) {
        for (std::size_t c = 0; c < columns.size(); ++c) csv << ",";
        std::printf(" %s", row["error"].get<std::string>().c_str());
      } else {
        for (const auto& c : columns) {
          const double v = p.summary.value(nlohmann::json::json_pointer(c.second), 0.0);
          csv << "," << shortestNumber(v);
          std::printf(" %14.6g", v);
        }
      }
      csv << "\n";
      std::printf("\n");
    }
    OutputFile json_file(o.out_dir + "/sweep.json");
    json_file.stream() << all.dump(2) << "\n";
    csv_file.commit();
    json_file.commit();
    std::printf("sweep.csv, sweep.json and the point directories are in %s\n", o.out_dir.c_str());
  } catch (const std::exception& e) {  // sweep.csv or sweep.json could not be written
    std::cerr << "aerocosim sweep: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}

}  // namespace aerocosim
