#include "tools/compare.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "tools/log_analysis.h"

namespace aerocosim {

int compareCommand(const std::vector<std::string>& run_dirs, bool json) {
  std::vector<RunMetrics> runs;
  try {
    for (const auto& d : run_dirs) runs.push_back(analyzeRun(d));
  } catch (const std::exception& e) {
    std::cerr << "aerocosim compare: " << e.what() << std::endl;
    return 1;
  }
  if (json) {
    nlohmann::json all = nlohmann::json::array();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      nlohmann::json j = toJson(runs[i]);
      j["run"] = run_dirs[i];
      all.push_back(j);
    }
    std::cout << all.dump(2) << "\n";
    return 0;
  }
  std::printf("%-28s %-4s %11s %11s %10s %10s %10s %10s %10s %9s %9s %9s\n", "run", "case", "rms pos mm",
              "rms th12 deg", "effort u_t", "effort u_r", "effort tau", "peak link", "peak motor", "link/mot",
              "sat u_r s", "sat tau s");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunMetrics& m = runs[i];
    std::string name = run_dirs[i];
    if (name.size() > 28) name = "..." + name.substr(name.size() - 25);
    std::printf("%-28s %-4s %11.2f %11.3f %10.1f %10.3f %10.3f %10.3f %10.3f %9.2f %9.2f %9.2f\n", name.c_str(),
                m.case_name.c_str(), m.rms_error_position * 1000, m.rms_error[2] * 180 / M_PI, m.effort[0],
                m.effort[1], m.effort[2], m.peak_link_rate, m.peak_motor_rate,
                m.peak_motor_rate > 0 ? m.peak_link_rate / m.peak_motor_rate : 0.0, m.saturation_s[1],
                m.saturation_s[2]);
  }
  std::printf("(effort: int u^2 dt in N^2 s and N^2 m^2 s; peak rates in rad/s)\n");
  return 0;
}

}  // namespace aerocosim
