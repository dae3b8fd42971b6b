#include "tools/log_analysis.h"

#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unordered_map>

#include "aerocosim/health_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/run_meta_t.hpp"
#include "cosim/bus.h"
#include "cosim/channels.h"
#include "cosim/scenario.h"
#include "cosim/true_parameters.h"
#include "models/pvtol_arm/pvtol_arm_model.h"

namespace aerocosim {
namespace {

constexpr const char* kJointOutputs[4] = {"x_m", "z_m", "theta12", "p_m"};
constexpr const char* kComOutputs[4] = {"x_c", "z_c", "theta12", "p_c"};
constexpr const char* kInputs[3] = {"u_t", "u_r", "tau"};

template <typename Msg>
Msg decodeOrThrow(const lcm::LogEvent* ev, const std::string& path) {
  Msg m;
  if (m.decode(ev->data, 0, ev->datalen) < 0)
    throw std::runtime_error(path + ": cannot decode event " + std::to_string(ev->eventnum) + " on " + ev->channel);
  return m;
}

}  // namespace

std::string logPathOf(const std::string& run_dir) { return run_dir + "/log.lcm"; }

RunMetrics analyzeRun(const std::string& run_dir) {
  const std::string path = logPathOf(run_dir);
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw std::runtime_error(path + ": no log here (is " + run_dir + " the --out directory of a run?)");
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error(path + ": cannot open the log");

  RunMetrics m;
  std::unordered_map<int64_t, std::vector<double>> truth;  // tick -> q
  std::unordered_map<int64_t, std::array<double, 3>> reference;
  std::map<std::string, int64_t> last_seq;
  double step_s = 0.0;
  bool have_meta = false;
  PvtolArmParams true_params;
  double energy0 = 0.0;
  bool have_energy0 = false;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    const std::string& ch = ev->channel;
    m.messages_per_channel[ch]++;
    RawHeader h;
    if (peekHeader(ev->data, ev->datalen, h)) {
      auto it = last_seq.try_emplace(ch, -1).first;
      if (h.seq > it->second + 1) m.lost_messages += h.seq - it->second - 1;
      if (h.seq > it->second) it->second = h.seq;
    }
    if (ch == channels::kRunMeta) {
      const auto meta = decodeOrThrow<run_meta_t>(ev, path);
      m.case_name = meta.case_name;
      m.seed = meta.seed;
      m.run_id = meta.header.run_id;
      step_s = meta.step_s;
      true_params = trueParameters(parseScenario(meta.scenario_yaml, path + " (RUN_META scenario)"));
      have_meta = true;
    } else if (ch == channels::kPlantState) {
      const auto s = decodeOrThrow<plant_state_t>(ev, path);
      truth[s.header.tick] = s.q;
      m.peak_pvtol_rate = std::max(m.peak_pvtol_rate, std::fabs(s.qd[2]));
      m.peak_link_rate = std::max(m.peak_link_rate, std::fabs(s.qd[3]));
      m.peak_motor_rate = std::max(m.peak_motor_rate, std::fabs(s.qd[s.nq == 5 ? 4 : 3]));
      m.peak_spring_deflection = std::max(m.peak_spring_deflection, std::fabs(s.spring_deflection));
      m.peak_elastic_energy = std::max(m.peak_elastic_energy, s.elastic_energy);
      if (!have_energy0) {
        energy0 = s.energy;
        have_energy0 = true;
      }
      const double work = s.work[0] + s.work[1] + s.work[2];
      m.energy_balance_error = std::max(m.energy_balance_error, std::fabs(s.energy - energy0 - work));
      m.energy_change = s.energy - energy0;
      for (int j = 0; j < 3; ++j) m.work[j] = s.work[j];
      m.duration_s = std::max(m.duration_s, s.header.sim_time_ns * 1e-9);
      if (s.header.tick > 0 && have_meta) {  // u_applied(k) was held over [t_k-1, t_k]
        for (int j = 0; j < 3; ++j) {
          m.effort[j] += s.u_applied[j] * s.u_applied[j] * step_s;
          m.saturation_s[j] += s.saturated[j] ? step_s : 0.0;
        }
      }
    } else if (ch == channels::kReference) {
      const auto r = decodeOrThrow<reference_t>(ev, path);
      reference[r.header.tick] = {r.y[0], r.y[1], r.y[2]};
      m.center_of_mass = r.center_of_mass != 0;
    } else if (ch == channels::kHealth) {
      const auto hm = decodeOrThrow<health_t>(ev, path);
      m.real_time_factor = hm.real_time_factor;
      m.wall_s = hm.wall_elapsed_s;
    }
  }
  if (!have_meta) throw std::runtime_error(path + ": no RUN_META message (not an aerocosim log, or truncated)");
  std::array<double, 3> sq{};
  double sq_pm = 0.0;
  for (const auto& [tick, yd] : reference) {
    const auto it = truth.find(tick);
    if (it == truth.end()) continue;
    const Eigen::Map<const Eigen::VectorXd> q(it->second.data(), static_cast<Eigen::Index>(it->second.size()));
    Eigen::Vector2d position = q.head<2>();
    if (m.center_of_mass) position = pvtol::points(true_params, q, Eigen::VectorXd::Zero(q.size())).p_c;
    const double y[3] = {position.x(), position.y(), q[3]};
    double e2_pm = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = yd[i] - y[i];
      sq[i] += e * e;
      m.max_error[i] = std::max(m.max_error[i], std::fabs(e));
      if (i < 2) e2_pm += e * e;
    }
    sq_pm += e2_pm;
    m.max_error_position = std::max(m.max_error_position, std::sqrt(e2_pm));
    m.reference_samples++;
  }
  if (m.reference_samples > 0) {
    for (int i = 0; i < 3; ++i) m.rms_error[i] = std::sqrt(sq[i] / m.reference_samples);
    m.rms_error_position = std::sqrt(sq_pm / m.reference_samples);
  }
  return m;
}

