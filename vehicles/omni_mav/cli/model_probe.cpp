#include "vehicles/omni_mav/cli/model_probe.h"

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "controller/omni_mav/closed_loop.h"
#include "cosim/option_numbers.h"
#include "models/omni_mav/equilibrium.h"
#include "models/omni_mav/model.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {
namespace {

template <int N>
Eigen::Matrix<double, N, 1> vectorOf(const std::vector<double>& v, const std::string& option, const std::string& what,
                                     bool optional_zero = true) {
  if (v.empty() && optional_zero) return Eigen::Matrix<double, N, 1>::Zero();
  return finiteVectorOption(v, N, option, what);
}

std::vector<double> asVector(const Eigen::VectorXd& x) { return std::vector<double>(x.data(), x.data() + x.size()); }

void print(const nlohmann::json& j, bool json) {
  if (json) {
    std::cout << j.dump() << "\n";
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) std::cout << it.key() << ": " << it.value().dump() << "\n";
}

}  // namespace

/// The closed loop for a person: the slowest modes, then the spread in degrees and newtons.
void printClosedLoop(const nlohmann::json& j) {
  std::printf("%s closed loop at the equilibrium: %s (max Re %.4f 1/s)\n", j["design"].get<std::string>().c_str(),
              j["stable"].get<bool>() ? "stable" : "UNSTABLE", j["max_real_part"].get<double>());
  std::printf("slowest modes (eigenvalue 1/s, damping, share of base/pendula/servos/thrusts/integral):\n");
  int shown = 0;
  for (const auto& m : j["modes"]) {
    if (shown++ == 12) break;
    std::printf("  %9.4f %+9.4fi  %5.3f   %4.2f %4.2f %4.2f %4.2f %4.2f\n", m["re"].get<double>(),
                m["im"].get<double>(), m["damping"].get<double>(), m["base"].get<double>(), m["pendula"].get<double>(),
                m["servos"].get<double>(), m["thrusts"].get<double>(), m["integral"].get<double>());
  }
  if (!j.contains("stationary_std")) return;
  const auto& s = j["stationary_std"];
  const auto row = [](const char* name, const nlohmann::json& v, double scale, const char* unit) {
    std::printf("  %-20s", name);
    for (const auto& x : v) std::printf(" %9.4f", x.get<double>() * scale);
    std::printf("  %s\n", unit);
  };
  std::printf("stationary std under the actuator noise (27), %s reading (l %g, k %g, step %g s):\n",
              j["noise"]["reading"].get<std::string>().c_str(), j["noise"]["l"].get<double>(),
              j["noise"]["k"].get<double>(), j["noise"]["step_s"].get<double>());
  row("position x y z", s["position_m"], 1000.0, "mm");
  row("attitude x y z", s["attitude_rad"], 180.0 / M_PI, "deg");
  row("joints q21..q42", s["joints_rad"], 180.0 / M_PI, "deg");
  row("servos q51 q52", s["servos_rad"], 180.0 / M_PI, "deg");
  row("thrust cmd f2..f5", s["thrust_commands_n"], 1.0, "N");
  row("prop axis 2..5", s["propeller_axis_rad"], 180.0 / M_PI, "deg");
}

