#include "tools/compare.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "tools/log_analysis.h"
#include "tools/table_vi.h"

namespace aerocosim {
namespace {

/// metrics[a][b] as a number, 0 where the run has no such metric (another vehicle's).
double metric(const nlohmann::json& j, const char* a, const char* b = nullptr) {
  const auto it = j.find(a);
  if (it == j.end()) return 0.0;
  if (!b) return it->is_number() ? it->get<double>() : 0.0;
  const auto jt = it->find(b);
  return jt != it->end() && jt->is_number() ? jt->get<double>() : 0.0;
}

/// Names the runs whose logs end early (their figures cover only what was logged); 1 if any.
int reportIncomplete(const std::vector<nlohmann::json>& runs, const std::vector<std::string>& dirs) {
  int code = 0;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].value("complete", true)) {
      std::fprintf(stderr, "aerocosim compare: %s is incomplete (ends at tick %lld of %lld)\n", dirs[i].c_str(),
                   static_cast<long long>(runs[i].value("last_tick", 0)),
                   static_cast<long long>(runs[i].value("expected_ticks", 0)));
      code = 1;
    }
  return code;
}

std::string shortName(const std::string& dir) { return dir.size() > 28 ? "..." + dir.substr(dir.size() - 25) : dir; }

/// PJD1 and PJD2 side by side, phase by phase: errors, thrust excess over m_tot g (internal
/// force, Def. 1), propeller tilt from the vertical, joint angles at the phase's end.
int printOmniTable(const std::vector<nlohmann::json>& runs, const std::vector<std::string>& dirs) {
  std::printf("%-28s %-5s %5s %10s %10s %13s %10s %10s  %s\n", "run", "design", "phase", "pos err mm", "att err deg",
              "thrust excess %", "tilt deg", "wander deg", "q_t at the end [deg]");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const auto& ph : runs[i]["phases"]) {
      std::string joints;
      for (const auto& q : ph["q_t_rad"]) {
        char b[16];
        std::snprintf(b, sizeof(b), "%s%.2f", joints.empty() ? "" : " ", q.get<double>() * 180 / M_PI);
        joints += b;
      }
      std::printf("%-28s %-5s %5d %10.2f %11.3f %15.3f %10.3f %10.3f  %s\n", shortName(dirs[i]).c_str(),
                  runs[i]["case"].get<std::string>().c_str(), ph["phase"].get<int>(),
                  ph["position_error_m"].get<double>() * 1000, ph["attitude_error_rad"].get<double>() * 180 / M_PI,
                  (ph["thrust_ratio"].get<double>() - 1.0) * 100,
                  ph["steady_propeller_tilt_rad"].get<double>() * 180 / M_PI,
                  ph["max_propeller_tilt_rad"].get<double>() * 180 / M_PI, joints.c_str());
    }
  }
  std::printf("(each phase at its end; over its last %.0f s: mean thrust excess, tilt of the mean propeller axes "
              "from the vertical, mean of the largest instantaneous tilt (wander))\n",
              5.0);
  // The whole run's time at each actuator limit.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::printf("%-28s saturated [s]:", shortName(dirs[i]).c_str());
    for (auto it = runs[i]["saturation_s"].begin(); it != runs[i]["saturation_s"].end(); ++it)
      std::printf(" %s %.2f", it.key().c_str(), it.value().get<double>());
    std::printf("\n");
  }
  return reportIncomplete(runs, dirs);
}

}  // namespace

int compareCommand(const std::vector<std::string>& run_dirs, bool json, bool table_vi) {
  std::vector<nlohmann::json> runs;
  try {
    for (const auto& d : run_dirs) runs.push_back(analyzeRun(d).json);
  } catch (const std::exception& e) {
    std::cerr << "aerocosim compare: " << e.what() << std::endl;
    return 1;
  }
  if (table_vi) {
    std::vector<nlohmann::json> named = runs;
    for (std::size_t i = 0; i < runs.size(); ++i) named[i]["run"] = run_dirs[i];
    const nlohmann::json table = tableVi(named);
    if (json)
      std::cout << table.dump(2) << "\n";
    else
      std::cout << tableViText(table);
    return 0;
  }
  if (json) {
    nlohmann::json all = nlohmann::json::array();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      nlohmann::json j = runs[i];
      j["run"] = run_dirs[i];
      all.push_back(j);
    }
    std::cout << all.dump(2) << "\n";
    return 0;
  }
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (runs[i]["vehicle"] != runs[0]["vehicle"]) {
      std::cerr << "aerocosim compare: " << run_dirs[0] << " is a " << runs[0]["vehicle"].get<std::string>() << " run, "
                << run_dirs[i] << " a " << runs[i]["vehicle"].get<std::string>()
                << " run; compare runs of one vehicle (or use --json)" << std::endl;
      return 2;
    }
  if (runs[0]["vehicle"] == "omni_mav") return printOmniTable(runs, run_dirs);
  std::printf("%-28s %-4s %11s %11s %10s %10s %10s %10s %10s %9s %9s %9s\n", "run", "case", "rms pos mm",
              "rms th12 deg", "effort u_t", "effort u_r", "effort tau", "peak link", "peak motor", "link/mot",
              "sat u_r s", "sat tau s");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::json& m = runs[i];
    const std::string name = shortName(run_dirs[i]);
    const std::string point = m.value("output_point", "p_m");
    std::printf("%-28s %-4s %11.2f %11.3f %10.1f %10.3f %10.3f %10.3f %10.3f %9.2f %9.2f %9.2f\n", name.c_str(),
                m["case"].get<std::string>().c_str(), metric(m, "rms_error", point.c_str()) * 1000,
                metric(m, "rms_error", "theta12") * 180 / M_PI, metric(m, "effort", "u_t"),
                metric(m, "effort", "u_r"), metric(m, "effort", "tau"), metric(m, "peak_rate", "link"),
                metric(m, "peak_rate", "motor"), metric(m, "link_velocity_amplification"),
                metric(m, "saturation_s", "u_r"), metric(m, "saturation_s", "tau"));
  }
  std::printf("(effort: int u^2 dt in N^2 s and N^2 m^2 s; peak rates in rad/s)\n");
  return reportIncomplete(runs, run_dirs);
}

}  // namespace aerocosim
