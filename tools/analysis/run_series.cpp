#include "tools/analysis/run_series.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "aerocosim/event_t.hpp"
#include "aerocosim/plant_state_t.hpp"

#include "cosim/bus.h"
#include "cosim/channels.h"
#include "tools/analysis/log_analysis.h"

namespace aerocosim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// "u_t[N]" -> ("u_t", "N"); a name without brackets has unit "-".
std::pair<std::string, std::string> splitUnit(const std::string& named) {
  const auto open = named.find('[');
  if (open == std::string::npos || named.back() != ']') return {named, "-"};
  return {named.substr(0, open), named.substr(open + 1, named.size() - open - 2)};
}

/// The tools' own columns of the tick table, after time and the vehicle's columns: each input
/// (applied, commanded, saturated, power, work), then the energies.
void addGenericColumns(const run_meta_t& meta, SeriesTable& t) {
  for (const auto& named : meta.input_names) {
    const auto [n, unit] = splitUnit(named);
    t.addColumn(n, unit, "input applied over the step that ends at this tick (after the limits)");
    t.addColumn(n + "_cmd", unit, "last command the plant received");
    t.addColumn(n + "_saturated", "-", "1 where the limits changed the command");
    t.addColumn(n + "_power", "W", "power of the input");
    t.addColumn(n + "_work", "J", "work done by the input since t = 0");
  }
  t.addColumn("energy", "J", "total mechanical energy");
  t.addColumn("kinetic_energy", "J", "kinetic energy");
  t.addColumn("gravity_energy", "J", "gravity potential energy");
  t.addColumn("elastic_energy", "J", "energy stored in springs (0 without)");
  t.addColumn("internal_work", "J", "work of internal non-conservative forces since t = 0 (the grasp)");
}

void genericRow(const plant_state_t& s, std::vector<double>& row) {
  for (int k = 0; k < s.nu; ++k) {
    row.push_back(s.u_applied[k]);
    row.push_back(s.u_cmd[k]);
    row.push_back(s.saturated[k] ? 1.0 : 0.0);
    row.push_back(s.input_power[k]);
    row.push_back(s.work[k]);
  }
  for (double x : {s.energy, s.kinetic_energy, s.gravity_energy, s.elastic_energy, s.internal_work}) row.push_back(x);
}

}  // namespace

int SeriesTable::addColumn(const std::string& name, const std::string& unit, const std::string& description) {
  if (find(name) >= 0) throw std::logic_error("series: two columns named " + name);
  columns_.push_back({name, unit, description, {}});
  return static_cast<int>(columns_.size()) - 1;
}

void SeriesTable::appendRow(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error("series: a row of " + std::to_string(row.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  for (std::size_t i = 0; i < row.size(); ++i) columns_[i].values.push_back(row[i]);
}

int SeriesTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i].name == name) return static_cast<int>(i);
  return -1;
}

const SeriesColumn& SeriesTable::column(const std::string& name) const {
  const int i = find(name);
  if (i < 0) throw std::out_of_range("series: no column named " + name);
  return columns_[i];
}

bool SeriesTable::hasData(const std::string& name) const {
  const int i = find(name);
  if (i < 0) return false;
  for (double v : columns_[i].values)
    if (!std::isnan(v)) return true;
  return false;
}

std::string RunSeries::incompleteness() const {
  if (last_tick >= meta.n_ticks && damaged)
    return run_dir + "/log.lcm is damaged: what the skipped bytes held is missing (" + log_note + ")";
  return run_dir + " ends at tick " + std::to_string(last_tick) + " of " + std::to_string(meta.n_ticks) +
         " (a stopped or failed run, or a truncated file)";
}

std::vector<double> RunSeries::vehicleRow(std::size_t r) const {
  std::vector<double> row;
  for (std::size_t c = first_vehicle_column; c < first_vehicle_column + vehicle_columns; ++c)
    row.push_back(ticks.columns()[c].values[r]);
  return row;
}

