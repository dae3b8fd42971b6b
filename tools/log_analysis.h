#pragma once
/// @file
/// Offline analysis of a run's LCM log: tracking errors of the flat outputs against the
/// reference, control effort, time in saturation, lost messages, real-time factor.

#include <nlohmann/json.hpp>

#include <array>
#include <map>
#include <string>

namespace aerocosim {

struct RunMetrics {
  std::string case_name;
  int64_t seed = 0;
  int64_t run_id = 0;
  double duration_s = 0.0;
  bool center_of_mass = false;         ///< the reference is of p_c (RG, EG laws), not of P_M
  std::array<double, 3> rms_error{};   ///< x [m], z [m], theta12 [rad] of the reference's point
  std::array<double, 3> max_error{};
  double rms_error_position = 0.0;     ///< [m] Euclidean error of that point
  double max_error_position = 0.0;
  std::array<double, 3> effort{};      ///< int u_i^2 dt: [N^2 s], [N^2 m^2 s], [N^2 m^2 s]
  std::array<double, 3> saturation_s{};
  double peak_link_rate = 0.0;         ///< [rad/s] max |theta12'|
  double peak_motor_rate = 0.0;        ///< [rad/s] max |theta1m'| (= the link for a rigid joint)
  double peak_pvtol_rate = 0.0;        ///< [rad/s] max |theta1'|
  std::array<double, 3> work{};        ///< [J] work done by u_t, u_r, tau over the run
  double energy_change = 0.0;          ///< [J] E(end) - E(0)
  double energy_balance_error = 0.0;   ///< [J] max over the run of |E(t) - E(0) - total work(t)|
  double peak_spring_deflection = 0.0; ///< [rad] max |theta12 - theta1m|
  double peak_elastic_energy = 0.0;    ///< [J]
  int64_t lost_messages = 0;
  double real_time_factor = 0.0;
  double wall_s = 0.0;
  int64_t reference_samples = 0;
  std::map<std::string, int64_t> messages_per_channel;
};

/// Reads DIR/log.lcm; throws std::runtime_error naming the file if it is missing or unreadable.
RunMetrics analyzeRun(const std::string& run_dir);
/// JSON keys name the flat outputs: x_m, z_m, theta12 and p_m (RC, EC), or x_c, z_c,
/// theta12 and p_c (RG, EG).
nlohmann::json toJson(const RunMetrics& m);
/// A few lines for a terminal.
std::string humanSummary(const RunMetrics& m);

/// Where a run directory keeps its log.
std::string logPathOf(const std::string& run_dir);

}  // namespace aerocosim
