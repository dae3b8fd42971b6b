#include "tools/log_export.h"

#include <lcm/lcm-cpp.hpp>

#include <map>
#include <stdexcept>
#include <vector>

#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/run_meta_t.hpp"
#include "cosim/channels.h"
#include "vehicles/pvtol_arm/pvtol_channels.h"
#include "tools/cli_util.h"
#include "tools/log_analysis.h"

namespace aerocosim {

long exportRunCsv(const std::string& run_dir, std::ostream& out) {
  const std::string path = logPathOf(run_dir);
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error(path + ": cannot open the log (is " + run_dir + " a run directory?)");
  std::map<int64_t, plant_state_t> states;
  std::map<int64_t, reference_t> references;
  run_meta_t meta;
  bool have_meta = false;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ev->channel == channels::kRunMeta) {
      have_meta = meta.decode(ev->data, 0, ev->datalen) >= 0;
    } else if (ev->channel == channels::kPlantState) {
      plant_state_t s;
      if (s.decode(ev->data, 0, ev->datalen) < 0) throw std::runtime_error(path + ": bad PLANT_STATE event");
      states[s.header.tick] = s;
    } else if (ev->channel == pvtol_channels::kReference) {
      reference_t r;
      if (r.decode(ev->data, 0, ev->datalen) < 0) throw std::runtime_error(path + ": bad REFERENCE event");
      references[r.header.tick] = r;
    }
  }
  if (!have_meta) throw std::runtime_error(path + ": no RUN_META message (not an aerocosim log, or truncated)");
  if (states.empty()) throw std::runtime_error(path + ": no PLANT_STATE messages");
  // Column names from the run's metadata, without their units ("x_m[m]" -> "x_m").
  out << "t_s,tick";
  for (const auto& n : meta.q_names) out << "," << withoutUnit(n);
  for (const auto& n : meta.v_names) out << "," << withoutUnit(n);
  for (const auto& n : meta.input_names) out << "," << withoutUnit(n);
  for (const auto& n : meta.input_names) out << "," << withoutUnit(n) << "_cmd";
  out << ",energy,kinetic,gravity,elastic";
  for (const auto& n : meta.extra_names) out << "," << withoutUnit(n);
  for (const auto& n : meta.input_names) out << ",work_" << withoutUnit(n);
  out << ",ref_center_of_mass,ref_x,ref_z,ref_theta12\n";
  // Every number in its shortest round-trip form: exact, and no 0.20000000000000001.
  auto put = [&out](double x) { out << "," << shortestNumber(x); };
  for (const auto& [tick, s] : states) {
    out << shortestNumber(s.header.sim_time_ns / 1e9) << "," << tick;
    for (double x : s.q) put(x);
    for (double x : s.v) put(x);
    for (double x : s.u_applied) put(x);
    for (double x : s.u_cmd) put(x);
    for (double x : {s.energy, s.kinetic_energy, s.gravity_energy, s.elastic_energy}) put(x);
    for (double x : s.extra) put(x);
    for (double x : s.work) put(x);
    const auto r = references.find(tick);
    if (r != references.end()) {
      out << "," << int(r->second.center_of_mass);
      for (int k = 0; k < 3; ++k) put(r->second.y[k]);
    } else {
      out << ",,,,";
    }
    out << "\n";
  }
  // Written in full; a log that ends before RUN_META's tick count is said to be incomplete.
  const int64_t last = states.rbegin()->first;
  if (last < meta.n_ticks)
    throw IncompleteLog(path + ": the log ends at tick " + std::to_string(last) + " of " +
                        std::to_string(meta.n_ticks) + " (a stopped or failed run, or a truncated file); " +
                        std::to_string(states.size()) + " rows were written");
  return static_cast<long>(states.size());
}

}  // namespace aerocosim
