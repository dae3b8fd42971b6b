#include "tools/reproduce/reproduce.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cosim/metrics_json.h"
#include "cosim/output_file.h"
#include "tools/cli/cli_util.h"
#include "tools/report/html_text.h"
#include "tools/report/report.h"
#include "tools/reproduce/design_curve.h"
#include "tools/reproduce/paper_file.h"
#include "tools/reproduce/row_verdict.h"
#include "tools/run/launcher.h"

namespace aerocosim {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// One `aerocosim run` of an experiment (one seed).
struct RunJob {
  std::string experiment;
  std::string dir;  ///< the run directory
  std::vector<std::string> args;
  int exit_code = -1;
  double wall_s = 0.0;
  bool expect_lost = false;
  bool probe = false;  ///< a command printing JSON (to dir + ".json"), not a run

  std::string outputFile() const { return probe ? dir + ".json" : dir + ".txt"; }
};

std::vector<RunJob> jobsOf(const PaperFile& f, const std::string& out, bool quick) {
  std::vector<RunJob> jobs;
  for (const PaperExperiment& e : f.experiments) {
    if (!e.probe.empty()) {
      RunJob j;
      j.experiment = e.name;
      j.probe = true;
      j.dir = out + "/runs/" + e.name;
      j.args = {executableDir() + "/aerocosim"};
      j.args.insert(j.args.end(), e.probe.begin(), e.probe.end());
      jobs.push_back(j);
    }
    if (e.scenario.empty()) continue;  // a plan: read, not run
    std::map<std::string, std::string> set = e.set;
    if (quick)
      for (const auto& [k, v] : e.quick_set) set[k] = v;
    std::vector<int64_t> seeds = quick && !e.quick_seeds.empty() ? e.quick_seeds : e.seeds;
    const bool scenario_seed = seeds.empty();
    if (scenario_seed) seeds.push_back(-1);
    for (int64_t seed : seeds) {
      RunJob j;
      j.experiment = e.name;
      j.expect_lost = e.expect_lost;
      j.dir = out + "/runs/" + e.name + (scenario_seed ? "" : "-seed" + std::to_string(seed));
      j.args = {executableDir() + "/aerocosim", "run", e.scenario, "--inprocess", "--no-progress", "--out", j.dir};
      if (!scenario_seed) j.args.insert(j.args.end(), {"--seed", std::to_string(seed)});
      for (const auto& [k, v] : set) j.args.insert(j.args.end(), {"--set", k + "=" + v});
      if (e.expect_lost) j.args.push_back("--expect-lost");
      jobs.push_back(j);
    }
  }
  return jobs;
}

pid_t start(const RunJob& j) { return startLogged(j.args, j.outputFile(), "aerocosim reproduce"); }

/// Runs every job, `jobs` at a time; each one's exit code and wall time.
void runAll(std::vector<RunJob>& all, int jobs, bool progress) {
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0, done = 0;
  while (done < all.size()) {
    while (next < all.size() && static_cast<int>(running.size()) < jobs) {
      running[start(all[next])] = {next, Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    RunJob& j = all[it->second.first];
    j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    j.wall_s = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    ++done;
    if (progress)
      std::cerr << "aerocosim reproduce: " << done << "/" << all.size() << " " << fs::path(j.dir).filename().string()
                << ": exit " << j.exit_code << " (" << j.wall_s << " s)" << std::endl;
  }
}

std::string slug(const std::string& item) {
  std::string s;
  for (char c : item)
    if (std::isalnum(static_cast<unsigned char>(c)))
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string verdictClass(const std::string& v) {
  if (v.rfind("reproduced", 0) == 0) return "ok";
  if (v == "qualitatively") return "partly";
  if (v == "contradicted") return "no";
  return "na";
}

std::string page(const PaperFile& f, const nlohmann::json& doc) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Reproducing " << htmlText(f.title)
    << "</title>\n<style>body{font-family:sans-serif;margin:1.5em;max-width:90em}table{border-collapse:collapse}"
       "td,th{border:1px solid #bbb;padding:.3em .5em;vertical-align:top;font-size:.92em}th{background:#eee}"
       ".ok{background:#d4f4d4}.partly{background:#fff3c4}.no{background:#f8d0d0}.na{background:#eee}"
       ".count{display:inline-block;margin-right:1.2em}</style></head><body>\n";
  o << "<h1>Reproducing: " << htmlText(f.title) << "</h1>\n<p>" << htmlText(f.authors) << ", " << htmlText(f.identifier)
    << ". Paper file <code>" << htmlText(doc["paper_file"].get<std::string>()) << "</code>; "
    << (doc["quick"].get<bool>() ? "<b>quick</b> (short runs, fewer seeds)" : "full") << " run, " << doc["runs"].size()
    << " runs and probes in " << pageValue(doc["run_time_s"]) << " s.</p>\n<p>";
  for (const auto& [verdict, n] : doc["verdicts"].items())
    o << "<span class=\"count " << verdictClass(verdict) << "\">" << htmlText(verdict) << ": " << n << "</span>";
  o << "</p>\n<table><tr><th>item</th><th>the paper says</th><th>paper</th><th>ours</th><th>verdict</th>"
       "<th>note, cause</th><th>runs</th><th>figure</th></tr>\n";
  for (const auto& row : doc["rows"]) {
    const std::string verdict = row["verdict"].get<std::string>();
    o << "<tr><td>" << htmlText(row["item"].get<std::string>()) << "</td><td>" << htmlText(row.value("claim", ""))
      << "</td><td>" << htmlText(pageValue(row.value("paper", nlohmann::json()))) << "</td><td>";
    if (row.contains("ours") && row["ours"].value("verdict", "") == "lost")
      o << "lost";
    else if (row.contains("ours") && row["ours"].contains("value"))
      o << htmlText(pageValue(row["ours"]["value"]));
    else if (row.contains("ours") && row["ours"].contains("a"))
      o << htmlText(pageValue(row["ours"]["a"].value("value", nlohmann::json()))) << " / "
        << htmlText(pageValue(row["ours"]["b"].value("value", nlohmann::json())));
    o << "</td><td class=\"" << verdictClass(verdict) << "\">" << htmlText(verdict) << "</td><td>"
      << htmlText(row.value("note", ""));
    if (row.contains("cause"))
      o << "<br><b>cause:</b> "
        << (row["cause"].is_null() ? "<i>not found yet</i>" : htmlText(row["cause"].get<std::string>()));
    o << "</td><td>";
    for (const auto& r : row.value("run_dirs", nlohmann::json::array()))
      o << "<a href=\"" << htmlText(r.get<std::string>()) << "\">"
        << htmlText(fs::path(r.get<std::string>()).filename().string()) << "</a> ";
    if (row.contains("plan"))
      o << "plan <code>" << htmlText(fs::path(row["plan"].get<std::string>()).filename().string()) << "</code>";
    o << "</td><td>";
    if (row.contains("figure")) o << "<a href=\"" << htmlText(row["figure"].get<std::string>()) << "\">report</a>";
    o << "</td></tr>\n";
  }
  o << "</table>\n" << curvesSection(doc["curves"]) << "</body></html>\n";
  return o.str();
}

}  // namespace

int reproduceCommand(const ReproduceOptions& o) {
  PaperFile f;
  try {
    f = readPaperFile(findPaperFile(o.paper));
    for (PaperExperiment& e : curveExperiments(f)) f.experiments.push_back(std::move(e));
  } catch (const std::invalid_argument& e) {
    std::cerr << "aerocosim reproduce: " << e.what() << std::endl;
    return 2;
  }
  if (fs::exists(o.out_dir) && !(fs::is_directory(o.out_dir) && fs::is_empty(o.out_dir))) {
    std::cerr << "aerocosim reproduce: --out " << o.out_dir
              << " exists and is not empty (nothing is overwritten); give a new directory" << std::endl;
    return 2;
  }
  const auto t0 = Clock::now();
  fs::create_directories(o.out_dir + "/runs");
  std::vector<RunJob> jobs = jobsOf(f, o.out_dir, o.quick);
  runAll(jobs, std::max(1, o.jobs), o.progress);

  ExperimentMetrics metrics;
  nlohmann::json runs = nlohmann::json::array();
  std::map<std::string, std::vector<std::string>> dirs_of;
  std::set<std::string> incomplete;  // runs whose log ends before their duration (the plant stopped them)
  bool failed = false;
  for (const RunJob& j : jobs) {
    metrics[j.experiment].push_back(jsonFileOrNull(j.probe ? j.outputFile() : j.dir + "/summary.json"));
    dirs_of[j.experiment].push_back(fs::path(j.probe ? j.outputFile() : j.dir).lexically_relative(o.out_dir).string());
    if (metrics[j.experiment].back().is_object() && !metrics[j.experiment].back().value("complete", true))
      incomplete.insert(dirs_of[j.experiment].back());
    // A lost vehicle is a result where the experiment expects it (exit 0 then); a run the plant
    // stopped (exit 1 with a verdict) is a result too; anything else is a failure to report.
    const nlohmann::json& m = metrics[j.experiment].back();
    const bool result = j.probe ? j.exit_code == 0 && m.is_object()
                                : j.exit_code == 0 || j.exit_code == 3 ||
                                      (j.exit_code == 1 && m.is_object() && m.contains("verdict") && j.expect_lost);
    if (!result) failed = true;
    std::vector<std::string> command = j.args;  // as a person types it, in DIR
    command[0] = "aerocosim";
    if (!j.probe) command[6] = dirs_of[j.experiment].back();  // --out's value
    runs.push_back({{"experiment", j.experiment},
                    {"probe", j.probe},
                    {"dir", dirs_of[j.experiment].back()},
                    {"command", command},
                    {"exit_code", j.exit_code},
                    {"wall_s", j.wall_s},
                    {"result", result}});
  }
  for (const PaperExperiment& e : f.experiments)
    if (!e.plan.empty()) metrics[e.name].push_back(jsonFileOrNull(e.plan));

  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, int> verdicts;
  std::map<std::string, std::set<std::string>> item_dirs;  // the runs behind each figure or table
  for (const PaperRow& row : f.rows) {
    nlohmann::json j = judgeRow(row, metrics);
    nlohmann::json run_dirs = nlohmann::json::array();
    for (const std::string& e : row.experiments()) {
      for (const std::string& d : dirs_of[e]) {
        run_dirs.push_back(d);
        item_dirs[row.item].insert(d);
      }
      if (const PaperExperiment* x = f.experiment(e); x && !x->plan.empty()) j["plan"] = x->plan_as_written;
    }
    j["run_dirs"] = run_dirs;
    ++verdicts[j["verdict"].get<std::string>()];
    rows.push_back(j);
  }
  // In the paper's order: figures, then tables, as paper.items lists them.
  std::map<std::string, std::size_t> order;
  for (std::size_t i = 0; i < f.items.size(); ++i) order[f.items[i]] = i;
  std::stable_sort(rows.begin(), rows.end(), [&](const nlohmann::json& a, const nlohmann::json& b) {
    return order[a["item"].get<std::string>()] < order[b["item"].get<std::string>()];
  });
  // A report per figure or table, of the runs behind its rows (a run that left no log is skipped).
  std::set<std::string> reported;
  if (o.figures)
    for (const auto& [item, dirs] : item_dirs) {
      ReportOptions r;
      // A run the plant stopped (the paper's controller losing its vehicle) leaves an incomplete
      // log: the report shows it and exits 1, which is the result, not a failure.
      bool any_incomplete = false;
      for (const std::string& d : dirs)
        if (fs::exists(o.out_dir + "/" + d + "/log.lcm")) {
          r.inputs.push_back(o.out_dir + "/" + d);
          any_incomplete |= incomplete.count(d) > 0;
        }
      if (r.inputs.empty()) continue;
      r.out_dir = o.out_dir + "/figures/" + slug(item);
      r.title = f.title.substr(0, 40) + "...: " + item;
      const int code = reportCommand(r);
      if (code != 0 && !(code == 1 && any_incomplete)) {
        std::cerr << "aerocosim reproduce: the report of " << item << " exited " << code << std::endl;
        failed = true;
      }
      if (fs::exists(r.out_dir + "/index.html")) reported.insert(item);
    }
  for (auto& row : rows)
    if (reported.count(row["item"].get<std::string>()))
      row["figure"] = "figures/" + slug(row["item"].get<std::string>()) + "/index.html";

  nlohmann::json curves = evaluateCurves(f, metrics, dirs_of);
  if (o.figures) try {
      drawCurves(curves, o.out_dir);
    } catch (const std::runtime_error& e) {
      std::cerr << "aerocosim reproduce: the design curves: " << e.what() << std::endl;
      failed = true;
    }

  nlohmann::json doc = {
      {"paper", {{"title", f.title}, {"authors", f.authors}, {"identifier", f.identifier}, {"items", f.items}}},
      {"paper_file", fs::path(f.path).filename().string()},
      {"quick", o.quick},
      {"run_time_s", std::chrono::duration<double>(Clock::now() - t0).count()},
      {"verdicts", verdicts},
      {"rows", rows},
      {"curves", curves},
      {"runs", runs}};
  OutputFile json(o.out_dir + "/reproduce.json");
  json.stream() << doc.dump(2) << "\n";
  json.commit();
  OutputFile html(o.out_dir + "/index.html");
  html.stream() << page(f, doc);
  html.commit();

  const auto probes = std::count_if(jobs.begin(), jobs.end(), [](const RunJob& j) { return j.probe; });
  std::printf("reproduce %s: %zu rows (%zu figures and tables), %zu runs and %zu probes in %.1f s -> %s/index.html\n",
              fs::path(f.path).stem().c_str(), rows.size(), f.items.size(), jobs.size() - probes,
              static_cast<std::size_t>(probes), doc["run_time_s"].get<double>(), o.out_dir.c_str());
  for (const auto& [v, n] : verdicts) std::printf("  %-28s %d\n", v.c_str(), n);
  for (const auto& c : curves) {
    std::size_t points = 0, counted = 0;
    for (const auto& s : c["series"])
      for (const auto& p : s["points"]) {
        ++points;
        counted += p["counts"].get<bool>() ? 1 : 0;
      }
    std::printf("  curve %s: %zu of %zu points\n", c["name"].get<std::string>().c_str(), counted, points);
  }
  for (const auto& row : rows)
    if (row["verdict"] == "contradicted")
      std::printf("  contradicted: %s: %s\n    cause: %s\n", row["item"].get<std::string>().c_str(),
                  row["claim"].get<std::string>().c_str(),
                  row["cause"].is_null() ? "NOT FOUND YET" : row["cause"].get<std::string>().c_str());
  if (failed) {
    for (const auto& r : runs)
      if (!r["result"].get<bool>())
        std::cerr << "aerocosim reproduce: run " << r["dir"].get<std::string>() << " failed (exit "
                  << r["exit_code"].get<int>() << "; " << o.out_dir << "/" << r["dir"].get<std::string>()
                  << ".txt says why)" << std::endl;
    return 1;
  }
  return 0;
}

}  // namespace aerocosim