int modelProbe(const std::string& what, const ProbeOptions& o) {
  try {
    Design design;
    if (!parseDesign(o.design, design))
      throw std::invalid_argument("--design must be PJD1 or PJD2, not '" + o.design + "'");
    Params P = nominalParams(design);
    overrideParams(P, o.params);
    nlohmann::json j;
    j["design"] = designName(design);
    if (!o.params.empty()) j["params"] = o.params;
    if (what == "accel") {
      State s;
      s.p = vectorOf<3>(o.p, "p", "x,y,z in m, world");
      if (!o.quat.empty()) {
        const Eigen::Vector4d q = vectorOf<4>(o.quat, "quat", "w,x,y,z");
        // Scaled by its largest entry before the norm is taken: 1e200,1e200,0,0 is the 90 deg roll
        // that 1,1,0,0 is (its squared norm would overflow to infinity, the rotation to identity).
        const double largest = q.cwiseAbs().maxCoeff();
        if (largest == 0.0) throw std::invalid_argument("--quat must not be zero");
        s.R = rotationFromQuaternion<double>(q / largest);
      }
      s.v = vectorOf<3>(o.v, "v", "m/s, world");
      s.w = vectorOf<3>(o.w, "w", "rad/s, world");
      s.qt = vectorOf<6>(o.qt, "qt", "q21,q22,q31,q32,q41,q42 in rad");
      s.qtd = vectorOf<6>(o.qtd, "qtd", "their rates in rad/s");
      s.q5 = vectorOf<2>(o.q5, "q5", "q51,q52 in rad");
      Input u;
      u.f = vectorOf<4>(o.f, "f", "f2,f3,f4,f5 in N", false);
      u.uv = vectorOf<2>(o.uv, "uv", "u_v1,u_v2 in rad/s");
      const Accel a = accelerations(P, s, u);
      j["p_dd"] = asVector(a.p_dd);
      j["w_d"] = asVector(a.w_d);
      j["qt_dd"] = asVector(a.qt_dd);
    } else if (what == "closed-loop") {
      // As a scenario's rpy_deg (the one convention: R = Rx(roll) Ry(pitch) Rz(yaw)).
      const Eigen::Matrix3d R = rotationXyzDeg(vectorOf<3>(o.rpy_deg, "rpy", "roll,pitch,yaw in degrees"));
      if (o.noise != "per_step" && o.noise != "white")
        throw std::invalid_argument("--noise must be per_step or white, not '" + o.noise + "'");
      for (const auto& [name, value] :
           {std::pair{"--kp", o.kp}, {"--kd", o.kd}, {"--ka", o.ka}, {"--noise-k", o.noise_k}, {"--step", o.step_s}})
        if (!(value > 0.0) || !std::isfinite(value))
          throw std::invalid_argument(std::string(name) + " must be a positive number");
      if (!(o.ki >= 0.0) || !(o.noise_l >= 0.0) || !std::isfinite(o.ki) || !std::isfinite(o.noise_l))
        throw std::invalid_argument("--ki and --noise-l must be finite numbers >= 0");
      ControllerGains g;
      g.Kp.setConstant(o.kp);
      g.Kd_bar.setConstant(o.kd);
      g.Ka_bar.setConstant(o.ka);
      g.KI.setConstant(o.ki);
      const double q = noiseIntensity(o.noise_l, o.noise_k, o.noise == "per_step", o.step_s);
      const ClosedLoop c = analyzeClosedLoop(P, R, g, o.noise_k, q);
      j["equilibrium_exists"] = c.equilibrium_exists;
      if (c.equilibrium_exists) {
        j["stable"] = c.max_real_part < 0.0;
        j["max_real_part"] = c.max_real_part;
        nlohmann::json modes = nlohmann::json::array();
        for (const ClosedLoopMode& m : c.modes)
          modes.push_back({{"re", m.eigenvalue.real()},
                           {"im", m.eigenvalue.imag()},
                           {"damping", m.damping},
                           {"base", m.base},
                           {"pendula", m.pendula},
                           {"servos", m.servos},
                           {"thrusts", m.thrusts},
                           {"integral", m.integral}});
        j["modes"] = modes;
        j["noise"] = {
            {"reading", o.noise}, {"l", o.noise_l}, {"k", o.noise_k}, {"step_s", o.step_s}, {"white_intensity", q}};
        if (c.max_real_part < 0.0)
          j["stationary_std"] = {
              {"position_m", asVector(c.position_std_m)},      {"attitude_rad", asVector(c.attitude_std_rad)},
              {"joints_rad", asVector(c.joint_std_rad)},       {"servos_rad", asVector(c.servo_std_rad)},
              {"thrust_commands_n", asVector(c.thrust_std_n)}, {"propeller_axis_rad", asVector(c.tilt_std_rad)}};
      }
      if (!o.json && c.equilibrium_exists) {
        printClosedLoop(j);
        return 0;
      }
    } else {
      // As a scenario's rpy_deg (the one convention: R = Rx(roll) Ry(pitch) Rz(yaw)).
      const Eigen::Matrix3d R = rotationXyzDeg(vectorOf<3>(o.rpy_deg, "rpy", "roll,pitch,yaw in degrees"));
      const Equilibrium e = equilibrium(P, R);
      j["exists"] = e.exists;
      if (e.exists) {
        j["q_te"] = asVector(e.q_te);
        j["q_5e"] = asVector(e.q_5e);
        j["f_e"] = asVector(e.f_e);
        j["thrust_ratio"] = e.thrust_ratio;
        j["internal_force_excess"] = e.internal_force_excess;
        // Def. 1: the thrust spent beyond what holds the weight, i.e. on forces that cancel.
        j["internal_force_n"] = e.internal_force_excess * P.m_tot() * P.g;
        j["max_acceleration"] = e.max_acceleration;
      } else {
        j["reason"] = e.reason;
      }
    }
    print(j, o.json);
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "aerocosim model " << what << ": " << e.what() << std::endl;
    return 2;
  }
}

}  // namespace aerocosim::omni_mav
