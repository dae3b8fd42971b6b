#include "tools/analysis/run_info.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "aerocosim/run_meta_t.hpp"

#include "cosim/bus.h"
#include "cosim/channels.h"
#include "cosim/lcm_type_catalog.h"
#include "cosim/run_log.h"
#include "cosim/verdict.h"
#include "tools/analysis/log_analysis.h"

namespace aerocosim {
namespace {

/// The lcmtype whose fingerprint leads the encoded message, "?" for none of ours.
std::string typeName(const void* data, std::size_t size) {
  const LcmType* t = LcmTypeCatalog::aerocosim().typeOf(data, size);
  return t ? t->name : "?";
}

struct ChannelStats {
  std::string type;
  int64_t messages = 0, bytes = 0;
  int64_t first_ns = 0, last_ns = 0;
  bool timed = false;
};

Provenance provenanceOf(const run_meta_t& m) {
  return Provenance{m.version,    m.revision, m.revision_dirty != 0, m.build_type,
                    m.build_date, m.host,     m.command_line,        m.started_utc};
}

/// The vehicle section's key that holds the variant ("case" for the PVTOL, "design" for the
/// omni MAV), from the scenario text itself.
std::string variantKey(const std::string& scenario_yaml, const std::string& variant) {
  try {
    const YAML::Node v = YAML::Load(scenario_yaml)["vehicle"];
    for (const auto& kv : v)
      if (kv.second.IsScalar() && kv.second.as<std::string>() == variant && kv.first.as<std::string>() != "type")
        return kv.first.as<std::string>();
  } catch (const YAML::Exception&) {
  }
  return "variant";
}

std::string scenarioName(const std::string& scenario_yaml) {
  try {
    const YAML::Node n = YAML::Load(scenario_yaml)["name"];
    if (n && n.IsScalar()) return n.as<std::string>();
  } catch (const YAML::Exception&) {
  }
  return "";
}

std::string humanBytes(int64_t n) {
  char buf[32];
  if (n < 1024)
    std::snprintf(buf, sizeof(buf), "%lld B", static_cast<long long>(n));
  else if (n < 1024 * 1024)
    std::snprintf(buf, sizeof(buf), "%.1f KiB", n / 1024.0);
  else
    std::snprintf(buf, sizeof(buf), "%.1f MiB", n / (1024.0 * 1024.0));
  return buf;
}

}  // namespace

nlohmann::json toJson(const Provenance& p) {
  return {{"version", p.version},           {"revision", p.revision},      {"dirty", p.dirty},
          {"build_type", p.build_type},     {"build_date", p.build_date},  {"host", p.host},
          {"command_line", p.command_line}, {"started_utc", p.started_utc}};
}

nlohmann::json runInfo(const std::string& run_dir, std::optional<int64_t> run_id) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw NotARunDirectory(run_dir + ": no such directory (give the --out directory of `aerocosim run`)");
  const std::string path = logPathOf(run_dir);
  if (!fs::is_regular_file(path, ec))
    throw NotARunDirectory(run_dir +
                           ": holds no log.lcm (is it the --out directory of a run, or a sweep directory? "
                           "a sweep keeps logs only with --keep-logs)");
  RunLog log(path, run_id);
  const int64_t file_bytes = log.fileBytes();

  std::map<std::string, ChannelStats> channels;
  run_meta_t meta;
  bool have_meta = false;
  std::string meta_problem;
  int64_t last_tick = -1, events = 0, ticks_out_of_range = 0;
  while (const RunLog::Event* ev = log.next()) {
    ++events;
    ChannelStats& c = channels[ev->channel];
    if (c.messages++ == 0) c.type = typeName(ev->data, static_cast<std::size_t>(ev->datalen));
    c.bytes += ev->datalen;
    RawHeader h;
    if (peekHeader(ev->data, static_cast<std::size_t>(ev->datalen), h)) {
      if (!c.timed) c.first_ns = h.sim_time_ns;
      c.last_ns = h.sim_time_ns;
      c.timed = true;
      // A tick the run cannot have reached is damage, not progress (a fuzzed or foreign header).
      if (ev->channel == channels::kPlantState) {
        if (h.tick < 0 || (have_meta && h.tick > meta.n_ticks))
          ++ticks_out_of_range;
        else
          last_tick = std::max(last_tick, h.tick);
      }
    }
    if (ev->channel == channels::kRunMeta && !have_meta) {
      have_meta = decodeChecked(ev->data, ev->datalen, meta);
      if (!have_meta)
        meta_problem = "its RUN_META does not decode as this build's run_meta_t (" + c.type +
                       "; a log of another aerocosim version?)";
    }
  }
  if (!have_meta) {
    std::string why = meta_problem;
    if (events == 0)
      why = "no LCM event in its " + std::to_string(file_bytes) + " bytes";
    else if (why.empty())
      why = std::to_string(events) + " LCM events but no RUN_META (another program's log, or cut before tick 0)";
    throw std::runtime_error(path + ": not readable as an aerocosim log: " + why);
  }

