#pragma once
/// @file
/// `aerocosim export`: a run's time series as CSV, one row per plant tick (truth, inputs,
/// energy, and the reference where the controller published one), for plotting elsewhere.

#include <ostream>
#include <stdexcept>
#include <string>

namespace aerocosim {

/// Writes the CSV of DIR/log.lcm to `out`; returns the number of rows. Throws
/// std::runtime_error naming the file when the log is missing or unreadable.
/// Thrown after writing every row of a log that ends before the run's last tick.
class IncompleteLog : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

long exportRunCsv(const std::string& run_dir, std::ostream& out);

}  // namespace aerocosim
