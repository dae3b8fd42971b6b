#include "tools/analysis/log_analysis.h"

#include <sys/stat.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "aerocosim/health_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/realtime_t.hpp"
#include "aerocosim/reference_age_t.hpp"
#include "aerocosim/run_meta_t.hpp"

#include "cosim/bus.h"
#include "cosim/channels.h"
#include "cosim/scenario.h"

namespace aerocosim {
namespace {

template <typename Msg>
void decodeOrThrow(const RunLog::Event* ev, const std::string& path, Msg& m) {
  if (!decodeChecked(ev->data, ev->datalen, m))
    throw std::runtime_error(path + ": cannot decode event " + std::to_string(ev->eventnum) + " on " + ev->channel +
                             " (at byte " + std::to_string(ev->offset) + ": damaged, or of another aerocosim version)");
}
template <typename Msg>
Msg decodeOrThrow(const RunLog::Event* ev, const std::string& path) {
  Msg m;
  decodeOrThrow(ev, path, m);
  return m;
}

}  // namespace

std::string withoutUnit(const std::string& name) { return name.substr(0, name.find('[')); }

std::string logPathOf(const std::string& run_dir) { return run_dir + "/log.lcm"; }

std::unique_ptr<RunLog> openRunLog(const std::string& run_dir, std::optional<int64_t> run_id) {
  const std::string path = logPathOf(run_dir);
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw std::runtime_error(path + ": no log here (is " + run_dir + " the --out directory of a run?)");
  return std::make_unique<RunLog>(path, run_id);
}

nlohmann::json selectionJson(const RunLog& log) {
  const RunLog::Skipped& s = log.skipped();
  nlohmann::json other = nlohmann::json::object();
  for (const auto& [id, n] : s.other_runs) other[std::to_string(id)] = n;
  return {{"run_id", log.runId() ? nlohmann::json(*log.runId()) : nlohmann::json()},
          {"runs_in_log", log.runIds()},
          {"damaged", log.damaged()},
          {"skipped",
           {{"other_runs", other},
            {"duplicates", s.duplicates},
            {"unreadable", s.unreadable},
            {"damaged_bytes", s.damaged_bytes},
            {"truncated", s.truncated}}}};
}

RunMetrics analyzeRun(const std::string& run_dir, std::optional<int64_t> run_id, const VerdictLimits& limits) {
  const std::string path = logPathOf(run_dir);
  const auto opened = openRunLog(run_dir, run_id);
  RunLog& log = *opened;

  nlohmann::json j;
  // Per channel, by the reader's channel_id: what it is (its name compared once), its count and
  // the last seq seen.
  enum class Kind { kRunMeta, kPlantState, kRealtime, kHealth, kWallClock, kReferenceAge, kOther };
  struct Channel {
    Kind kind;
    int64_t messages = 0;
    int64_t last_seq = -1;
  };
  std::vector<Channel> by_id;
  int64_t lost = 0;
  run_meta_t meta;
  std::unique_ptr<Scenario> scenario;
  std::unique_ptr<LogAnalyzer> vehicle;
  std::vector<double> effort, saturation_s, work;
  int64_t last_tick = -1;
  double energy0 = 0.0, energy_change = 0.0, balance_error = 0.0, duration = 0.0, rtf = 0.0, wall = 0.0;
  nlohmann::json bus = nlohmann::json::object();  // participant -> its latest bus counts
  std::string plant_status;
  nlohmann::json realtime;  // null: a lockstep run
  struct AgeSeen {          // a split controller's REFERENCE_AGE: what the law acted on
    std::string channel;
    int64_t samples = 0;
    double sum_s = 0.0, max_s = 0.0, carried_sum_s = 0.0, carried_max_s = 0.0;
  } age;
  reference_age_t age_message;
  plant_state_t s;
  while (const RunLog::Event* ev = log.next()) {
    const std::string& ch = ev->channel;
    const auto id = static_cast<std::size_t>(ev->channel_id);
    while (by_id.size() <= id) {
      const std::string& name = log.channelNames()[by_id.size()];
      by_id.push_back({name == channels::kRunMeta        ? Kind::kRunMeta
                       : name == channels::kPlantState   ? Kind::kPlantState
                       : name == channels::kRealtime     ? Kind::kRealtime
                       : name == channels::kHealth       ? Kind::kHealth
                       : channels::isWallClock(name)     ? Kind::kWallClock
                       : name == channels::kReferenceAge ? Kind::kReferenceAge
                                                         : Kind::kOther});
    }
    Channel& c = by_id[id];
    c.messages++;
    RawHeader h;
    if (peekHeader(ev->data, ev->datalen, h)) {
      if (h.seq > c.last_seq + 1) lost += h.seq - c.last_seq - 1;
      if (h.seq > c.last_seq) c.last_seq = h.seq;
    }
    if (c.kind == Kind::kRunMeta) {
      meta = decodeOrThrow<run_meta_t>(ev, path);
      scenario = std::make_unique<Scenario>(parseScenario(meta.scenario_yaml, path + " (RUN_META scenario)"));
      vehicle = scenario->vehiclePackage().makeAnalyzer(*scenario);
      effort.assign(meta.nu, 0.0);
      saturation_s.assign(meta.nu, 0.0);
      work.assign(meta.nu, 0.0);
      continue;
    }
    if (!vehicle) continue;  // nothing before RUN_META can be interpreted
    if (c.kind != Kind::kPlantState) {
      vehicle->onMessage(ch, ev->data, ev->datalen);
      if (c.kind == Kind::kRealtime) {  // real-time runs: the plant's latest pacing and deadline figures
        const auto rm = decodeOrThrow<realtime_t>(ev, path);
        realtime = {{"speed", rm.speed},
                    {"period_s", rm.period_s},
                    {"ticks", rm.ticks},
                    {"jitter_us", {{"p50", rm.jitter_p50_us}, {"p99", rm.jitter_p99_us}, {"max", rm.jitter_max_us}}},
                    {"overruns", rm.overruns},
                    {"commands_received", rm.commands_received},
                    {"commands_due", rm.commands_due},
                    {"deadline_misses", rm.deadline_misses},
                    {"late_commands", rm.late_commands}};
      } else if (c.kind == Kind::kReferenceAge) {
        decodeOrThrow(ev, path, age_message);
        age.channel = age_message.stage_channel;
        age.samples++;
        age.sum_s += age_message.age_s;
        age.max_s = std::max(age.max_s, age_message.age_s);
        age.carried_sum_s += age_message.carried_s;
        age.carried_max_s = std::max(age.carried_max_s, age_message.carried_s);
      } else if (c.kind == Kind::kHealth || c.kind == Kind::kWallClock) {
        const auto hm = decodeOrThrow<health_t>(ev, path);
        if (c.kind == Kind::kHealth) {
          rtf = hm.real_time_factor;
          wall = hm.wall_elapsed_s;
          plant_status = hm.status;
        }
        nlohmann::json counts = {{"repaired_gaps", hm.repaired_gaps},
                                 {"resend_requests", hm.resend_requests},
                                 {"resends_served", hm.resends_served},
                                 {"rejected_messages", hm.rejected_messages},
                                 {"foreign_messages", hm.foreign_messages},
                                 {"failed_sends", hm.failed_sends},
                                 {"refused_send_attempts", hm.refused_send_attempts}};
        if (c.kind == Kind::kHealth) counts["rejected_commands"] = hm.rejected_commands;
        bus[hm.participant] = counts;
      }
      continue;
    }
    decodeOrThrow(ev, path, s);  // into the same message each tick: its arrays keep their storage
    if (s.nu != meta.nu)
      throw std::runtime_error(path + ": PLANT_STATE has " + std::to_string(s.nu) + " inputs, RUN_META names " +
                               std::to_string(meta.nu));
    vehicle->onPlantState(s);
    if (last_tick < 0) energy0 = s.energy;  // the first state
    double total_work = s.internal_work;
    for (int k = 0; k < s.nu; ++k) total_work += s.work[k];
    balance_error = std::max(balance_error, std::fabs(s.energy - energy0 - total_work));
    energy_change = s.energy - energy0;
    work = s.work;
    last_tick = std::max(last_tick, s.header.tick);
    duration = std::max(duration, s.header.sim_time_ns * 1e-9);
    if (s.header.tick > 0) {  // u_applied(k) was held over [t_k-1, t_k]
      for (int k = 0; k < s.nu; ++k) {
        effort[k] += s.u_applied[k] * s.u_applied[k] * meta.step_s;
        saturation_s[k] += s.saturated[k] ? meta.step_s : 0.0;
      }
    }
  }
  if (!vehicle) throw std::runtime_error(path + ": no RUN_META message (not an aerocosim log, or truncated)");
  // RUN_META knows how long the run was meant to be: a log that ends before is incomplete
  // (a killed or failed run, a truncated file), and says so.
  j["expected_ticks"] = meta.n_ticks;
  j["last_tick"] = last_tick;
  j["complete"] = last_tick >= meta.n_ticks;
  j["vehicle"] = meta.vehicle;
  j["case"] = meta.case_name;
  j["seed"] = meta.seed;
  j["run_id"] = meta.header.run_id;
  j["scenario_hash"] = meta.scenario_hash;
  j["duration_s"] = duration;
  for (int k = 0; k < meta.nu; ++k) {
    const std::string name = withoutUnit(meta.input_names[k]);
    j["effort"][name] = effort[k];
    j["saturation_s"][name] = saturation_s[k];
    j["work"][name] = work[k];
  }
  j["energy_change"] = energy_change;
  j["energy_balance_error"] = balance_error;
  j["lost_messages"] = lost;  // gaps left in the log (repaired ones are not lost)
  j["bus"] = bus;             // what each participant's bus repaired, asked for, served and refused
  if (!plant_status.empty()) j["plant_status"] = plant_status;  // "finished", "failed: ..." (last HEALTH)
  j["real_time_factor"] = rtf;
  j["wall_s"] = wall;
  if (!realtime.is_null()) j["realtime"] = realtime;
  if (age.samples > 0)  // a split controller: how old the stage's message the law acted on was
    j["reference_age"] = {{"channel", age.channel},
                          {"samples", age.samples},
                          {"mean_s", age.sum_s / static_cast<double>(age.samples)},
                          {"max_s", age.max_s},
                          {"carried_mean_s", age.carried_sum_s / static_cast<double>(age.samples)},
                          {"carried_max_s", age.carried_max_s}};
  std::map<std::string, int64_t> messages_per_channel;  // by name, as the JSON lists them
  for (std::size_t i = 0; i < by_id.size(); ++i)
    if (by_id[i].messages > 0) messages_per_channel[log.channelNames()[i]] = by_id[i].messages;
  j["messages_per_channel"] = messages_per_channel;
  j["log"] = selectionJson(log);
  j["verdict_limits"] = toJson(limits);
  RunMetrics m;
  m.log_note = log.skippedSummary();
  vehicle->finish(j);
  if (age.samples > 0)  // a split controller's sweep over the stage's rate tabulates and plots the age too
    for (const auto& [name, value] :
         {std::pair<const char*, double>{"reference_age_mean", j["reference_age"]["mean_s"]},
          std::pair<const char*, double>{"reference_age_max", j["reference_age"]["max_s"]}})
      j["headline"].push_back({{"name", name}, {"unit", "ms"}, {"value", value * 1e3}});
  judgeRunaway(j, plant_status);  // a multi-process plant's last HEALTH says why it stopped
  m.vehicle_summary = vehicle->humanSummary(j);
  m.json = std::move(j);
  return m;
}

std::string failedMetricsText(const nlohmann::json& j) {
  std::string text;
  if (j.contains("failed_metrics"))
    for (const auto& f : j["failed_metrics"])
      text += (text.empty() ? "" : "; ") + ("metric " + f["name"].get<std::string>() + " failed: ") +
              f["why"].get<std::string>();
  return text;
}

std::string humanSummary(const RunMetrics& m) {
  const nlohmann::json& j = m.json;
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << j["vehicle"].get<std::string>() << " " << j["case"].get<std::string>() << ", seed " << j["seed"].get<int64_t>()
    << ", " << j["duration_s"].get<double>() << " s simulated in " << j["wall_s"].get<double>() << " s ("
    << std::setprecision(1) << j["real_time_factor"].get<double>() << "x real time)\n";
  if (!j.value("complete", true))
    o << "  INCOMPLETE: the log ends at tick " << j["last_tick"].get<int64_t>() << " of "
      << j["expected_ticks"].get<int64_t>() << " (a stopped or failed run, or a truncated file)\n";
  o << m.vehicle_summary;
  if (const std::string lost = verdictText(j); !lost.empty()) o << "  LOST: " << lost << "\n";
  if (j.contains("failed_metrics"))
    for (const auto& f : j["failed_metrics"])
      o << "  FAILED metric " << f["name"].get<std::string>() << ": " << f["why"].get<std::string>() << "\n";
  o.precision(2);
  // "name value unit, name value unit" over one metric's entries (one per input).
  auto perInput = [](const nlohmann::json& entries, const char* unit) {
    std::ostringstream e;
    e.setf(std::ios::fixed);
    e.precision(2);
    for (auto it = entries.begin(); it != entries.end(); ++it)
      e << (it == entries.begin() ? "" : ", ") << it.key() << " " << it.value().get<double>() << unit;
    return e.str();
  };
  o << "  effort int u^2 dt: " << perInput(j["effort"], "") << " (input units squared times s); work "
    << perInput(j["work"], " J") << "\n";
  o << "  energy change " << j["energy_change"].get<double>() << " J (balance error " << std::scientific
    << std::setprecision(1) << j["energy_balance_error"].get<double>() << std::fixed << std::setprecision(2) << " J)\n";
  o << "  saturated: " << perInput(j["saturation_s"], " s") << "; lost messages: " << j["lost_messages"].get<int64_t>()
    << "\n";
  for (const auto& [who, b] : j["bus"].items()) {
    o << "  bus, " << who << ": " << b.value("repaired_gaps", 0) << " gaps repaired, " << b.value("resend_requests", 0)
      << " resend requests, " << b.value("resends_served", 0) << " resends served, " << b.value("rejected_messages", 0)
      << " messages refused, " << b.value("foreign_messages", 0) << " of another run, " << b.value("failed_sends", 0)
      << " refused sends";
    if (b.contains("rejected_commands")) o << ", " << b.value("rejected_commands", 0) << " commands refused";
    o << "\n";
  }
  if (j.contains("reference_age")) {
    const auto& a = j["reference_age"];
    o << "  split controller: the law acted on " << a["channel"].get<std::string>() << " " << std::setprecision(1)
      << a["mean_s"].get<double>() * 1e3 << " ms old on average, " << a["max_s"].get<double>() * 1e3
      << " ms at most (carried " << a["carried_max_s"].get<double>() * 1e3 << " ms at most by its Taylor series)\n"
      << std::setprecision(2);
  }
  if (j.contains("realtime")) {
    const auto& r = j["realtime"];
    o << "  real time at " << r["speed"].get<double>() << "x: tick jitter p50 / p99 / max " << std::setprecision(0)
      << r["jitter_us"]["p50"].get<double>() << " / " << r["jitter_us"]["p99"].get<double>() << " / "
      << r["jitter_us"]["max"].get<double>() << " us, " << r["overruns"].get<int64_t>() << " ticks over a period late; "
      << r["deadline_misses"].get<int64_t>() << " deadline misses of " << r["commands_due"].get<int64_t>()
      << " commands due, " << r["late_commands"].get<int64_t>() << " late\n";
  }
  return o.str();
}

}  // namespace aerocosim
