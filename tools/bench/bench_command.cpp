#include "tools/bench/bench_command.h"

#include <memory>

#include "tools/bench/bench.h"

namespace aerocosim {

void registerBenchCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand(
      "bench", "real-time factors and peak memory: in-process, multi-process, protocol floor, compute floor");
  cmd->add_option("--scenario", o->scenarios,
                  "scenario name or file (repeatable; default rc_tracking ec_tracking eg_tracking omni_pjd2)");
  cmd->add_option("--duration", o->duration_s, "sim seconds per run (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--repeat", o->repeats, "runs per figure, the best reported (default 1)")->check(CLI::Range(1, 100));
  cmd->add_flag("--json", o->json,
                "JSON per scenario: inprocess_rtf, multiprocess_rtf, floor_rtf, compute_rtf, peak_rss_mb, "
                "command_inprocess_rtf, command_multiprocess_rtf, analyze_mb_per_s, python_mb_per_s; workflow: "
                "sweep_speedup_2_jobs (and plan_s)");
  cmd->add_flag("--plans", o->plans, "also time `plan throw --hold-altitude` for RC and EC k_e 8 (minutes)");
  commands.push_back({cmd, [o] { return benchCommand(*o); }});
}

}  // namespace aerocosim