RunSeries loadRunSeries(const std::string& run_dir, std::optional<int64_t> run_id) {
  const std::string path = logPathOf(run_dir);
  const auto opened = openRunLog(run_dir, run_id);
  RunLog& log = *opened;
  RunSeries r;
  r.run_dir = run_dir;
  bool have_meta = false;
  // A state's row waits until every message stamped with its tick was seen (the controller's
  // reference of tick k is logged after the plant's state of tick k), then is filled: the
  // vehicle's held references are those of the latest tick <= k.
  std::deque<plant_state_t> pending;
  std::vector<double> row;
  auto flushBefore = [&](int64_t tick) {
    while (!pending.empty() && pending.front().header.tick < tick) {
      const plant_state_t& s = pending.front();
      row.assign(2 + r.vehicle_columns, 0.0);
      row[0] = s.header.sim_time_ns / 1e9;
      row[1] = static_cast<double>(s.header.tick);
      r.tabulator->fillRow(s, row.data() + 2);
      genericRow(s, row);
      r.ticks.appendRow(row);
      pending.pop_front();
    }
  };
  while (const RunLog::Event* ev = log.next()) {
    const std::string& ch = ev->channel;
    if (ch == channels::kRunMeta) {
      if (have_meta) continue;  // one per run
      if (!decodeChecked(ev->data, ev->datalen, r.meta))
        throw std::runtime_error(path + ": RUN_META at byte " + std::to_string(ev->offset) + " does not decode");
      r.scenario = std::make_unique<Scenario>(parseScenario(r.meta.scenario_yaml, path + " (RUN_META scenario)"));
      r.tabulator = r.scenario->vehiclePackage().makeTabulator(*r.scenario);
      r.ticks.addColumn("t", "s", "simulation time of the plant tick");
      r.ticks.addColumn("tick", "-", "plant tick index");
      r.first_vehicle_column = 2;
      const auto cols = r.tabulator->columns();
      r.vehicle_columns = cols.size();
      for (const auto& c : cols) r.ticks.addColumn(c.name, c.unit, c.description);
      addGenericColumns(r.meta, r.ticks);
      for (const auto& sc : r.tabulator->sensorChannels()) {
        RunSeries::Sensor s{sc, {}};
        s.table.addColumn("t", "s", "simulation time of the sample");
        s.table.addColumn("tick", "-", "plant tick of the sample");
        for (const auto& c : sc.columns) s.table.addColumn(c.name, c.unit, c.description);
        r.sensors.push_back(std::move(s));
      }
      have_meta = true;
      continue;
    }
    if (!have_meta) continue;  // nothing before RUN_META can be interpreted
    RawHeader h;
    const bool stamped = peekHeader(ev->data, ev->datalen, h);
    if (ch == channels::kPlantState) {
      plant_state_t s;
      if (!decodeChecked(ev->data, ev->datalen, s))
        throw std::runtime_error(path + ": cannot decode event " + std::to_string(ev->eventnum) + " on PLANT_STATE");
      if (s.nu != r.meta.nu)
        throw std::runtime_error(path + ": PLANT_STATE has " + std::to_string(s.nu) + " inputs, RUN_META names " +
                                 std::to_string(r.meta.nu));
      flushBefore(s.header.tick);
      r.last_tick = std::max(r.last_tick, s.header.tick);
      pending.push_back(std::move(s));
      continue;
    }
    if (stamped) flushBefore(h.tick);
    r.tabulator->onMessage(ch, ev->data, ev->datalen);
    if (channels::startsWith(ch, channels::kEventPrefix)) {
      event_t e;
      if (decodeChecked(ev->data, ev->datalen, e))
        r.events.push_back({e.header.sim_time_ns / 1e9, e.header.tick, ch, e.source, e.kind, e.detail, e.value});
      continue;
    }
    for (auto& sensor : r.sensors) {
      if (sensor.channel.channel != ch) continue;
      std::vector<double> srow(2 + sensor.channel.columns.size(), kNaN);
      if (!stamped || !r.tabulator->sensorRow(ch, ev->data, ev->datalen, srow.data() + 2))
        throw std::runtime_error(path + ": cannot decode event " + std::to_string(ev->eventnum) + " on " + ch);
      srow[0] = h.sim_time_ns / 1e9;
      srow[1] = static_cast<double>(h.tick);
      sensor.table.appendRow(srow);
    }
  }
  if (!have_meta) throw std::runtime_error(path + ": no RUN_META message (not an aerocosim log, or truncated)");
  flushBefore(std::numeric_limits<int64_t>::max());
  if (r.ticks.rows() == 0) throw std::runtime_error(path + ": no PLANT_STATE messages");
  r.log_note = log.skippedSummary();
  r.damaged = log.damaged();
  return r;
}

}  // namespace aerocosim
