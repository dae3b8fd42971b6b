#pragma once
/// @file
/// `aerocosim compare --table table-vi`: the PVTOL paper's Table VI (which joint suits which
/// task) from measured runs. Runs are grouped by task (tracking, swing, grasp, throw: from their
/// scenarios) and design (rigid RC/RG, elastic EC/EG); each row is one criterion of a task, and
/// for each with both designs the figure decides it and is printed with the paper's verdict:
///   tracking, grasping  RMS position error of the output point, and the effort of tau and of
///                       u_r (int u^2 dt): lower is better; paper: rigid. The first run counts.
///   swing               peak link rate among the runs with no input saturated (e.g. a sweep of
///                       the swing's amplitude): higher; paper: elastic
///   throwing            distance past the end effector, landed: farther; paper: elastic
/// A run that did not complete has no figure.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aerocosim::pvtol_arm {

/// runs: analyze's metrics of each run (with "run" = its directory). Returns the table as JSON,
/// one object per row: task, figure, unit, higher_is_better, paper, rigid/elastic ({run, case,
/// value}; a swing row adds runs and runs_within_limits), measured, agrees_with_paper, note.
nlohmann::json tableVi(const std::vector<nlohmann::json>& runs);
std::string tableViText(const nlohmann::json& table);

}  // namespace aerocosim::pvtol_arm
