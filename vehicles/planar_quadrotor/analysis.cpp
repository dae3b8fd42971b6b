#include "vehicles/planar_quadrotor/analysis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "aerocosim/reference_t.hpp"

#include "cosim/reference_coverage.h"
#include "cosim/run_log.h"  // decodeChecked: logged bytes are not trusted
#include "cosim/verdict.h"
#include "vehicles/planar_quadrotor/channels.h"
#include "vehicles/planar_quadrotor/config.h"

namespace aerocosim::planar_quadrotor {

Analyzer::Analyzer(const Scenario& s)
    : limits_(configOf(s).limits), controller_period_ticks_(s.controllerPeriodTicks()), step_s_(s.stepSeconds()) {}

void Analyzer::onPlantState(const plant_state_t& s) {
  if (s.nq != 3 || s.nv != 3 || s.nu != 2) return;  // not this vehicle's state
  truth_.add(s.header.tick, {s.q[0], s.q[1], s.q[2]});
  last_tick_ = std::max(last_tick_, s.header.tick);
  const double ut = s.u_applied[0], ur = s.u_applied[1];
  peak_thrust_ = any_state_ ? std::max(peak_thrust_, ut) : ut;
  lowest_thrust_ = any_state_ ? std::min(lowest_thrust_, ut) : ut;
  peak_torque_ = std::max(peak_torque_, std::fabs(ur));
  peak_theta_ = std::max(peak_theta_, std::fabs(s.q[2]));
  peak_theta_dot_ = std::max(peak_theta_dot_, std::fabs(s.v[2]));
  any_state_ = true;
}

void Analyzer::onMessage(const std::string& channel, const void* data, int size) {
  if (channel != vehicle_channels::kReference) return;
  reference_t r;
  if (!decodeChecked(data, size, r)) return;
  reference_.add(r.header.tick, {r.y[0], r.y[1]});
}

void Analyzer::finish(nlohmann::json& j) {
  const VerdictLimits limits = verdictLimitsOf(j);
  std::array<double, 2> sq{}, max_error{};
  double sq_p = 0.0, max_p = 0.0;
  int64_t samples = 0;
  std::optional<LostVehicle> lost;  // the earliest crossing of a limit
  std::vector<int64_t> compared;    // the ticks with both a reference and a state
  forEachCommonTick(
      reference_, truth_, [&](int64_t tick, const std::array<double, 2>& yd, const std::array<double, 3>& x) {
        compared.push_back(tick);
        double e2 = 0.0;
        for (int i = 0; i < 2; ++i) {
          const double e = yd[i] - x[i];
          sq[i] += e * e;
          max_error[i] = std::max(max_error[i], std::fabs(e));
          e2 += e * e;
        }
        sq_p += e2;
        max_p = std::max(max_p, std::sqrt(e2));
        if (std::sqrt(e2) > limits.position_error_m)
          lost =
              earlier(lost, LostVehicle{tick * step_s_, "position error [m]", std::sqrt(e2), limits.position_error_m});
        samples++;
      });
  for (const auto& [tick, x] : truth_.byTick())
    if (std::fabs(x[2]) > limits.attitude_rad)
      lost = earlier(lost, LostVehicle{tick * step_s_, "attitude |theta| [rad]", std::fabs(x[2]), limits.attitude_rad});
  writeVerdict(j, lost);
  auto rms = [&](double sum) { return samples > 0 ? std::sqrt(sum / samples) : 0.0; };
  j["rms_error"]["x"] = rms(sq[0]);
  j["rms_error"]["z"] = rms(sq[1]);
  j["rms_error"]["p"] = rms(sq_p);
  j["max_error"]["x"] = max_error[0];
  j["max_error"]["z"] = max_error[1];
  j["max_error"]["p"] = max_p;
  j["reference_samples"] = samples;
  j["tracking_error_m"] = max_p;
  j["thrust_n"] = {
      {"peak", peak_thrust_}, {"lowest", lowest_thrust_}, {"peak_ratio_to_limit", peak_thrust_ / limits_.thrust_max_n}};
  j["torque_nm"] = {{"peak", peak_torque_}, {"peak_ratio_to_limit", peak_torque_ / limits_.torque_max_nm}};
  j["peak_attitude_rad"] = peak_theta_;
  j["peak_attitude_rate_radps"] = peak_theta_dot_;
  auto head = [&](const char* name, const char* unit, double value) {
    j["headline"].push_back({{"name", name}, {"unit", unit}, {"value", value}});
  };
  head("rms_p", "m", rms(sq_p));
  head("max_p", "m", max_p);
  head("peak_theta", "rad", peak_theta_);
  head("peak_u_t", "N", peak_thrust_);
  failTrackingUnlessCovered(j, std::move(compared), last_tick_, controller_period_ticks_, vehicle_channels::kReference,
                            [](const std::string& name) { return name == "rms_p" || name == "max_p"; });
}

std::string Analyzer::humanSummary(const nlohmann::json& j) const {
  auto mm = [&](const char* key, const char* out) { return j[key][out].get<double>() * 1000.0; };
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  if (j["tracking_error_m"].is_null())
    o << "  tracking: not measured (a failed metric, below)\n";
  else
    o << "  tracking RMS / max: x " << mm("rms_error", "x") << " / " << mm("max_error", "x") << " mm, z "
      << mm("rms_error", "z") << " / " << mm("max_error", "z") << " mm, p " << mm("rms_error", "p") << " / "
      << mm("max_error", "p") << " mm\n";
  o << "  thrust " << j["thrust_n"]["lowest"].get<double>() << " .. " << j["thrust_n"]["peak"].get<double>()
    << " N, peak torque " << j["torque_nm"]["peak"].get<double>() << " Nm, peak attitude "
    << j["peak_attitude_rad"].get<double>() * 180.0 / M_PI << " deg\n";
  return o.str();
}

}  // namespace aerocosim::planar_quadrotor
