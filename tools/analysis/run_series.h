#pragma once
/// @file
/// A run's log as in-memory tables, for `aerocosim export` and `aerocosim report`: the plant
/// ticks (one row per PLANT_STATE: time, the vehicle's own columns from its LogTabulator, then
/// the tools' vehicle-free ones), one table per sensor channel (one row per message), and the events.
/// Columns have a name, an SI unit and a description; NaN marks "does not apply" or "not known".

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerocosim/run_meta_t.hpp"

#include "cosim/log_tabulator.h"
#include "cosim/scenario.h"

namespace aerocosim {

struct SeriesColumn {
  std::string name, unit, description;
  std::vector<double> values;
  /// "x_m[m]": the name with its unit, as headers print it.
  std::string header() const { return name + "[" + unit + "]"; }
};

/// Named columns of equal length.
class SeriesTable {
 public:
  /// Returns the new column's index; throws std::logic_error on a duplicate name.
  int addColumn(const std::string& name, const std::string& unit, const std::string& description);
  /// One row: a value for every column, in their order.
  void appendRow(const std::vector<double>& row);
  std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].values.size(); }
  const std::vector<SeriesColumn>& columns() const { return columns_; }
  /// The column's index, -1 if there is none of that name.
  int find(const std::string& name) const;
  /// Throws std::out_of_range naming the column and the table when there is none of that name.
  const SeriesColumn& column(const std::string& name) const;
  /// Whether the column exists and holds at least one number (not all NaN).
  bool hasData(const std::string& name) const;

 private:
  std::vector<SeriesColumn> columns_;
};

struct RunEvent {
  double t_s;
  int64_t tick;
  std::string channel, source, kind, detail;
  double value;
};

/// Thrown after a run's series were read in full from a log that ends before the run's last
/// tick (a stopped or failed run, a truncated copy): what was read is in `series`.
class IncompleteLog : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunSeries {
  std::string run_dir;
  run_meta_t meta;
  std::unique_ptr<Scenario> scenario;       ///< from RUN_META
  std::unique_ptr<LogTabulator> tabulator;  ///< the vehicle's, over `scenario` (declared after it)
  SeriesTable ticks;                        ///< one row per plant tick
  std::size_t first_vehicle_column = 2;     ///< where the tabulator's columns start in `ticks` (after t, tick)
  std::size_t vehicle_columns = 0;          ///< how many there are (the tools' own follow)
  /// The vehicle's part of row `r` of `ticks`, laid out as LogTabulator::fillRow wrote it.
  std::vector<double> vehicleRow(std::size_t r) const;
  struct Sensor {
    LogTabulator::SensorChannel channel;
    SeriesTable table;  ///< t, tick, then the channel's columns
  };
  std::vector<Sensor> sensors;
  std::vector<RunEvent> events;  ///< every EVENT_* message, in log order
  int64_t last_tick = -1;
  std::string log_note;  ///< what the log reader skipped (other runs, duplicates, damage), "" if nothing
  bool damaged = false;  ///< bytes of the log that are no whole event were skipped (RunLog::damaged)
  bool complete() const { return last_tick >= meta.n_ticks && !damaged; }
  /// "DIR ends at tick K of N (...)" or "DIR/log.lcm is damaged (...)" for an incomplete run.
  std::string incompleteness() const;
};

/// Reads DIR/log.lcm. Throws std::runtime_error naming the file when it is missing, holds no
/// RUN_META or PLANT_STATE, or a PLANT_STATE or sensor message cannot be decoded. An incomplete
/// log is returned as read (check complete()). A log holding several runs is read for one
/// (`run_id`, by default the first); `log_note` says what was skipped.
RunSeries loadRunSeries(const std::string& run_dir, std::optional<int64_t> run_id = std::nullopt);

}  // namespace aerocosim
