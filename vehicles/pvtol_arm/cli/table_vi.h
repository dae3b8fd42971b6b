#pragma once
/// @file
/// `aerocosim compare --table-vi`: the PVTOL paper's Table VI (which joint suits which task)
/// from measured runs. Runs are grouped by task (tracking, swing, grasp, throw: from their
/// scenarios) and design (rigid RC/RG, elastic EC/EG); for each task with both designs, the
/// figure behind the verdict decides it and is printed with the paper's verdict:
///   tracking  RMS position error of the output point   (lower is better; paper: rigid)
///   grasping  RMS position error, the grasp included   (lower; paper: rigid)
///   swing     link / motor peak rate (amplification)   (higher; paper: elastic)
///   throwing  distance past the end effector, landed   (farther; paper: elastic)
/// A run that did not complete loses its task.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aerocosim::pvtol_arm {

/// runs: analyze's metrics of each run (with "run" = its directory). Returns the table as JSON.
nlohmann::json tableVi(const std::vector<nlohmann::json>& runs);
std::string tableViText(const nlohmann::json& table);

}  // namespace aerocosim::pvtol_arm
