#include "tools/analysis/mcap_export.h"

#include <unistd.h>

#include <iostream>
#include <memory>
#include <regex>
#include <stdexcept>
#include <vector>

#include "aerocosim/run_meta_t.hpp"

#include "cosim/build_info.h"
#include "cosim/bus.h"
#include "cosim/channels.h"
#include "cosim/lcm_type_catalog.h"
#include "cosim/number_text.h"
#include "cosim/run_log.h"
#include "tools/analysis/log_analysis.h"  // openRunLog, withoutUnit
#include "tools/analysis/run_series.h"    // IncompleteLog
#include "tools/interchange/mcap_writer.h"

namespace aerocosim {
namespace {

/// PLANT_STATE's arrays and the RUN_META list that names their entries.
struct NamedArray {
  const char* field;
  std::vector<std::string> run_meta_t::*names;
};
const NamedArray kNamedArrays[] = {
    {"q", &run_meta_t::q_names},
    {"v", &run_meta_t::v_names},
    {"u_cmd", &run_meta_t::input_names},
    {"u_applied", &run_meta_t::input_names},
    {"saturated", &run_meta_t::input_names},
    {"input_power", &run_meta_t::input_names},
    {"work", &run_meta_t::input_names},
    {"extra", &run_meta_t::extra_names},
};

std::string unitOf(const std::string& name_with_unit) {
  const auto b = name_with_unit.find('[');
  const auto e = name_with_unit.find(']', b);
  return b == std::string::npos || e == std::string::npos ? "" : name_with_unit.substr(b + 1, e - b - 1);
}

/// PLANT_STATE as the vehicle names it: each array an object keyed by RUN_META's names (x_m,
/// theta12, u_t, ...), where the sizes agree; an array RUN_META does not name stays one.
void nameArrays(const run_meta_t& meta, nlohmann::json& state) {
  for (const auto& a : kNamedArrays) {
    const auto& names = meta.*a.names;
    auto it = state.find(a.field);
    if (it == state.end() || !it->is_array() || it->size() != names.size()) continue;
    nlohmann::json named = nlohmann::json::object();
    for (std::size_t i = 0; i < names.size(); ++i) named[withoutUnit(names[i])] = (*it)[i];
    *it = std::move(named);
  }
}

void nameArraysInSchema(const run_meta_t& meta, nlohmann::json& schema) {
  for (const auto& a : kNamedArrays) {
    const auto& names = meta.*a.names;
    auto& p = schema["properties"][a.field];
    const nlohmann::json items = p.value("items", nlohmann::json::object());
    const std::string about = p.value("description", "");
    nlohmann::json props = nlohmann::json::object();
    for (const auto& n : names) {
      nlohmann::json e = items;
      const std::string unit = unitOf(n);
      e["description"] = n + (about.empty() ? "" : ": " + about);
      if (!unit.empty()) e["unit"] = unit;
      props[withoutUnit(n)] = e;
    }
    p = {{"type", "object"}, {"properties", props}};
    if (!about.empty()) p["description"] = about;
  }
}

std::string jsonText(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

int64_t McapExportResult::total() const {
  int64_t n = 0;
  for (const auto& [ch, k] : messages) n += k;
  return n;
}

McapExportResult exportRunMcap(const std::string& run_dir, const std::string& out_path,
                               const McapExportOptions& options) {
  std::unique_ptr<std::regex> keep;
  if (!options.channels_regex.empty()) {
    try {
      keep = std::make_unique<std::regex>(options.channels_regex, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw std::invalid_argument("--channels '" + options.channels_regex + "': not a regular expression (" + e.what() +
                                  ")");
    }
  }
  if (::access(out_path.c_str(), F_OK) == 0)
    throw std::invalid_argument(out_path + " exists; choose another --out (nothing was overwritten)");
  const auto opened = openRunLog(run_dir, options.run_id);
  RunLog& log = *opened;
  const LcmTypeCatalog& catalog = LcmTypeCatalog::aerocosim();

  // RUN_META first (the plant publishes it before tick 0): it names PLANT_STATE's entries.
  std::optional<run_meta_t> meta;
  while (const RunLog::Event* ev = log.next()) {
    run_meta_t m;
    if (ev->channel == channels::kRunMeta && decodeChecked(ev->data, ev->datalen, m)) {
      meta = m;
      break;
    }
  }
  if (!meta)
    throw std::runtime_error(logPathOf(run_dir) + ": no RUN_META message (not an aerocosim log, or truncated)");
  log.rewind();

  McapWriter mcap(out_path, std::string("aerocosim ") + build_info::kVersion);
  mcap.addMetadata("aerocosim_run", {{"vehicle", meta->vehicle},
                                     {"case", meta->case_name},
                                     {"seed", std::to_string(meta->seed)},
                                     {"run_id", std::to_string(meta->header.run_id)},
                                     {"scenario_hash", std::to_string(meta->scenario_hash)},
                                     {"step_s", shortestNumber(meta->step_s)},
                                     {"n_ticks", std::to_string(meta->n_ticks)},
                                     {"revision", meta->revision},
                                     {"started_utc", meta->started_utc},
                                     {"command_line", meta->command_line},
                                     {"scenario_yaml", meta->scenario_yaml}});
  std::map<std::string, uint16_t> schema_ids;  // schema name -> id
  std::map<std::string, uint16_t> channel_ids;
  McapExportResult result;
  int64_t last_tick = -1;
  while (const RunLog::Event* ev = log.next()) {
    const std::string& ch = ev->channel;
    if (keep && !std::regex_search(ch, *keep)) continue;
    const auto size = static_cast<std::size_t>(ev->datalen);
    const LcmType* type = catalog.typeOf(ev->data, size);
    std::optional<nlohmann::json> j = type ? catalog.toJson(*type, ev->data, size) : std::nullopt;
    RawHeader h;
    if (!j || !peekHeader(ev->data, size, h)) {
      ++result.left_out[ch];
      continue;
    }
    const bool plant_state = ch == channels::kPlantState && type->name == "plant_state_t";
    if (plant_state) {
      nameArrays(*meta, *j);
      last_tick = std::max(last_tick, h.tick);
    }
    auto channel = channel_ids.find(ch);
    if (channel == channel_ids.end()) {
      // PLANT_STATE's schema is the vehicle's (named arrays); the others are their type's.
      const std::string schema_name =
          "aerocosim." + type->name + (plant_state ? " (" + meta->vehicle + " " + meta->case_name + ")" : "");
      auto schema = schema_ids.find(schema_name);
      if (schema == schema_ids.end()) {
        nlohmann::json s = catalog.jsonSchema(*type);
        if (plant_state) nameArraysInSchema(*meta, s);
        schema = schema_ids.emplace(schema_name, mcap.addSchema(schema_name, "jsonschema", jsonText(s))).first;
      }
      channel = channel_ids
                    .emplace(ch, mcap.addChannel(ch, schema->second, "json",
                                                 {{"lcm_type", "aerocosim." + type->name}, {"time", "simulation"}}))
                    .first;
    }
    const auto t = static_cast<uint64_t>(std::max<int64_t>(h.sim_time_ns, 0));
    mcap.write(channel->second, static_cast<uint32_t>(h.seq), t, t, jsonText(*j));
    ++result.messages[ch];
  }
  mcap.commit();
  if (!log.skippedSummary().empty()) std::cerr << "aerocosim export: " << log.skippedSummary() << std::endl;
  if (!result.left_out.empty()) {
    std::string what;
    for (const auto& [ch, n] : result.left_out) what += (what.empty() ? "" : ", ") + ch + " " + std::to_string(n);
    std::cerr << "aerocosim export: left out messages of no aerocosim type, or that do not decode: " << what
              << std::endl;
  }
  if (log.damaged())
    throw IncompleteLog(logPathOf(run_dir) + " is damaged (" + log.skippedSummary() + "); " +
                        std::to_string(result.total()) + " messages were written to " + out_path);
  if (!keep && last_tick < meta->n_ticks)
    throw IncompleteLog(run_dir + " ends at tick " + std::to_string(last_tick) + " of " +
                        std::to_string(meta->n_ticks) + " (a stopped or failed run, or a truncated file); " +
                        std::to_string(result.total()) + " messages were written to " + out_path);
  return result;
}

}  // namespace aerocosim
