#include "tools/reproduce/reproduce_command.h"

#include <memory>

#include "tools/reproduce/reproduce.h"

namespace aerocosim {

void registerReproduceCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<ReproduceOptions>();
  auto* cmd = app.add_subcommand(
      "reproduce", "run every experiment of a paper and judge each of its figures and tables: one HTML page");
  cmd->add_option("paper", o->paper, "pvtol or omni (scenarios/papers/NAME.yaml), or a paper file")->required();
  cmd->add_option("--out", o->out_dir, "directory for index.html, reproduce.json, runs/, figures/ (new or empty)")
      ->required();
  cmd->add_flag("--quick", o->quick,
                "the short version (each experiment's quick: overrides): minutes, not the full runs");
  cmd->add_option("--jobs", o->jobs, "runs at a time")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_flag(
      "--no-figures", [o](int64_t) { o->figures = false; }, "no report per figure or table");
  cmd->add_flag(
      "--no-progress", [o](int64_t) { o->progress = false; }, "no line per finished run");
  cmd->footer(
      "Verdicts: reproduced (within the row's tolerance), qualitatively, contradicted (with its cause, where found),\n"
      "not applicable (sketches, parameter tables), not measured (a run failed). docs/reproduce.md.\n"
      "Exit 0: written; 1: a run failed or a report could not be made (the page says which); 2: bad input.");
  commands.push_back({cmd, [o] { return reproduceCommand(*o); }});
}

}  // namespace aerocosim
