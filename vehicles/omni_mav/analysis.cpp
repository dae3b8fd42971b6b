#include "vehicles/omni_mav/analysis.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <Eigen/Geometry>

#include "aerocosim/plant_state_t.hpp"

#include "cosim/verdict.h"
#include "models/omni_mav/equilibrium.h"
#include "models/omni_mav/model.h"

namespace aerocosim::omni_mav {
namespace {

/// The angle of the rotation between two attitudes [rad].
double attitudeError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& actual) {
  return Eigen::AngleAxisd(desired.transpose() * actual).angle();
}

}  // namespace

Analyzer::Analyzer(const Scenario& s) : config_(configOf(s)), phases_(config_.phases.size()) {}

void Analyzer::onMessage(const std::string&, const void*, int) {}  // the set-points are the scenario's

void Analyzer::onPlantState(const plant_state_t& m) {
  if (m.nq != 15 || m.n_extra < 5) return;  // not an omni state
  Sample s;
  s.t = m.header.sim_time_ns * 1e-9;
  s.p = Eigen::Vector3d(m.q[0], m.q[1], m.q[2]);
  s.R = Eigen::Quaterniond(m.q[3], m.q[4], m.q[5], m.q[6]).normalized().toRotationMatrix();
  s.q_t.assign(m.q.begin() + 7, m.q.begin() + 13);
  s.q5.assign(m.q.begin() + 13, m.q.begin() + 15);
  s.max_tilt = std::max({m.extra[0], m.extra[1], m.extra[2], m.extra[3]});
  omni_mav::State st;
  st.p = s.p;
  st.R = s.R;
  st.qt = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(s.q_t.data());
  st.q5 = Eigen::Map<const Eigen::Vector2d>(s.q5.data());
  const auto props = omni_mav::propellers(config_.params, st);
  for (int i = 0; i < 4; ++i) s.axes[i] = props[i].axis;
  s.thrust_ratio = m.extra[4];
  const std::size_t phase = config_.phaseAt(s.t);
  PhaseResult& ph = phases_[phase];
  const Phase& sp = config_.phases[phase];
  const Eigen::Matrix3d R_sp = rotationXyzDeg(sp.rpy_deg);
  if (!ph.seen) {
    ph.p0 = s.p;
    ph.R0 = s.R;
  }
  excess_.push_back({s.t, (sp.p - s.p).norm() - (sp.p - ph.p0).norm(),
                     attitudeError(R_sp, s.R) - attitudeError(R_sp, ph.R0), static_cast<int>(phase)});
  const double e_p = (sp.p - s.p).norm(), e_r = attitudeError(R_sp, s.R);
  ph.position_sq += e_p * e_p;
  ph.attitude_sq += e_r * e_r;
  ph.samples++;
  ph.seen = true;
  ph.last = s;
  ph.window.push_back(s);
  while (!ph.window.empty() && ph.window.front().t < s.t - kWindowS) ph.window.pop_front();
}