  nlohmann::json j;
  j["run_dir"] = run_dir;
  j["log"] = path;
  j["log_bytes"] = file_bytes;
  j["vehicle"] = meta.vehicle;
  j["variant_key"] = variantKey(meta.scenario_yaml, meta.case_name);
  j["case"] = meta.case_name;
  j["scenario"] = {{"name", scenarioName(meta.scenario_yaml)}, {"hash", meta.scenario_hash}};
  j["seed"] = meta.seed;
  j["run_id"] = meta.header.run_id;
  j["runs_in_log"] = log.runIds();
  j["step_s"] = meta.step_s;
  j["ticks"] = {{"expected", meta.n_ticks}, {"last_logged", last_tick}};
  j["duration_s"] = {{"expected", meta.n_ticks * meta.step_s},
                     {"logged", std::max<int64_t>(0, last_tick) * meta.step_s}};
  j["provenance"] = toJson(provenanceOf(meta));

  nlohmann::json problems = nlohmann::json::array();
  const bool log_ends_early = last_tick < meta.n_ticks;
  if (log_ends_early)
    problems.push_back(last_tick < 0 ? "the log holds no PLANT_STATE"
                                     : "the log ends at tick " + std::to_string(last_tick) + " of " +
                                           std::to_string(meta.n_ticks));
  if (ticks_out_of_range > 0)
    problems.push_back(std::to_string(ticks_out_of_range) + " PLANT_STATE messages stamped with a tick outside 0.." +
                       std::to_string(meta.n_ticks) + " (damaged)");
  if (const std::string s = log.skippedSummary(); !s.empty()) problems.push_back(s);  // damage too

  // What the launcher said (summary.json), when it is there.
  std::string status;
  const std::string summary_path = run_dir + "/summary.json";
  if (fs::is_regular_file(summary_path, ec)) {
    try {
      std::ifstream in(summary_path);
      const nlohmann::json s = nlohmann::json::parse(in);
      auto text = [&s](const char* key) { return s.contains(key) && s[key].is_string(); };
      if (text("status")) status = s["status"];
      if (text("reason")) j["reason"] = s["reason"];
      if (text("scenario")) j["scenario"]["file"] = s["scenario"];
      if (text("mode")) j["mode"] = s["mode"];
      if (s.contains("verdict") && s["verdict"].is_object()) j["verdict"] = s["verdict"];
      if (s.contains("provenance")) j["launcher_provenance"] = s["provenance"];
    } catch (const std::exception& e) {
      problems.push_back(summary_path + " is not readable JSON (" + std::string(e.what()) + ")");
    }
  } else {
    problems.push_back("no summary.json (the launcher did not finish, or only the log was copied)");
  }
  const bool damaged = log_ends_early || log.damaged() || ticks_out_of_range > 0;
  if (status != "failed" && status != "stopped" && status != "lost") status = damaged ? "truncated" : "complete";
  j["status"] = status;
  j["problems"] = problems;

  nlohmann::json list = nlohmann::json::array();
  for (const auto& [name, c] : channels) {
    nlohmann::json e = {{"name", name}, {"type", c.type}, {"messages", c.messages}, {"bytes", c.bytes}};
    const double span_s = (c.last_ns - c.first_ns) * 1e-9;
    e["rate_hz"] = c.messages > 1 && span_s > 0 ? nlohmann::json((c.messages - 1) / span_s) : nlohmann::json(nullptr);
    list.push_back(e);
  }
  j["channels"] = list;
  j["messages"] = events;
  return j;
}

