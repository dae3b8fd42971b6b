#pragma once
/// @file
/// `aerocosim reproduce PAPER --out DIR [--quick]`: every experiment of a paper file
/// (paper_file.h) run, each row of the paper judged from the runs (row_verdict.h), and one page
/// written: DIR/index.html (a row per figure and table of the paper: the claim, the paper's
/// value, ours, the verdict, the cause where they differ, links to the runs and to a report of
/// them), DIR/reproduce.json (the same as data), DIR/runs/ (every run) and DIR/figures/ (one
/// `aerocosim report` per figure or table). docs/reproduce.md.

#include <string>

namespace aerocosim {

struct ReproduceOptions {
  std::string paper;  ///< pvtol, omni, or a paper file
  std::string out_dir;
  bool quick = false;    ///< each experiment's `quick:` overrides (short runs, fewer seeds)
  int jobs = 2;          ///< runs at a time
  bool figures = true;   ///< a report per figure or table
  bool progress = true;  ///< a line per finished run on stderr
};

/// 0: written, every run ran (whatever the verdicts); 1: a run failed unexpectedly or a report
/// could not be made (the page is still written, and says which); 2: bad input (nothing run).
int reproduceCommand(const ReproduceOptions& options);

}  // namespace aerocosim
