#include "tools/analysis/analysis_commands.h"

#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>

#include "cosim/output_file.h"
#include "cosim/vehicle_commands.h"
#include "cosim/vehicle_registry.h"
#include "tools/analysis/compare.h"
#include "tools/analysis/log_analysis.h"
#include "tools/analysis/log_compare.h"
#include "tools/analysis/log_export.h"
#include "tools/analysis/mcap_export.h"
#include "tools/analysis/run_info.h"

namespace aerocosim {
namespace {

/// --run-id: which run of a log that holds several (concatenated logs, a capture of two launches).
void addRunIdOption(CLI::App& cmd, std::optional<int64_t>& run_id) {
  cmd.add_option("--run-id", run_id,
                 "the run to read, of a log that holds several (`aerocosim info` lists them); default: the first");
}

void registerInfo(CLI::App& app, Commands& commands) {
  struct Options {
    std::string dir;
    bool json = false;
    std::optional<int64_t> run_id;
  };
  auto o = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("info", "what a run directory holds: vehicle, scenario, seed, status, channels, provenance");
  cmd->footer(
      "Status: complete, failed or stopped (summary.json), truncated (the log ends early or mid-event).\n"
      "Exit 0: complete; 1: any other status, or no aerocosim log (what can be read is printed);\n"
      "2: DIR is no directory or holds no log.lcm.");
  cmd->add_option("dir", o->dir, "run directory")->required();
  cmd->add_flag("--json", o->json, "print JSON");
  addRunIdOption(*cmd, o->run_id);
  commands.push_back({cmd, [o] { return infoCommand(o->dir, o->json, o->run_id); }});
}

void registerAnalyze(CLI::App& app, Commands& commands) {
  struct Options {
    std::string dir;
    bool json = false;
    std::optional<int64_t> run_id;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("analyze", "metrics of a run directory");
  cmd->add_option("dir", o->dir, "run directory")->required();
  cmd->add_flag("--json", o->json, "print JSON");
  addRunIdOption(*cmd, o->run_id);
  cmd->footer(
      "Exit 0: the metrics of a whole run; 1: the log is missing, unreadable, incomplete or damaged, or a metric\n"
      "failed (what can be computed is printed, what was skipped is said); 2: bad options.");
  commands.push_back({cmd,
                      [o] {
                        const RunMetrics m = analyzeRun(o->dir, o->run_id);
                        if (!m.log_note.empty()) std::cerr << "aerocosim analyze: " << m.log_note << std::endl;
                        if (o->json)
                          std::cout << toJson(m).dump(2) << "\n";
                        else
                          std::cout << humanSummary(m);
                        if (const std::string failed = failedMetricsText(toJson(m)); !failed.empty()) {
                          std::cerr << "aerocosim analyze: " << o->dir << ": " << failed << std::endl;
                          return 1;
                        }
                        if (!toJson(m).value("complete", true)) {
                          std::cerr << "aerocosim analyze: " << o->dir << " holds an incomplete run (its metrics "
                                    << "cover only the ticks logged)" << std::endl;
                          return 1;
                        }
                        if (toJson(m)["log"].value("damaged", false)) {  // named in log_note above
                          std::cerr << "aerocosim analyze: " << o->dir << ": the log is damaged, so the metrics "
                                    << "leave out what the skipped bytes held" << std::endl;
                          return 1;
                        }
                        return 0;
                      },
                      1, 1});
}

void registerExport(CLI::App& app, Commands& commands) {
  struct Options {
    std::string dir, out, csv_dir, format = "csv";
    ExportOptions options;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "export", "a run's time series as tidy CSV: one row per plant tick, name[unit] headers (docs/export.md)");
  cmd->add_option("dir", o->dir, "run directory")->required();
  auto* out_opt = cmd->add_option("--out", o->out, "CSV file to write (default, or -: standard output)");
  cmd->add_option("--csv", o->csv_dir,
                  "directory to write ticks.csv, one <CHANNEL>.csv per sensor channel and events.csv into")
      ->excludes(out_opt);
  cmd->add_option("--channels", o->options.columns_regex,
                  "REGEX: keep the columns (and, with --csv, the sensor channels) whose name matches; "
                  "t and tick always, e.g. --channels '^(x_m|z_m|e_)'");
  auto* every_opt = cmd->add_option("--every", o->options.every, "keep every N-th plant tick (default 1)")
                        ->check(CLI::PositiveNumber);
  cmd->add_option("--format", o->format,
                  "csv (default), or mcap: every message of the run as JSON with a JSON Schema per channel, "
                  "zstd-compressed chunks and an index (needs --out F.mcap; --channels keeps the channels whose "
                  "name matches)")
      ->check(CLI::IsMember({"csv", "mcap"}));
  addRunIdOption(*cmd, o->options.run_id);
  cmd->footer(
      "Exit 0: written; 1: the log is missing, unreadable, damaged or incomplete (what was read is written);\n"
      "2: bad options, or an output file that exists (nothing is overwritten).");
  commands.push_back({cmd, [o, every_opt] {
                        if (o->format == "mcap") {
                          if (o->out.empty() || o->out == "-" || !o->csv_dir.empty() || every_opt->count() > 0)
                            throw std::invalid_argument(
                                "--format mcap writes one file: give --out F.mcap (not standard output, --csv or "
                                "--every; MCAP keeps every message, and a viewer thins them)");
                          McapExportOptions m;
                          m.channels_regex = o->options.columns_regex;
                          m.run_id = o->options.run_id;
                          const McapExportResult r = exportRunMcap(o->dir, o->out, m);
                          std::cerr << "aerocosim export: " << r.total() << " messages on " << r.messages.size()
                                    << " channels in " << o->out << std::endl;
                          return 0;
                        }
                        if (!o->csv_dir.empty()) {
                          const int files = exportRunCsvDirectory(o->dir, o->csv_dir, o->options);
                          std::cerr << "aerocosim export: " << files << " files in " << o->csv_dir << std::endl;
                          return 0;
                        }
                        if (o->out.empty() || o->out == "-") {  // "-": standard output, as for most tools
                          exportRunCsv(o->dir, std::cout, o->options);
                          return 0;
                        }
                        if (::access(o->out.c_str(), F_OK) == 0) {
                          std::cerr << "aerocosim export: " << o->out
                                    << " exists; choose another --out (nothing was overwritten)" << std::endl;
                          return 2;
                        }
                        // The file appears only once the log was read: a bad run directory leaves nothing
                        // behind; an incomplete log keeps the rows it had (and says so).
                        OutputFile out(o->out);
                        long rows = 0;
                        try {
                          rows = exportRunCsv(o->dir, out.stream(), o->options);
                        } catch (const IncompleteLog&) {
                          out.commit();
                          throw;
                        }
                        out.commit();
                        std::cerr << "aerocosim export: " << rows << " rows in " << o->out << std::endl;
                        return 0;
                      }});
}

void registerCompare(CLI::App& app, Commands& commands) {
  struct Options {
    std::vector<std::string> dirs;
    bool json = false;
    std::string table;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("compare", "runs of one vehicle side by side: errors, effort, peak rates");
  cmd->add_option("runs", o->dirs, "run directories")->required();
  cmd->add_flag("--json", o->json, "print JSON");
  std::string table_help = "a table of the runs' vehicle instead of its side-by-side one:";
  for (const auto& type : vehicleTypes())
    if (const VehicleCommands* vehicle = findVehicleCommands(type))
      for (const auto& t : vehicle->compareTables())
        table_help += "\n  " + t.name + " (" + type + "): " + t.description;
  cmd->add_option("--table", o->table, table_help);
  commands.push_back({cmd, [o] { return compareCommand(o->dirs, o->json, o->table); }});
}

void registerDiff(CLI::App& app, Commands& commands) {
  struct Options {
    std::string a, b;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("diff", "are two runs' messages identical, channel by channel (HEALTH aside)?");
  cmd->add_option("run_a", o->a, "run directory")->required();
  cmd->add_option("run_b", o->b, "run directory")->required();
  commands.push_back({cmd,
                      [o] {
                        const LogComparison c = compareLogs(logPathOf(o->a), logPathOf(o->b), {"HEALTH"});
                        for (const std::string& note : c.log_notes) std::cerr << "aerocosim diff: " << note << "\n";
                        if (c.identical) {
                          std::cout << "identical: " << c.messages_compared << " messages\n";
                          return 0;
                        }
                        std::cout << "different: " << c.first_difference << "\n";
                        return 1;
                      },
                      2, 2});
}

}  // namespace

void registerAnalysisCommands(CLI::App& app, Commands& commands) {
  registerInfo(app, commands);
  registerAnalyze(app, commands);
  registerExport(app, commands);
  registerCompare(app, commands);
  registerDiff(app, commands);
}

}  // namespace aerocosim
