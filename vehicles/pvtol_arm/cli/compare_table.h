#pragma once
/// @file
/// `aerocosim compare` of PVTOL runs: side by side, as the PVTOL paper's Table VI compares the
/// rigid and the elastic designs: tracking error, control effort, peak link and motor rates.

#include <vector>

#include <nlohmann/json.hpp>

namespace aerocosim::pvtol_arm {

/// runs: analyze's metrics of each run, with "run" = its directory.
void printSideBySide(const std::vector<nlohmann::json>& runs);

}  // namespace aerocosim::pvtol_arm
