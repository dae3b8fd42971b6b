#include "vehicles/pvtol_arm/analysis.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "aerocosim/event_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/reference_t.hpp"

#include "cosim/channels.h"
#include "cosim/reference_coverage.h"
#include "cosim/run_log.h"  // decodeChecked: logged bytes are not trusted
#include "cosim/verdict.h"
#include "models/pvtol_arm/model.h"
#include "vehicles/pvtol_arm/channels.h"
#include "vehicles/pvtol_arm/config.h"
#include "vehicles/pvtol_arm/true_parameters.h"

namespace aerocosim::pvtol_arm {
namespace {

constexpr const char* kJointOutputs[4] = {"x_m", "z_m", "theta12", "p_m"};
constexpr const char* kComOutputs[4] = {"x_c", "z_c", "theta12", "p_c"};

}  // namespace

Analyzer::Analyzer(const Scenario& s) : truth_(trueParameters(s)) {
  const Config& c = configOf(s);
  const Throw& th = c.throwing;
  throwing_ = th.enabled;
  // Table VI's tasks: a swing hovers and only oscillates the arm (no moves, sines on theta12).
  bool arm_only = c.trajectory.moves.empty() && !c.trajectory.sines.empty();
  for (const auto& sn : c.trajectory.sines) arm_only = arm_only && sn.output == "theta12";
  task_ = th.enabled ? "throw" : c.grasp.enabled ? "grasp" : arm_only ? "swing" : "tracking";
  if (throwing_) planned_throw_m_ = th.loaded->planned_distance_past_ee_m;
  // REFERENCE comes every controller period, or split, every period of the reference process.
  controller_period_ticks_ = s.splitController() ? s.stagePeriodTicks() : s.controllerPeriodTicks();
  step_s_ = s.stepSeconds();
}

void Analyzer::onPlantState(const plant_state_t& s) {
  if (nq_ == 0 && (s.nq == 4 || s.nq == 5)) nq_ = s.nq;
  if (s.nq != nq_ || s.nv != nq_) return;  // not this arm's state
  std::array<double, 5> q{};
  std::copy(s.q.begin(), s.q.end(), q.begin());
  truth_q_.add(s.header.tick, q);
  last_tick_ = std::max(last_tick_, s.header.tick);
  peak_pvtol_rate_ = std::max(peak_pvtol_rate_, std::fabs(s.v[2]));
  peak_link_rate_ = std::max(peak_link_rate_, std::fabs(s.v[3]));
  peak_motor_rate_ = std::max(peak_motor_rate_, std::fabs(s.v[s.nv == 5 ? 4 : 3]));
  if (s.n_extra >= 1) peak_deflection_ = std::max(peak_deflection_, std::fabs(s.extra[0]));
  peak_elastic_energy_ = std::max(peak_elastic_energy_, s.elastic_energy);
}

void Analyzer::onMessage(const std::string& channel, const void* data, int size) {
  if (channel == vehicle_channels::kReference) {
    reference_t r{};  // (zeroed: the compiler cannot see that a failed decode returns first)
    if (!decodeChecked(data, size, r)) return;
    reference_.add(r.header.tick, {r.y[0], r.y[1], r.y[2]});
    center_of_mass_ = r.center_of_mass != 0;
  } else if (throwing_ && channel == channels::forParticipant(channels::kEventPrefix, "plant")) {
    event_t e;
    if (!decodeChecked(data, size, e)) return;
    if (e.kind == "release") released_ = true;
    if (e.kind == "landing") {
      landed_ = true;
      throw_m_ = e.value;  // past the end effector at the release
    }
  }
}

void Analyzer::finish(nlohmann::json& j) {
  const VerdictLimits limits = verdictLimitsOf(j);
  std::array<double, 3> sq{}, max_error{};
  double sq_p = 0.0, max_p = 0.0;
  int64_t samples = 0;
  int64_t lost_tick = INT64_MAX;  // the first tick the position error passed its limit
  double lost_error = 0.0;
  std::vector<int64_t> compared;  // the ticks with both a reference and a state
  forEachCommonTick(reference_, truth_q_,
                    [&](int64_t tick, const std::array<double, 3>& yd, const std::array<double, 5>& truth) {
                      compared.push_back(tick);
                      const Eigen::Map<const Eigen::VectorXd> q(truth.data(), nq_);
                      Eigen::Vector2d position = q.head<2>();
                      if (center_of_mass_) position = pvtol_arm::points(truth_, q, Eigen::VectorXd::Zero(q.size())).p_c;
                      const double y[3] = {position.x(), position.y(), q[3]};
                      double e2_p = 0.0;
                      for (int i = 0; i < 3; ++i) {
                        const double e = yd[i] - y[i];
                        sq[i] += e * e;
                        max_error[i] = std::max(max_error[i], std::fabs(e));
                        if (i < 2) e2_p += e * e;
                      }
                      sq_p += e2_p;
                      max_p = std::max(max_p, std::sqrt(e2_p));
                      if (std::sqrt(e2_p) > limits.position_error_m && tick < lost_tick) {
                        lost_tick = tick;
                        lost_error = std::sqrt(e2_p);
                      }
                      samples++;
                    });
  std::optional<LostVehicle> lost;
  if (lost_tick != INT64_MAX)
    lost = LostVehicle{lost_tick * step_s_, "position error [m]", lost_error, limits.position_error_m};
  int64_t tilt_tick = INT64_MAX;  // the first tick the body tilted past its limit (theta1)
  double tilt = 0.0;
  for (const auto& [tick, q] : truth_q_.byTick())
    if (std::fabs(q[2]) > limits.attitude_rad && tick < tilt_tick) {
      tilt_tick = tick;
      tilt = std::fabs(q[2]);
    }
  if (tilt_tick != INT64_MAX)
    lost = earlier(lost, LostVehicle{tilt_tick * step_s_, "PVTOL attitude |theta1| [rad]", tilt, limits.attitude_rad});
  writeVerdict(j, lost);
  const char* const* names = center_of_mass_ ? kComOutputs : kJointOutputs;
  j["output_point"] = center_of_mass_ ? "p_c" : "p_m";
  for (int i = 0; i < 3; ++i) {
    j["rms_error"][names[i]] = samples > 0 ? std::sqrt(sq[i] / samples) : 0.0;
    j["max_error"][names[i]] = max_error[i];
  }
  j["rms_error"][names[3]] = samples > 0 ? std::sqrt(sq_p / samples) : 0.0;
  j["max_error"][names[3]] = max_p;
  j["peak_rate"]["link"] = peak_link_rate_;
  j["peak_rate"]["motor"] = peak_motor_rate_;
  j["peak_rate"]["pvtol"] = peak_pvtol_rate_;
  j["link_velocity_amplification"] = peak_motor_rate_ > 0 ? peak_link_rate_ / peak_motor_rate_ : 0.0;
  j["peak_spring_deflection"] = peak_deflection_;
  j["peak_elastic_energy"] = peak_elastic_energy_;
  j["reference_samples"] = samples;
  j["tracking_error_m"] = max_p;
  j["task"] = task_;
  if (throwing_) {
    j["throw"] = {{"released", released_},
                  {"landed", landed_},
                  {"planned_distance_past_ee_m", planned_throw_m_},
                  {"throw_distance_m", landed_ ? nlohmann::json(throw_m_) : nlohmann::json()},
                  {"ratio_to_plan",
                   landed_ && planned_throw_m_ > 0 ? nlohmann::json(throw_m_ / planned_throw_m_) : nlohmann::json()}};
    j["throw_distance_m"] = landed_ ? nlohmann::json(throw_m_) : nlohmann::json();
  }
  auto head = [&](const std::string& name, const char* unit, double value) {
    j["headline"].push_back({{"name", name}, {"unit", unit}, {"value", value}});
  };
  head(std::string("rms_") + names[3], "m", j["rms_error"][names[3]]);
  head(std::string("max_") + names[3], "m", max_p);
  head("rms_theta12", "rad", j["rms_error"]["theta12"]);
  head("max_theta12", "rad", max_error[2]);
  if (landed_) head("throw_distance_m", "m", throw_m_);  // last: a run that lands has one more column
  // For reports beside the headline (not sweep columns): what tells the rigid and elastic joints apart.
  auto detail = [&](const std::string& name, const char* unit, const nlohmann::json& value) {
    j["details"].push_back({{"name", name}, {"unit", unit}, {"value", value}});
  };
  for (const char* body : {"link", "motor", "pvtol"})
    detail(std::string("peak_rate_") + body, "rad/s", j["peak_rate"][body]);
  detail("link_velocity_amplification", "-", j["link_velocity_amplification"]);
  detail("peak_spring_deflection", "rad", peak_deflection_);
  detail("peak_elastic_energy", "J", peak_elastic_energy_);
  if (throwing_) {
    if (!landed_) detail("throw_distance_m", "m", nullptr);
    detail("planned_throw_distance_m", "m", planned_throw_m_);
  }
  failTrackingUnlessCovered(j, std::move(compared), last_tick_, controller_period_ticks_, vehicle_channels::kReference,
                            [](const std::string& name) { return name != "throw_distance_m"; });
}

std::string Analyzer::humanSummary(const nlohmann::json& j) const {
  const bool com = j.value("output_point", "p_m") == "p_c";
  const char* const* n = com ? kComOutputs : kJointOutputs;
  auto mm = [&](const char* key, const char* out) { return j[key][out].get<double>() * 1000; };
  auto deg = [&](const char* key) { return j[key]["theta12"].get<double>() * 180 / M_PI; };
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  if (j["tracking_error_m"].is_null())
    o << "  tracking: not measured (a failed metric, below)\n";
  else
    o << "  tracking RMS / max: " << n[0] << " " << mm("rms_error", n[0]) << " / " << mm("max_error", n[0]) << " mm, "
      << n[1] << " " << mm("rms_error", n[1]) << " / " << mm("max_error", n[1]) << " mm, " << n[3] << " "
      << mm("rms_error", n[3]) << " / " << mm("max_error", n[3]) << " mm, theta12 " << deg("rms_error") << " / "
      << deg("max_error") << " deg\n";
  o << "  peak rates: link " << j["peak_rate"]["link"].get<double>() << ", motor "
    << j["peak_rate"]["motor"].get<double>() << ", PVTOL " << j["peak_rate"]["pvtol"].get<double>() << " rad/s\n";
  if (j.contains("throw")) {
    const auto& t = j["throw"];
    if (t["landed"].get<bool>())
      o << "  throw: the object landed " << t["throw_distance_m"].get<double>() << " m past the end effector (planned "
        << t["planned_distance_past_ee_m"].get<double>() << " m, ratio " << t["ratio_to_plan"].get<double>() << ")\n";
    else
      o << "  throw: "
        << (t["released"].get<bool>() ? "released, but the run ended before the object landed"
                                      : "the run ended before the release")
        << "\n";
  }
  if (j["peak_spring_deflection"].get<double>() > 0)
    o << "  spring: peak deflection " << j["peak_spring_deflection"].get<double>() * 180 / M_PI
      << " deg, peak elastic energy " << j["peak_elastic_energy"].get<double>() << " J\n";
  return o.str();
}

}  // namespace aerocosim::pvtol_arm
