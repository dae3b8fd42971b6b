#include "tools/log_export.h"

#include <lcm/lcm-cpp.hpp>

#include <iomanip>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "cosim/channels.h"
#include "tools/log_analysis.h"

namespace aerocosim {

long exportRunCsv(const std::string& run_dir, std::ostream& out) {
  const std::string path = logPathOf(run_dir);
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error(path + ": cannot open the log (is " + run_dir + " a run directory?)");
  std::map<int64_t, plant_state_t> states;
  std::map<int64_t, reference_t> references;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ev->channel == channels::kPlantState) {
      plant_state_t s;
      if (s.decode(ev->data, 0, ev->datalen) < 0) throw std::runtime_error(path + ": bad PLANT_STATE event");
      states[s.header.tick] = s;
    } else if (ev->channel == channels::kReference) {
      reference_t r;
      if (r.decode(ev->data, 0, ev->datalen) < 0) throw std::runtime_error(path + ": bad REFERENCE event");
      references[r.header.tick] = r;
    }
  }
  if (states.empty()) throw std::runtime_error(path + ": no PLANT_STATE messages");
  const int nq = states.begin()->second.nq;
  const char* qn[5] = {"x_m", "z_m", "theta1", "theta12", "theta1m"};
  out << "t_s,tick";
  for (int i = 0; i < nq; ++i) out << "," << qn[i];
  for (int i = 0; i < nq; ++i) out << "," << qn[i] << "_dot";
  out << ",u_t,u_r,tau,u_t_cmd,u_r_cmd,tau_cmd,energy,kinetic,gravity,elastic,spring_deflection,work_u_t,work_u_r,"
         "work_tau,ref_center_of_mass,ref_x,ref_z,ref_theta12\n";
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const auto& [tick, s] : states) {
    out << s.header.sim_time_ns * 1e-9 << "," << tick;
    for (int i = 0; i < nq; ++i) out << "," << s.q[i];
    for (int i = 0; i < nq; ++i) out << "," << s.qd[i];
    for (int j = 0; j < 3; ++j) out << "," << s.u_applied[j];
    for (int j = 0; j < 3; ++j) out << "," << s.u_cmd[j];
    out << "," << s.energy << "," << s.kinetic_energy << "," << s.gravity_energy << "," << s.elastic_energy << ","
        << s.spring_deflection;
    for (int j = 0; j < 3; ++j) out << "," << s.work[j];
    const auto r = references.find(tick);
    if (r != references.end())
      out << "," << int(r->second.center_of_mass) << "," << r->second.y[0] << "," << r->second.y[1] << ","
          << r->second.y[2];
    else
      out << ",,,,";
    out << "\n";
  }
  return static_cast<long>(states.size());
}

}  // namespace aerocosim
