#pragma once
/// @file
/// A row of `aerocosim reproduce` judged from the runs: the check of a paper file's row
/// (paper_file.h) applied to the metrics of its experiments (each run's summary.json, or a
/// plan's plan.json). Kinds of check:
///   value    ours (the mean over the runs) against the paper's number: within `tolerance`
///            (relative, or in the unit with `absolute: true`) reproduced, within 3x
///            qualitatively, else contradicted
///   order    which of experiments a and b has the better metric (`better: lower | higher`, or a
///            text such as `tracked`), against the paper's (`paper_better: a | b`); a tie (within
///            `tie`, relative) is qualitatively. `within_limits: true` takes each side's best run
///            among those with no input saturated
///   close    a and b within `tolerance` (relative) of each other
///   tracked  every run keeps its vehicle (verdict tracked) and the metric is at most `max`
///            (over it: qualitatively)
/// A run without the metric (failed, or never written) makes the row "not measured".

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/reproduce/paper_file.h"

namespace aerocosim {

/// Each experiment's metrics, one object per run (its seeds); null where a run left none.
using ExperimentMetrics = std::map<std::string, std::vector<nlohmann::json>>;

/// {item, claim, check, paper, ours, verdict, note, cause (when not reproduced)}.
nlohmann::json judgeRow(const PaperRow& row, const ExperimentMetrics& metrics);

/// The value at a JSON pointer, where an array index may be -1 (the last element); null if absent.
nlohmann::json metricAt(const nlohmann::json& metrics, const std::string& pointer);

/// A number as the reproduce page writes it: four significant digits.
std::string pageNumber(double v);
/// A metric's value as the page writes it: text as is, a number as pageNumber, null as "".
std::string pageValue(const nlohmann::json& v);

}  // namespace aerocosim
