#include "tools/omni_model_probe.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <stdexcept>

#include "models/omni_mav/omni_mav_equilibrium.h"
#include "models/omni_mav/omni_mav_model.h"

namespace aerocosim {
namespace {

template <int N>
Eigen::Matrix<double, N, 1> vectorOf(const std::vector<double>& v, const std::string& option, const std::string& what,
                                     bool optional_zero = true) {
  if (v.empty() && optional_zero) return Eigen::Matrix<double, N, 1>::Zero();
  if (v.size() != static_cast<std::size_t>(N))
    throw std::invalid_argument("--" + option + " needs " + std::to_string(N) + " comma-separated values (" + what +
                                "), got " + std::to_string(v.size()));
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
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

int omniModelProbe(const std::string& what, const OmniProbeOptions& o) {
  try {
    omni::OmniDesign design;
    if (!omni::parseDesign(o.design, design))
      throw std::invalid_argument("--design must be PJD1 or PJD2, not '" + o.design + "'");
    const omni::OmniMavParams P = omni::nominalOmniParams(design);
    nlohmann::json j;
    j["design"] = omni::designName(design);
    if (what == "accel") {
      omni::State s;
      s.p = vectorOf<3>(o.p, "p", "x,y,z in m, world");
      if (!o.quat.empty()) {
        const Eigen::Vector4d q = vectorOf<4>(o.quat, "quat", "w,x,y,z");
        if (q.norm() < 1e-12) throw std::invalid_argument("--quat must not be zero");
        s.R = omni::rotationFromQuaternion<double>(q);
      }
      s.v = vectorOf<3>(o.v, "v", "m/s, world");
      s.w = vectorOf<3>(o.w, "w", "rad/s, world");
      s.qt = vectorOf<6>(o.qt, "qt", "q21,q22,q31,q32,q41,q42 in rad");
      s.qtd = vectorOf<6>(o.qtd, "qtd", "their rates in rad/s");
      s.q5 = vectorOf<2>(o.q5, "q5", "q51,q52 in rad");
      omni::Input u;
      u.f = vectorOf<4>(o.f, "f", "f2,f3,f4,f5 in N", false);
      u.uv = vectorOf<2>(o.uv, "uv", "u_v1,u_v2 in rad/s");
      const omni::Accel a = omni::accelerations(P, s, u);
      j["p_dd"] = asVector(a.p_dd);
      j["w_d"] = asVector(a.w_d);
      j["qt_dd"] = asVector(a.qt_dd);
    } else {
      const Eigen::Vector3d rpy = vectorOf<3>(o.rpy_deg, "rpy", "roll,pitch,yaw in degrees") * (M_PI / 180.0);
      const omni::OmniEquilibrium e = omni::equilibrium(P, omni::rotationFromRpy<double>(rpy[0], rpy[1], rpy[2]));
      j["exists"] = e.exists;
      if (e.exists) {
        j["q_te"] = asVector(e.q_te);
        j["q_5e"] = asVector(e.q_5e);
        j["f_e"] = asVector(e.f_e);
        j["thrust_ratio"] = e.thrust_ratio;
        j["internal_force_excess"] = e.internal_force_excess;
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

}  // namespace aerocosim
