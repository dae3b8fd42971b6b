#include "tools/report/report_command.h"

#include <memory>

#include "tools/report/report.h"

namespace aerocosim {

void registerReportCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand(
      "report", "an HTML page comparing runs (and sweeps): figures by gnuplot, metrics side by side, aliasing");
  cmd->add_option("runs", o->inputs, "run directories and sweep directories (of one vehicle)")->required();
  cmd->add_option("--out", o->out_dir, "directory to write index.html, plots/ and data/ into (new or empty)")
      ->required();
  cmd->add_option("--title", o->title, "the page's title (default: the runs' names)");
  auto* vector = cmd->add_option("--vector", o->vector,
                                 "also write every figure as svg or pdf (vector, for a paper), linked under it")
                     ->check(CLI::IsMember({"svg", "pdf"}));
  // --format png|svg|pdf: the figures' format for a paper; the page itself shows the PNGs.
  cmd->add_option_function<std::string>(
         "--format", [o](const std::string& f) { o->vector = f == "png" ? "" : f; },
         "png (default), svg or pdf: the figures for a paper (svg, pdf: beside the page's PNGs, linked under each)")
      ->check(CLI::IsMember({"png", "svg", "pdf"}))
      ->excludes(vector);
  cmd->footer(
      "Open DIR/index.html in a browser; nothing is fetched from the network (docs/report.md).\n"
      "Exit 0: written; 1: a log is unreadable or incomplete (the report shows what was logged),\n"
      "gnuplot is missing or failed, or a sweep has nothing to plot (no key varied over numbers and no log\n"
      "kept: tables only; sweep --keep-logs for envelopes);\n"
      "2: bad input (nothing written).");
  commands.push_back({cmd, [o] { return reportCommand(*o); }});
}

}  // namespace aerocosim
