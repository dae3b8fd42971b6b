#include "vehicles/pvtol_arm/cli/model_probe.h"

#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cosim/option_numbers.h"
#include "models/pvtol_arm/model.h"

namespace aerocosim::pvtol_arm {
int modelProbe(const std::string& what, const ModelProbeOptions& o) {
  try {
    Case c;
    if (!parseCase(o.case_name, c))
      throw std::invalid_argument("--case must be RC, RG, EC or EG, not '" + o.case_name + "'");
    Params p = nominalParams(c);
    if (!o.d1.empty()) {
      if (isCoinciding(c)) throw std::invalid_argument("--d1 is for the generic cases RG and EG (RC/EC have d1 = 0)");
      p.d1 = finiteVectorOption(o.d1, 2, "d1", "x,z in m");
    }
    if (o.ke) {
      if (!isElastic(c)) throw std::invalid_argument("--ke is for the elastic cases EC and EG");
      if (finiteOption(*o.ke, "ke") <= 0) throw std::invalid_argument("--ke must be > 0");
      p.ke = *o.ke;
    }
    const std::size_t n = static_cast<std::size_t>(p.nq());
    const std::string coords = n == 4 ? "x_m,z_m,theta1,theta12" : "x_m,z_m,theta1,theta12,theta1m";
    if (o.q.empty()) throw std::invalid_argument("--q is required (" + coords + ")");
    const Eigen::VectorXd q = finiteVectorOption(o.q, n, "q", coords);
    const Eigen::VectorXd qd =
        o.qd.empty() ? Eigen::VectorXd::Zero(n) : finiteVectorOption(o.qd, n, "qd", coords + " rates");
    nlohmann::json j;
    if (what == "accel") {
      if (o.u.empty()) throw std::invalid_argument("--u is required (u_t,u_r,tau)");
      const Eigen::Vector3d u = finiteVectorOption(o.u, 3, "u", "u_t,u_r,tau");
      const Eigen::VectorXd qdd = accelerations(p, q, qd, u);
      j["qdd"] = std::vector<double>(qdd.data(), qdd.data() + qdd.size());
    } else {
      j["kinetic"] = kineticEnergy(p, q, qd);
      j["potential"] = potentialEnergy(p, q);
      j["total"] = totalEnergy(p, q, qd);
    }
    j["case"] = caseName(c);
    if (o.json) {
      std::cout << j.dump() << "\n";
    } else {
      for (auto it = j.begin(); it != j.end(); ++it) std::cout << it.key() << ": " << it.value().dump() << "\n";
    }
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "aerocosim model " << what << ": " << e.what() << std::endl;
    return 2;
  }
}

}  // namespace aerocosim::pvtol_arm
