#include "vehicles/pvtol_arm/cli/compare_table.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "cosim/metrics_json.h"

namespace aerocosim::pvtol_arm {

void printSideBySide(const std::vector<nlohmann::json>& runs) {
  std::printf("%-28s %-4s %11s %11s %10s %10s %10s %10s %10s %9s %9s %9s\n", "run", "case", "rms pos mm",
              "rms th12 deg", "effort u_t", "effort u_r", "effort tau", "peak link", "peak motor", "link/mot",
              "sat u_r s", "sat tau s");
  for (const nlohmann::json& m : runs) {
    const std::string name = shortRunName(m.value("run", ""));
    const std::string point = m.value("output_point", "p_m");
    std::printf("%-28s %-4s %11.2f %11.3f %10.1f %10.3f %10.3f %10.3f %10.3f %9.2f %9.2f %9.2f\n", name.c_str(),
                m["case"].get<std::string>().c_str(), metricOrNaN(m, "rms_error", point.c_str()) * 1000,
                metricOrNaN(m, "rms_error", "theta12") * 180 / M_PI, metricOrNaN(m, "effort", "u_t"),
                metricOrNaN(m, "effort", "u_r"), metricOrNaN(m, "effort", "tau"), metricOrNaN(m, "peak_rate", "link"),
                metricOrNaN(m, "peak_rate", "motor"), metricOrNaN(m, "link_velocity_amplification"),
                metricOrNaN(m, "saturation_s", "u_r"), metricOrNaN(m, "saturation_s", "tau"));
  }
  std::printf("(effort: int u^2 dt in N^2 s and N^2 m^2 s; peak rates in rad/s)\n");
}

}  // namespace aerocosim::pvtol_arm
