#pragma once
/// @file
/// `aerocosim export`: a run's time series as tidy CSV (docs/export.md): one row per plant tick,
/// the same columns for every case of a vehicle (empty where a quantity does not apply), each
/// header `name[unit]`, the references held between their samples, error columns; with a
/// directory, also one file per sensor channel and the events.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "tools/analysis/run_series.h"  // IncompleteLog

namespace aerocosim {

struct ExportOptions {
  std::string columns_regex;      ///< keep the columns whose name matches (t and tick always); "" keeps all
  int every = 1;                  ///< keep every N-th plant tick (ticks 0, N, 2N, ...)
  std::optional<int64_t> run_id;  ///< the run of a log that holds several (default: the first)
};

/// The plant-tick table of DIR/log.lcm as CSV on `out`; returns the number of rows. Throws
/// std::runtime_error naming the file when the log is missing or unreadable,
/// std::invalid_argument when the options select nothing or are invalid (before writing), and
/// IncompleteLog after writing every row of a log that ends before the run's last tick.
long exportRunCsv(const std::string& run_dir, std::ostream& out, const ExportOptions& options = {});

/// The same as files in `out_dir` (created; it must not hold any of them): ticks.csv, one
/// <CHANNEL>.csv per sensor channel that the regex selects (by channel name or column), and
/// events.csv. Every file appears whole or not at all; returns the number of files written.
int exportRunCsvDirectory(const std::string& run_dir, const std::string& out_dir, const ExportOptions& options);

}  // namespace aerocosim
