#pragma once
/// @file
/// `aerocosim export`: a run's time series as CSV, one row per plant tick (truth, inputs,
/// energy, and the reference where the controller published one), for plotting elsewhere.

#include <ostream>
#include <string>

namespace aerocosim {

/// Writes the CSV of DIR/log.lcm to `out`; returns the number of rows. Throws
/// std::runtime_error naming the file when the log is missing or unreadable.
long exportRunCsv(const std::string& run_dir, std::ostream& out);

}  // namespace aerocosim