void Analyzer::finish(nlohmann::json& j) {
  // A set-point step makes a large error right after it by design: what is judged is how far
  // the error goes past the step (Excess).
  const VerdictLimits limits = verdictLimitsOf(j);
  std::optional<LostVehicle> lost;
  for (const Excess& e : excess_) {
    const std::string in = " past the step of phase " + std::to_string(e.phase);
    if (e.position_m > limits.position_error_m)
      lost = LostVehicle{e.t, "position error" + in + " [m]", e.position_m, limits.position_error_m};
    else if (e.attitude_rad > limits.attitude_rad)
      lost = LostVehicle{e.t, "attitude error" + in + " [rad]", e.attitude_rad, limits.attitude_rad};
    if (lost) break;
  }
  nlohmann::json phases = nlohmann::json::array();
  nlohmann::json last;
  double position_sq = 0.0, attitude_sq = 0.0;  // the whole run, each phase against its own set-point
  int64_t samples = 0;
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    const PhaseResult& ph = phases_[i];
    if (!ph.seen) continue;
    const Phase& sp = config_.phases[i];
    double ratio = 0.0, tilt = 0.0;
    std::array<Eigen::Vector3d, 4> axis_sum;
    axis_sum.fill(Eigen::Vector3d::Zero());
    for (const Sample& s : ph.window) {
      ratio += s.thrust_ratio;
      tilt += s.max_tilt;
      for (int k = 0; k < 4; ++k) axis_sum[k] += s.axes[k];
    }
    double steady_tilt = 0.0;
    for (const Eigen::Vector3d& a : axis_sum)
      steady_tilt = std::max(steady_tilt, std::acos(std::clamp(a.normalized().z(), -1.0, 1.0)));
    const double n = static_cast<double>(ph.window.size());
    nlohmann::json r;
    r["phase"] = i;
    r["t0_s"] = sp.t0_s;
    r["t_end_s"] = ph.last.t;
    r["position_error_m"] = (sp.p - ph.last.p).norm();
    // The whole phase, its step's transient included (the same in runs that fly alike).
    r["rms_position_error_m"] = std::sqrt(ph.position_sq / static_cast<double>(ph.samples));
    r["rms_attitude_error_rad"] = std::sqrt(ph.attitude_sq / static_cast<double>(ph.samples));
    position_sq += ph.position_sq;
    attitude_sq += ph.attitude_sq;
    samples += ph.samples;
    r["attitude_error_rad"] = attitudeError(rotationXyzDeg(sp.rpy_deg), ph.last.R);
    r["thrust_ratio"] = ratio / n;
    // What the equilibrium solver predicts at the attitude reached (true parameters; the ratio
    // does not depend on where the phase's set-point is, only on the base's tilt).
    const Equilibrium eq = omni_mav::equilibrium(trueParameters(config_), ph.last.R);
    r["equilibrium_thrust_ratio"] = eq.exists ? nlohmann::json(eq.thrust_ratio) : nlohmann::json(nullptr);
    r["max_propeller_tilt_rad"] = tilt / n;
    r["steady_propeller_tilt_rad"] = steady_tilt;
    r["q_t_rad"] = ph.last.q_t;
    r["q5_rad"] = ph.last.q5;
    phases.push_back(r);
    last = r;
  }
  writeVerdict(j, lost);
  j["phases"] = phases;
  if (!last.is_null()) {
    j["final_position_error_m"] = last["position_error_m"];
    j["final_attitude_error_rad"] = last["attitude_error_rad"];
    j["thrust_ratio"] = last["thrust_ratio"];
    j["max_propeller_tilt_rad"] = last["max_propeller_tilt_rad"];
    j["steady_propeller_tilt_rad"] = last["steady_propeller_tilt_rad"];
    j["tracking_error_m"] = last["position_error_m"];
    j["rms_position_error_m"] = std::sqrt(position_sq / static_cast<double>(samples));
    j["rms_attitude_error_rad"] = std::sqrt(attitude_sq / static_cast<double>(samples));
    auto head = [&](const char* name, const char* unit, const nlohmann::json& value) {
      j["headline"].push_back({{"name", name}, {"unit", unit}, {"value", value}});
    };
    head("final_position_error", "m", last["position_error_m"]);
    head("final_attitude_error", "rad", last["attitude_error_rad"]);
    head("thrust_ratio", "-", last["thrust_ratio"]);
    head("steady_propeller_tilt", "rad", last["steady_propeller_tilt_rad"]);
    head("max_propeller_tilt", "rad", last["max_propeller_tilt_rad"]);
  }
}

std::string Analyzer::humanSummary(const nlohmann::json& j) const {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  for (const auto& r : j["phases"]) {
    o << "  phase " << r["phase"].get<int>() << " (" << std::setprecision(1) << r["t0_s"].get<double>() << "-"
      << r["t_end_s"].get<double>() << " s): position error " << std::setprecision(2)
      << r["position_error_m"].get<double>() * 1000 << " mm, attitude error " << std::setprecision(3)
      << r["attitude_error_rad"].get<double>() * 180 / M_PI << " deg; last " << kWindowS << " s: thrust ratio "
      << std::setprecision(4) << r["thrust_ratio"].get<double>() << " (equilibrium ";
    if (r["equilibrium_thrust_ratio"].is_null())
      o << "none";
    else
      o << r["equilibrium_thrust_ratio"].get<double>();
    o << "), propeller tilt " << std::setprecision(3) << r["steady_propeller_tilt_rad"].get<double>() * 180 / M_PI
      << " deg (mean axis), " << r["max_propeller_tilt_rad"].get<double>() * 180 / M_PI
      << " deg (mean of the largest)\n";
  }
  return o.str();
}

}  // namespace aerocosim::omni_mav
