#pragma once
/// @file
/// Beyond the papers: design curves on `aerocosim reproduce`'s page (a quantity against a design
/// parameter, e.g. the throw distance against the spring stiffness k_e, planned and flown, with
/// the rigid arm as a line). A curve is a paper file's `curves:` entry (paper_file.h); its
/// points are experiments like the rows' (runs, plans, probes), and where a point does not
/// count (a plan IPOPT did not solve, a lost vehicle, an equilibrium that does not exist) the
/// page says why instead of drawing it. docs/reproduce.md.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/reproduce/paper_file.h"
#include "tools/reproduce/row_verdict.h"

namespace aerocosim {

/// Every point experiment of the file's curves: a series with `where` only at the x where that
/// plan series' point counts (its plan read now; no trajectory to fly otherwise).
std::vector<PaperExperiment> curveExperiments(const PaperFile& f);

/// Each curve from the experiments' results: {name, title, note, x: {label, unit, log}, y,
/// series: [{name, title, points: [{x, value | null, counts, why_not, dirs}]}], lines: [{title,
/// value | null}]}. A point's value is the mean over its results that count.
nlohmann::json evaluateCurves(const PaperFile& f, const ExperimentMetrics& metrics,
                              const std::map<std::string, std::vector<std::string>>& dirs_of);

/// Draws every curve with gnuplot into OUT/curves (a TSV of its points and a PNG each) and sets
/// each curve's "figure" (relative to OUT). Throws std::runtime_error if gnuplot fails.
void drawCurves(nlohmann::json& curves, const std::string& out_dir);

/// The page's section of the curves: each one's figure and the table of its points.
std::string curvesSection(const nlohmann::json& curves);

}  // namespace aerocosim
