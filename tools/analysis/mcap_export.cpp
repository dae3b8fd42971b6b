#include "tools/analysis/mcap_export.h"

#include <unistd.h>

#include <iostream>
#include <memory>
#include <regex>
#include <stdexcept>
#include <vector>

#include "aerocosim/run_meta_t.hpp"

#include "cosim/build_info.h"
#include "cosim/channels.h"
#include "cosim/number_text.h"
#include "cosim/run_log.h"
#include "tools/analysis/log_analysis.h"  // openRunLog, logPathOf
#include "tools/analysis/run_series.h"    // IncompleteLog
#include "tools/interchange/mcap_writer.h"
#include "tools/interchange/message_json.h"

namespace aerocosim {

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
  MessageJson to_json;
  to_json.setRunMeta(meta);
  std::map<std::string, uint16_t> schema_ids;  // schema name -> id
  std::map<std::string, uint16_t> channel_ids;
  McapExportResult result;
  int64_t last_tick = -1;
  while (const RunLog::Event* ev = log.next()) {
    const std::string& ch = ev->channel;
    if (keep && !std::regex_search(ch, *keep)) continue;
    const std::optional<JsonMessage> m = to_json.translate(ch, ev->data, static_cast<std::size_t>(ev->datalen));
    if (!m) {
      ++result.left_out[ch];
      continue;
    }
    if (ch == channels::kPlantState) last_tick = std::max(last_tick, m->tick);
    auto channel = channel_ids.find(ch);
    if (channel == channel_ids.end()) {
      auto schema = schema_ids.find(m->schema_name);
      if (schema == schema_ids.end())
        schema =
            schema_ids.emplace(m->schema_name, mcap.addSchema(m->schema_name, "jsonschema", to_json.schemaText(ch, *m)))
                .first;
      channel = channel_ids
                    .emplace(ch, mcap.addChannel(ch, schema->second, "json",
                                                 {{"lcm_type", "aerocosim." + m->type->name}, {"time", "simulation"}}))
                    .first;
    }
    const auto t = static_cast<uint64_t>(std::max<int64_t>(m->sim_time_ns, 0));
    mcap.write(channel->second, static_cast<uint32_t>(m->seq), t, t, jsonText(m->value));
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