std::string humanRunInfo(const nlohmann::json& j) {
  std::ostringstream o;
  char line[512];
  auto row = [&](const std::string& key, const std::string& value) {
    o << key << std::string(key.size() < 14 ? 14 - key.size() : 0, ' ') << " " << value << "\n";
  };
  const auto& sc = j["scenario"];
  row("run:", j["run_dir"].get<std::string>());
  row("status:",
      j["status"].get<std::string>() + (j.contains("reason") ? " (" + j["reason"].get<std::string>() + ")" : ""));
  for (const auto& p : j["problems"]) row("", "! " + p.get<std::string>());
  if (j.contains("verdict")) {
    const std::string lost = verdictText(j);
    row("verdict:", lost.empty() ? j["verdict"].value("status", "?") : "lost (" + lost + ")");
  }
  row("vehicle:", j["vehicle"].get<std::string>());
  row(j["variant_key"].get<std::string>() + ":", j["case"].get<std::string>());
  row("scenario:", sc["name"].get<std::string>() +
                       (sc.contains("file") ? " (" + sc["file"].get<std::string>() + ")" : "") + ", hash " +
                       std::to_string(sc["hash"].get<int64_t>()));
  row("seed:", std::to_string(j["seed"].get<int64_t>()));
  row("run id:", std::to_string(j["run_id"].get<int64_t>()));
  std::snprintf(line, sizeof(line), "%.3f s logged of %.3f s (tick %lld of %lld, step %g s)",
                j["duration_s"]["logged"].get<double>(), j["duration_s"]["expected"].get<double>(),
                static_cast<long long>(j["ticks"]["last_logged"].get<int64_t>()),
                static_cast<long long>(j["ticks"]["expected"].get<int64_t>()), j["step_s"].get<double>());
  row("duration:", line);
  row("log:", j["log"].get<std::string>() + ", " + humanBytes(j["log_bytes"].get<int64_t>()) + ", " +
                  std::to_string(j["messages"].get<int64_t>()) + " messages");
  const auto& p = j["provenance"];
  row("build:", "aerocosim " + p["version"].get<std::string>() + ", revision " + p["revision"].get<std::string>() +
                    (p["dirty"].get<bool>() ? " (dirty)" : "") + ", " + p["build_type"].get<std::string>() +
                    ", built " + p["build_date"].get<std::string>());
  row("host:", p["host"].get<std::string>() + ", started " + p["started_utc"].get<std::string>());
  row("command:", p["command_line"].get<std::string>());
  o << "channels:\n";
  std::snprintf(line, sizeof(line), "  %-20s %-20s %10s %10s %10s\n", "name", "type", "messages", "rate Hz", "size");
  o << line;
  for (const auto& c : j["channels"]) {
    char rate[32] = "-";
    if (!c["rate_hz"].is_null()) std::snprintf(rate, sizeof(rate), "%.1f", c["rate_hz"].get<double>());
    std::snprintf(line, sizeof(line), "  %-20s %-20s %10lld %10s %10s\n", c["name"].get<std::string>().c_str(),
                  c["type"].get<std::string>().c_str(), static_cast<long long>(c["messages"].get<int64_t>()), rate,
                  humanBytes(c["bytes"].get<int64_t>()).c_str());
    o << line;
  }
  return o.str();
}

int infoCommand(const std::string& run_dir, bool json, std::optional<int64_t> run_id) {
  try {
    const nlohmann::json j = runInfo(run_dir, run_id);
    if (json)
      std::cout << j.dump(2) << "\n";
    else
      std::cout << humanRunInfo(j);
    if (j["status"] == "complete") return 0;
    std::cerr << "aerocosim info: " << run_dir << ": the run is " << j["status"].get<std::string>()
              << " (what the log holds is shown above)" << std::endl;
    return 1;
  } catch (const NotARunDirectory& e) {
    std::cerr << "aerocosim info: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aerocosim info: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace aerocosim
