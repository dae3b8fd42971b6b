#pragma once
/// @file
/// A paper file (scenarios/papers/*.yaml): what a paper reports, figure by figure and table by
/// table, and the experiments whose runs answer it; the input of `aerocosim reproduce`
/// (docs/reproduce.md). The paper's values are data here, each row naming its figure or table;
/// the verdicts are computed from the runs (row_verdict.h).

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aerocosim {

/// One experiment: a scenario run (with overrides, over seeds), a committed plan's figures, or a
/// probe (an `aerocosim` command that prints JSON, e.g. `model omni_mav equilibrium --json`).
struct PaperExperiment {
  std::string name;
  std::string scenario;                    ///< a scenario name or file; empty for a plan
  std::string plan;                        ///< a plan.json (resolved from the paper file's folder); empty for a run
  std::string plan_as_written;             ///< the same, as the paper file gives it
  std::vector<std::string> probe;          ///< the probe's arguments after `aerocosim`
  std::map<std::string, std::string> set;  ///< --set KEY=VALUE
  std::vector<int64_t> seeds;              ///< empty: the scenario's
  std::map<std::string, std::string> quick_set;  ///< --quick: added to set
  std::vector<int64_t> quick_seeds;              ///< --quick: replaces seeds, if given
  bool expect_lost = false;                      ///< a lost vehicle is a result here (--expect-lost)
};

/// One row of the page: a figure or table of the paper, a claim, and the check that judges it
/// (or a fixed "not applicable" with why, for sketches and parameter tables).
struct PaperRow {
  std::string item;                ///< "Fig. 7", "Table VI"
  std::string claim;               ///< the paper's statement, in its words where it has them
  nlohmann::json check;            ///< kind and its fields (row_verdict.h); null for a fixed verdict
  std::string fixed_verdict, why;  ///< "not applicable" and the reason
  std::string cause;               ///< where the difference is explained, when the runs contradict the claim

  /// The experiments the check names (run, runs, a, b), in that order.
  std::vector<std::string> experiments() const;
};

/// One series of a design curve: an experiment per x, from a template in which "{x}" stands for
/// the x value (in the plan's path, the scenario's set values, the probe's arguments).
struct CurveSeries {
  std::string name;       ///< names the point experiments: CURVE.NAME.X
  std::string title;      ///< the legend
  PaperExperiment point;  ///< the template (its name unused)
  std::vector<double> x;  ///< where it is evaluated (default: the curve's)
  std::string metric;     ///< JSON pointer into the point's summary, plan or probe output
  double scale = 1.0;     ///< the value drawn is metric * scale (e.g. 100 for percent)
  std::string ok;         ///< a boolean the point counts only where true (e.g. /succeeded); empty: any number
  std::vector<std::string> why_not;  ///< what the page says of a point that does not count
  std::string where;                 ///< another series of the curve (a plan one): only where its point counts
};

/// A constant beside a curve (the rigid arm beside the elastic one's curve): an experiment's metric.
struct CurveLine {
  std::string title, experiment, metric;
  double scale = 1.0;
};

/// Beyond the paper: a quantity against a design parameter (docs/reproduce.md, design curves).
struct DesignCurve {
  std::string name, title, note;
  std::string x_label, x_unit, y_label, y_unit;
  bool log_x = false, log_y = false;
  std::vector<double> x;
  std::vector<CurveSeries> series;
  std::vector<CurveLine> lines;
};

struct PaperFile {
  std::string path;
  std::string title, authors, identifier;
  std::vector<std::string> items;  ///< every figure and table of the paper
  std::vector<PaperExperiment> experiments;
  std::vector<PaperRow> rows;
  std::vector<DesignCurve> curves;

  const PaperExperiment* experiment(const std::string& name) const;
};

/// Reads and checks a paper file: every key known, every experiment a scenario or a plan, every
/// row's item among `items` and its runs among the experiments, every item with a row. Throws
/// std::invalid_argument naming the file, the key and the fix.
PaperFile readPaperFile(const std::string& path);

/// The experiment of a curve's series at x: the template with "{x}" replaced by x (shortest
/// text), named CURVE.SERIES.X.
PaperExperiment curvePoint(const DesignCurve& curve, const CurveSeries& series, double x);

/// `pvtol`, `omni` (scenarios/papers/NAME.yaml where the scenarios are) or a file.
std::string findPaperFile(const std::string& name_or_path);

}  // namespace aerocosim
