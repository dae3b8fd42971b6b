#pragma once
/// @file
/// `aerocosim report RUN_DIR... --out DIR`: a self-contained HTML page (DIR/index.html, the
/// figures as PNG files beside it, no network) that compares runs: flat outputs against their
/// references, errors, inputs with their limits and saturation, rates, the spring, energy,
/// events, a stroboscopic sketch of each run, the metrics side by side with differences and
/// ratios, the aliasing check, and for sweep directories min-max envelopes across the points
/// (docs/report.md).

#include <string>
#include <vector>

namespace aerocosim {

struct ReportOptions {
  std::vector<std::string> inputs;  ///< run directories (log.lcm) and sweep directories (sweep.csv)
  std::string out_dir;
  std::string title;   ///< default: the runs' labels
  std::string vector;  ///< "svg" or "pdf": every figure also in that vector format, for a paper; "": PNG only
};

/// Returns the exit code: 0 written; 1 a log could not be read, a run is incomplete, gnuplot
/// failed or a sweep kept no logs (the report is still written); 2 bad input (nothing written).
int reportCommand(const ReportOptions& options);

}  // namespace aerocosim
