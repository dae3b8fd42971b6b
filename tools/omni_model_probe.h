#pragma once
/// @file
/// `aerocosim model accel --vehicle omni ...` and `aerocosim model equilibrium ...`: the omni
/// MAV model at a given state, and its equilibria, for debugging and cross-checks against
/// other implementations (conventions: docs/omni_mav.md).

#include <string>
#include <vector>

namespace aerocosim {

struct OmniProbeOptions {
  std::string design = "PJD1";
  std::vector<double> p, quat, v, w, qt, qtd, q5, f, uv;  ///< world frame; quat (w, x, y, z) base -> world
  std::vector<double> rpy_deg;  ///< equilibrium: R = Rz(Y) Ry(P) Rx(R), degrees
  bool json = false;
};

/// "accel": {"p_dd", "w_d", "qt_dd"}; "equilibrium": {"exists", "q_te", "q_5e", "f_e",
/// "thrust_ratio", ...}. Returns the exit code (2 for bad options).
int omniModelProbe(const std::string& what, const OmniProbeOptions& o);

}  // namespace aerocosim