nlohmann::json toJson(const RunMetrics& m) {
  nlohmann::json j;
  j["case"] = m.case_name;
  j["seed"] = m.seed;
  j["run_id"] = m.run_id;
  j["duration_s"] = m.duration_s;
  const char* const* names = m.center_of_mass ? kComOutputs : kJointOutputs;
  j["output_point"] = m.center_of_mass ? "p_c" : "p_m";
  for (int i = 0; i < 3; ++i) {
    j["rms_error"][names[i]] = m.rms_error[i];
    j["max_error"][names[i]] = m.max_error[i];
    j["effort"][kInputs[i]] = m.effort[i];
    j["saturation_s"][kInputs[i]] = m.saturation_s[i];
  }
  j["rms_error"][names[3]] = m.rms_error_position;
  j["max_error"][names[3]] = m.max_error_position;
  j["peak_rate"]["link"] = m.peak_link_rate;
  j["peak_rate"]["motor"] = m.peak_motor_rate;
  j["peak_rate"]["pvtol"] = m.peak_pvtol_rate;
  j["link_velocity_amplification"] = m.peak_motor_rate > 0 ? m.peak_link_rate / m.peak_motor_rate : 0.0;
  for (int i = 0; i < 3; ++i) j["work"][kInputs[i]] = m.work[i];
  j["energy_change"] = m.energy_change;
  j["energy_balance_error"] = m.energy_balance_error;
  j["peak_spring_deflection"] = m.peak_spring_deflection;
  j["peak_elastic_energy"] = m.peak_elastic_energy;
  j["lost_messages"] = m.lost_messages;
  j["real_time_factor"] = m.real_time_factor;
  j["wall_s"] = m.wall_s;
  j["reference_samples"] = m.reference_samples;
  j["messages_per_channel"] = m.messages_per_channel;
  return j;
}

std::string humanSummary(const RunMetrics& m) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "case " << m.case_name << ", seed " << m.seed << ", " << m.duration_s << " s simulated in " << m.wall_s
    << " s (" << std::setprecision(1) << m.real_time_factor << "x real time)\n";
  o.precision(2);
 const char* const* names = m.center_of_mass ? kComOutputs : kJointOutputs;
  o << "  tracking RMS / max: " << names[0] << " " << m.rms_error[0] * 1000 << " / " << m.max_error[0] * 1000
    << " mm, " << names[1] << " " << m.rms_error[1] * 1000 << " / " << m.max_error[1] * 1000 << " mm, " << names[3]
    << " " << m.rms_error_position * 1000 << " / " << m.max_error_position * 1000 << " mm, theta12 " << m.rms_error[2] * 180 / M_PI << " / "
    << m.max_error[2] * 180 / M_PI << " deg\n";
  o << "  effort int u^2 dt: u_t " << m.effort[0] << " N^2s, u_r " << m.effort[1] << " N^2m^2s, tau "
    << m.effort[2] << " N^2m^2s\n";
 o << "  peak rates: link " << m.peak_link_rate << ", motor " << m.peak_motor_rate << ", PVTOL " << m.peak_pvtol_rate
    << " rad/s; work u_t " << m.work[0] << ", u_r " << m.work[1] << ", tau " << m.work[2] << " J; energy change "
    << m.energy_change << " J (balance error " << std::scientific << std::setprecision(1) << m.energy_balance_error
    << std::fixed << std::setprecision(2) << " J)\n";
  if (m.peak_spring_deflection > 0)
    o << "  spring: peak deflection " << m.peak_spring_deflection * 180 / M_PI << " deg, peak elastic energy "
      << m.peak_elastic_energy << " J\n";
  o << "  saturated: u_t " << m.saturation_s[0] << " s, u_r " << m.saturation_s[1] << " s, tau "
    << m.saturation_s[2] << " s; lost messages: " << m.lost_messages << "\n";
  return o.str();
}

}  // namespace aerocosim
