#pragma once
/// @file
/// `aerocosim model omni_mav accel|equilibrium|closed-loop`: the omni MAV model at a given
/// state, its equilibria and its closed loop there, for debugging and cross-checks against
/// other implementations (conventions: docs/omni_mav.md).

#include <string>
#include <vector>

namespace aerocosim::omni_mav {

struct ProbeOptions {
  std::string design = "PJD1";
  std::vector<double> p, quat, v, w, qt, qtd, q5, f, uv;  ///< world frame; quat (w, x, y, z) base -> world
  std::vector<double> rpy_deg;  ///< equilibrium, closed-loop: R = Rx(roll) Ry(pitch) Rz(yaw), degrees
  // closed-loop: the law's gains (Sec. V; K_I as in the shipped scenarios) and the noise (27)
  double kp = 0.1, kd = 5.5576, ka = 14.9433, ki = 15.0;
  std::string noise = "per_step";  ///< per_step or white (vehicles/omni_mav/config.h)
  double noise_l = 0.1, noise_k = 45.0, step_s = 0.001;
  std::vector<std::string> params;  ///< --param NAME=VALUE: Table II changed (vehicle.params keys)
  bool json = false;
};

/// "accel": {"p_dd", "w_d", "qt_dd"}; "equilibrium": {"exists", "q_te", "q_5e", "f_e",
/// "thrust_ratio", ...}; "closed-loop": the modes of the closed loop linearized at that
/// equilibrium and the stationary spread under the actuator noise (controller/omni_mav/closed_loop.h).
/// Returns the exit code (2 for bad options).
int modelProbe(const std::string& what, const ProbeOptions& o);

}  // namespace aerocosim::omni_mav
