#include "tools/report/report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cosim/output_file.h"
#include "tools/analysis/log_analysis.h"
#include "tools/analysis/run_series.h"
#include "tools/cli/cli_util.h"
#include "tools/report/html_text.h"
#include "tools/report/report_plots.h"
#include "tools/report/report_tables.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Rows of a data file for the figures (a 10 s run at 1 kHz is thinned to every 3rd tick).
constexpr std::size_t kPlotRows = 4000;
/// Snapshots in a stroboscopic sketch, and points of the path under it.
constexpr int kSnapshots = 12;
constexpr int kPathPoints = 600;
/// Events marked on the time figures, per run (every one is in the events table).
constexpr std::size_t kMarkedEvents = 12;

struct ReportRun {
  std::string dir, label;
  RunSeries series;
  nlohmann::json metrics;
  std::string data_file;                            ///< relative to the report directory
  std::map<std::string, std::string> sensor_files;  ///< each sensor channel's samples, relative to the report directory
};

struct ReportSweep {
  std::string dir;
  std::vector<ReportRun> points;                    ///< those whose log was kept
  std::vector<std::vector<std::string>> csv;        ///< sweep.csv, cells
  std::vector<std::vector<std::string>> aggregate;  ///< aggregate.csv (per grid point over its seeds), if any
  /// A Monte-Carlo's points (by directory name): their grid point and its values ("ke=8"), from sweep.json.
  std::map<std::string, std::pair<int, std::string>> grid_point_of;
  int figures = 0;  ///< drawn for it (its metrics against its keys, its envelopes)
};

std::string html(const std::string& s) { return htmlText(s); }

std::string number(double v, int digits = 4) {
  if (std::isnan(v)) return "&ndash;";
  char b[40];
  std::snprintf(b, sizeof(b), "%.*g", digits, v);
  return b;
}

std::string baseName(const std::string& dir) {
  std::string d = dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return fs::path(d).filename().string();
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.push_back(cell), cell.clear();
      else
        cell += c;
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

/// The tick table, thinned to about kPlotRows rows, tab-separated (NaN where empty).
void writeData(const SeriesTable& t, const std::string& path) {
  std::ofstream out(path);
  out << "#";
  for (const auto& c : t.columns()) out << " " << c.header();
  out << "\n";
  const std::size_t stride = std::max<std::size_t>(1, t.rows() / kPlotRows);
  char b[32];
  for (std::size_t r = 0; r < t.rows(); r += stride) {
    for (std::size_t k = 0; k < t.columns().size(); ++k) {
      const double v = t.columns()[k].values[r];
      std::snprintf(b, sizeof(b), "%.7g", v);
      out << (k ? "\t" : "") << (std::isnan(v) ? "NaN" : b);
    }
    out << "\n";
  }
  closeOrThrow(out, path);
}

int columnOf(const RunSeries& r, const std::string& name) { return r.ticks.find(name) + 1; }  // 1-based, 0: none

std::vector<VerticalMark> eventMarks(const std::vector<const ReportRun*>& runs) {
  std::vector<VerticalMark> marks;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::size_t n = 0;
    for (const auto& e : runs[i]->series.events) {
      if (n++ >= kMarkedEvents) break;
      // The same event at the same instant in several runs (every run's release at t_L) is one
      // mark, not labels drawn over each other.
      const auto same = std::find_if(marks.begin(), marks.end(), [&](const VerticalMark& m) {
        return m.label == e.kind && std::fabs(m.t - e.t_s) < 1e-9;
      });
      if (same == marks.end()) marks.push_back({e.t_s, e.kind, static_cast<int>(i) + 1});
    }
  }
  // In time order, each label at a height where it overlaps no other.
  std::stable_sort(marks.begin(), marks.end(), [](const VerticalMark& a, const VerticalMark& b) { return a.t < b.t; });
  double span_s = 0;
  for (const auto* r : runs)
    if (r->series.ticks.rows() > 0) span_s = std::max(span_s, r->series.ticks.column("t").values.back());
  stackLabels(marks, span_s);
  return marks;
}

/// A y axis that names its quantities, not only their unit: "e_x, e_z, e_p [m]" (a reference
/// and a sensor's samples of a quantity named once; more than three as "first ... last").
std::string quantityAxis(const std::vector<std::string>& columns, const std::string& unit) {
  std::vector<std::string> names;
  for (std::string c : columns) {
    if (const auto slash = c.find('/'); slash != std::string::npos) c = c.substr(slash + 1);
    if (c.size() > 4 && c.compare(c.size() - 4, 4, "_ref") == 0) continue;
    if (std::find(names.begin(), names.end(), c) == names.end()) names.push_back(c);
  }
  std::string text;
  if (names.size() > 3)
    text = names.front() + " ... " + names.back();
  else
    for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text + " [" + unit + "]";
}

/// How a panel's values are drawn: errors are small against the outputs, so the errors section
/// draws metres as millimetres and radians as milliradians (the data files stay SI).
struct Display {
  std::string unit;
  double scale = 1.0;
};
Display displayOf(const LogTabulator::Panel& panel) {
  if (panel.key == "errors" && panel.unit == "m") return {"mm", 1e3};
  if (panel.key == "errors" && panel.unit == "rad") return {"mrad", 1e3};
  return {panel.unit, 1.0};
}
std::vector<Curve> scaledBy(std::vector<Curve> curves, double scale) {
  for (auto& c : curves) c.scale = scale;
  return curves;
}

/// The panels of every run's vehicle, by title, in the order they first appear.
std::vector<LogTabulator::Panel> panelsOf(const std::vector<const ReportRun*>& runs) {
  std::vector<LogTabulator::Panel> out;
  std::set<std::string> seen;
  for (const auto* r : runs)
    for (const auto& p : r->series.tabulator->panels())
      if (seen.insert(p.title).second) out.push_back(p);
  return out;
}

struct Figure {
  std::string section, png, caption;
  std::string note = "";  ///< shown under the figure
};

/// Curves of one panel over the runs. A reference (`<q>_ref`) takes the colour of its quantity,
/// dashed: of <q> if the panel has it, else of the panel's k-th other column for its k-th
/// reference (x_m with x_ref). One run: one colour per quantity. Several runs: one colour per
/// run (in every figure the same), one dash per quantity.
/// A panel column "CHANNEL/column" is a sensor's samples (points), e.g. "SENSOR_ATTITUDE/theta1".
bool sensorColumn(const std::string& c, std::string& channel, std::string& column) {
  const std::size_t slash = c.find('/');
  if (slash == std::string::npos) return false;
  channel = c.substr(0, slash);
  column = c.substr(slash + 1);
  return true;
}

std::vector<Curve> panelCurves(const std::vector<const ReportRun*>& runs, const std::vector<std::string>& columns) {
  const std::string suffix = "_ref";
  auto isRef = [&](const std::string& c) {
    return c.size() > suffix.size() && c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  std::vector<std::string> quantities, refs;
  for (const auto& c : columns) (isRef(c) ? refs : quantities).push_back(c);
  auto quantityOf = [&](const std::string& c) -> int {
    if (!isRef(c)) return static_cast<int>(std::find(quantities.begin(), quantities.end(), c) - quantities.begin());
    const auto named = std::find(quantities.begin(), quantities.end(), c.substr(0, c.size() - suffix.size()));
    if (named != quantities.end()) return static_cast<int>(named - quantities.begin());
    const int k = static_cast<int>(std::find(refs.begin(), refs.end(), c) - refs.begin());
    return k < static_cast<int>(quantities.size()) ? k : static_cast<int>(quantities.size()) + k;
  };
  static const int quantity_dashes[] = {1, 4, 5, 3};
  std::vector<Curve> curves;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (const auto& c : columns) {
      std::string channel, column;
      if (sensorColumn(c, channel, column)) {
        for (const auto& sensor : runs[i]->series.sensors)
          if (sensor.channel.channel == channel && sensor.table.hasData(column) && runs[i]->sensor_files.count(channel))
            curves.push_back(
                {runs[i]->sensor_files.at(channel), sensor.table.find(column) + 1,
                 (runs.size() == 1 ? "" : runs[i]->label + ": ") + "measured " + column + " (" + channel + ")",
                 static_cast<int>(runs.size() == 1 ? quantities.size() + 1 : i + 1), 1, true});
        continue;
      }
      if (!runs[i]->series.ticks.hasData(c)) continue;
      // One run: a colour per quantity. Several: a colour per run in every figure, and a dash
      // per quantity; a reference dashed.
      const bool one_run = runs.size() == 1;
      const int color = one_run ? quantityOf(c) + 1 : static_cast<int>(i) + 1;
      const int dash = isRef(c) ? 2 : (one_run ? 1 : quantity_dashes[quantityOf(c) % 4]);
      curves.push_back(
          {runs[i]->data_file, columnOf(runs[i]->series, c), one_run ? c : runs[i]->label + ": " + c, color, dash});
    }
  return curves;
}

/// The unit of a RUN_META name such as "u_t[N]" ("N"; "-" where it has none).
std::string unitOf(const std::string& named) {
  const std::string name = withoutUnit(named);
  return named.size() > name.size() ? named.substr(name.size() + 1, named.size() - name.size() - 2) : "-";
}

void inputFigures(const std::vector<const ReportRun*>& runs, GnuplotScript& gp, std::vector<Figure>& figs,
                  const std::vector<VerticalMark>& marks) {
  const run_meta_t& meta = runs[0]->series.meta;
  for (const auto& named : meta.input_names) {
    const std::string name = withoutUnit(named), unit = unitOf(named);
    std::vector<Curve> curves;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::string saturated;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const RunSeries& s = runs[i]->series;
      if (s.ticks.find(name) < 0) continue;
      for (double v : s.ticks.column(name).values)
        if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      const int c = static_cast<int>(i) + 1;
      curves.push_back({runs[i]->data_file, columnOf(s, name), runs[i]->label + ": " + name, c});
      const double sat = runs[i]->metrics["saturation_s"].value(name, 0.0);
      if (sat > 0)
        curves.push_back({runs[i]->data_file, columnOf(s, name), runs[i]->label + ": saturated", c, 1, true,
                          columnOf(s, name + "_saturated")});
      saturated += (saturated.empty() ? "" : ", ") + runs[i]->label + " " + number(sat, 3) + " s";
    }
    if (curves.empty()) continue;
    // A limit far off the data's range would flatten the curves: named in the title instead.
    std::vector<double> lines;
    std::string off_scale;
    const double span = std::max(hi - lo, 1e-9);
    for (const auto& L : runs[0]->series.tabulator->inputLimits()) {
      if (L.input != name) continue;
      for (double v : {L.lo, L.hi}) {
        if (v >= lo - 1.5 * span && v <= hi + 1.5 * span)
          lines.push_back(v);
        else
          off_scale += (off_scale.empty() ? "" : ", ") + number(v, 4);
      }
    }
    const std::string title = "input " + name + " as applied (dots: the limits cut the command)";
    std::string note = "Time saturated: " + saturated;
    if (!off_scale.empty()) note += "; limits " + off_scale + " " + unit + " (off the scale)";
    figs.push_back({"inputs", gp.timePlot(title, name + " [" + unit + "]", curves, {}, lines, marks), title, note});
  }
}

void energyFigure(const std::vector<const ReportRun*>& runs, GnuplotScript& gp, std::vector<Figure>& figs,
                  const std::vector<VerticalMark>& marks) {
  const std::vector<std::string> cols = {"energy", "kinetic_energy", "gravity_energy", "elastic_energy"};
  const std::string title = "mechanical energy (total, kinetic, gravity, elastic)";
  figs.push_back({"energy", gp.timePlot(title, "energy [J]", panelCurves(runs, cols), {}, {}, marks), title});
}

/// The stroboscopic sketch of one run (like the PVTOL paper's Fig. 9): the vehicle drawn at
/// kSnapshots instants, over the path of its end point, and a free body's (a thrown object's)
/// path where the package draws one.
void sketchFigure(const ReportRun& run, const std::string& out_dir, int index, GnuplotScript& gp,
                  std::vector<Figure>& figs) {
  const RunSeries& s = run.series;
  const std::size_t rows = s.ticks.rows();
  if (rows == 0) return;
  const auto& t = s.ticks.column("t").values;
  const std::string seg_file = "data/sketch" + std::to_string(index) + ".tsv";
  const std::string path_file = "data/path" + std::to_string(index) + ".tsv";
  const std::string object_file = "data/object" + std::to_string(index) + ".tsv";
  std::ofstream seg(out_dir + "/" + seg_file), path(out_dir + "/" + path_file), object(out_dir + "/" + object_file);
  seg << "# x0 y0 dx dy t[s]\n";
  path << "# x y\n";
  object << "# x y\n";
  bool any = false, any_object = false;
  for (int k = 0; k < kSnapshots; ++k) {
    const std::size_t r = (rows - 1) * k / (kSnapshots - 1);
    for (const auto& g : s.tabulator->sketch(s.vehicleRow(r).data())) {
      seg << g.x0 << "\t" << g.y0 << "\t" << g.x1 - g.x0 << "\t" << g.y1 - g.y0 << "\t" << t[r] << "\n";
      any = true;
    }
  }
  for (int k = 0; k < kPathPoints; ++k) {
    const std::size_t r = (rows - 1) * k / (kPathPoints - 1);
    const auto segs = s.tabulator->sketch(s.vehicleRow(r).data());
    if (segs.empty()) continue;
    const auto part = [&](int p) {
      return std::find_if(segs.begin(), segs.end(), [p](const auto& g) { return g.part == p; });
    };
    if (const auto arm = part(1); arm != segs.end())
      path << arm->x1 << "\t" << arm->y1 << "\n";
    else
      path << segs[0].x0 << "\t" << segs[0].y0 << "\n";
    if (const auto free = part(3); free != segs.end()) {
      object << 0.5 * (free->x0 + free->x1) << "\t" << 0.5 * (free->y0 + free->y1) << "\n";
      any_object = true;
    }
  }
  closeOrThrow(seg, out_dir + "/" + seg_file);
  closeOrThrow(path, out_dir + "/" + path_file);
  closeOrThrow(object, out_dir + "/" + object_file);
  if (!any) return;
  const auto plane = s.tabulator->sketchPlane();
  const std::string title = "stroboscopic sketch, " + run.label + ": " + std::to_string(kSnapshots) +
                            " snapshots over " + number(t.back(), 3) + " s, coloured by time";
  figs.push_back(
      {"sketch",
       gp.sketch(title, seg_file, path_file, plane.x_label, plane.y_label, plane.flip_y, any_object ? object_file : ""),
       title,
       std::string("The vehicle at each snapshot as its package draws it, over the path of its end point "
                   "(grey)") +
           (any_object ? "; the thrown object (crosses) and its flight (dashed)." : ".")});
}

/// Min-max bands across a group of runs (a sweep's points, or runs of one scenario with other
/// seeds), with their mean, for the output and error panels and, with `inputs`, each input
/// with its limits (the PVTOL paper's Fig. 5); `name` and `what` say which runs ("7 points",
/// "grid point 2 (ke=8), 8 seeds"); the figures go to section `key`.
void bandFigures(const std::string& name, const std::vector<const ReportRun*>& points, const std::string& what,
                 const std::string& key, bool inputs, const std::string& out_dir, GnuplotScript& gp,
                 std::vector<Figure>& figs) {
  if (points.empty()) return;
  std::size_t rows = points[0]->series.ticks.rows();
  for (const auto* p : points) rows = std::min(rows, p->series.ticks.rows());
  const std::size_t stride = std::max<std::size_t>(1, rows / kPlotRows);
  std::vector<LogTabulator::Panel> panels = points[0]->series.tabulator->panels();
  std::map<std::string, std::vector<double>> limits;
  if (inputs)
    for (const auto& L : points[0]->series.tabulator->inputLimits()) {
      std::string unit;  // from RUN_META's names, "u_t[N]"
      for (const auto& named : points[0]->series.meta.input_names)
        if (withoutUnit(named) == L.input) unit = unitOf(named);
      panels.push_back({"inputs", "input " + L.input, unit, {L.input}});
      limits[L.input] = {L.lo, L.hi};
    }
  for (const auto& panel : panels) {
    if (panel.key != "outputs" && panel.key != "errors" && panel.key != "inputs") continue;
    std::vector<std::string> cols;
    for (const auto& c : panel.columns)
      if (points[0]->series.ticks.hasData(c)) cols.push_back(c);
    if (cols.empty()) continue;
    const std::string file = "data/" + key + "_" + std::to_string(figs.size()) + ".tsv";
    std::ofstream out(out_dir + "/" + file);
    out << "# t[s]";
    for (const auto& c : cols) out << " " << c << ":min " << c << ":max " << c << ":mean";
    out << "\n";
    const auto& t = points[0]->series.ticks.column("t").values;
    for (std::size_t r = 0; r < rows; r += stride) {
      out << t[r];
      for (const auto& c : cols) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
        int n = 0;
        for (const auto* p : points) {
          const double v = p->series.ticks.column(c).values[r];
          if (std::isnan(v)) continue;
          lo = std::min(lo, v), hi = std::max(hi, v), sum += v, ++n;
        }
        if (n == 0)
          out << "\tNaN\tNaN\tNaN";
        else
          out << "\t" << lo << "\t" << hi << "\t" << sum / n;
      }
      out << "\n";
    }
    closeOrThrow(out, out_dir + "/" + file);
    std::vector<Band> bands;
    std::vector<Curve> curves;
    const Display d = displayOf(panel);
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const int base = 2 + 3 * static_cast<int>(k), color = static_cast<int>(k) + 1;
      bands.push_back({file, base, base + 1, cols[k] + " min-max", color, d.scale});
      curves.push_back({file, base + 2, cols[k] + " mean", color});
      curves.back().scale = d.scale;
    }
    const std::string title = name + ", " + what + ", min-max band and mean: " + panel.title;
    const auto lim = limits.find(panel.columns[0]);
    figs.push_back({key,
                    gp.timePlot(title, quantityAxis(panel.columns, d.unit), curves, bands,
                                panel.key == "inputs" && lim != limits.end() ? lim->second : std::vector<double>{}),
                    title});
  }
}

/// The bands of a sweep: over all its kept points, and for a Monte-Carlo over a few grid points,
/// over each grid point's seeds as well (the envelope of each setting, like the PVTOL paper's Fig. 5).
/// A number a whole cell spells, or nullopt ("[0, 0]", "", "stable" are none).
std::optional<double> cellNumber(const std::string& cell) {
  try {
    std::size_t used = 0;
    const double v = std::stod(cell, &used);
    if (used == cell.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// Each headline metric of a sweep against each key it varied (with two or more numbers): the
/// mean over the seeds with their standard deviation (aggregate.csv), or each point's value
/// (sweep.csv, no seeds); one series per setting of the other keys.
void metricFigures(const ReportSweep& sw, int index, const std::string& out_dir, GnuplotScript& gp,
                   std::vector<Figure>& figs) {
  const bool seeds = !sw.aggregate.empty();
  const auto& table = seeds ? sw.aggregate : sw.csv;
  if (table.size() < 3) return;
  const auto& header = table[0];
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  // The keys sit between the point's numbering and the counts (aggregate.csv) or the status.
  const std::size_t first_key = 1, end_keys = seeds ? at("runs") : at("status");
  if (end_keys >= header.size()) return;
  // The headline metrics: named with a unit, not the saturation times.
  std::vector<std::pair<std::string, std::size_t>> metrics;  // name, column of its value (or mean)
  for (std::size_t c = end_keys + 1; c < header.size(); ++c) {
    std::string name = header[c];
    if (seeds) {
      if (name.size() < 5 || name.compare(name.size() - 5, 5, ":mean") != 0) continue;
      name = name.substr(0, name.size() - 5);
    }
    if (name.find('[') != std::string::npos && name.rfind("saturated_", 0) != 0) metrics.emplace_back(name, c);
  }
  for (std::size_t k = first_key; k < end_keys; ++k) {
    std::set<double> distinct;
    bool numeric = true;
    for (std::size_t r = 1; r < table.size() && numeric; ++r) {
      const auto v = cellNumber(table[r][k]);
      numeric = v.has_value();
      if (v) distinct.insert(*v);
    }
    if (!numeric || distinct.size() < 2) continue;
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      // Series: the settings of the other keys.
      std::map<std::string, std::vector<std::array<double, 3>>> series;
      for (std::size_t r = 1; r < table.size(); ++r) {
        std::string others;
        for (std::size_t o = first_key; o < end_keys; ++o)
          if (o != k) others += (others.empty() ? "" : ", ") + header[o] + "=" + table[r][o];
        const auto y = cellNumber(table[r][metrics[m].second]);
        const auto sd = seeds ? cellNumber(table[r][metrics[m].second + 1]) : std::optional<double>(0.0);
        series[others].push_back({*cellNumber(table[r][k]), y.value_or(NAN), sd.value_or(0.0)});
      }
      // A rate or a stiffness varied over decades is read on a log axis, and so is a metric that
      // spans them (one lost run among millimetres would flatten the others to a line).
      double x_lo = INFINITY, x_hi = 0.0, y_lo = INFINITY, y_hi = 0.0;
      for (const auto& [others, points] : series)
        for (const auto& p : points) {
          x_lo = std::min(x_lo, p[0]);
          x_hi = std::max(x_hi, p[0]);
          if (std::isfinite(p[1])) {
            y_lo = std::min(y_lo, p[1]);
            y_hi = std::max(y_hi, p[1]);
          }
        }
      const bool log_x = x_lo > 0.0 && x_hi >= 10.0 * x_lo;
      const bool log_y = y_lo > 0.0 && y_hi >= 100.0 * y_lo;
      std::vector<XySeries> drawn;
      int colour = 1;
      for (auto& [others, points] : series) {
        std::sort(points.begin(), points.end());
        const std::string file = "data/sweep" + std::to_string(index) + "_metric" + std::to_string(m) + "_key" +
                                 std::to_string(k) + "_" + std::to_string(colour) + ".tsv";
        std::ofstream out(out_dir + "/" + file);
        out << "# " << header[k] << "\t" << metrics[m].first << " mean\tstd\n";
        for (const auto& p : points) out << p[0] << "\t" << p[1] << "\t" << p[2] << "\n";
        closeOrThrow(out, out_dir + "/" + file);
        drawn.push_back({file, 2, others.empty() ? metrics[m].first : others, colour++});
      }
      const std::string title = baseName(sw.dir) + ": " + metrics[m].first + " against " + header[k] +
                                (seeds ? " (mean +- std over the seeds)" : "");
      std::string y_label = metrics[m].first;  // "rms_p_m[m]" -> "rms_p_m [m]"
      if (const auto bracket = y_label.find('['); bracket != std::string::npos) y_label.insert(bracket, " ");
      figs.push_back(
          {"sweep" + std::to_string(index), gp.metricPlot(title, header[k], y_label, drawn, log_x, log_y), title});
    }
  }
}

/// A sweep's figures; returns how many.
int sweepFigures(const ReportSweep& sw, int index, const std::string& out_dir, GnuplotScript& gp,
                 std::vector<Figure>& figs) {
  const std::size_t before = figs.size();
  metricFigures(sw, index, out_dir, gp, figs);
  std::vector<const ReportRun*> all;
  std::map<int, std::vector<const ReportRun*>> by_grid_point;
  for (const auto& p : sw.points) {
    all.push_back(&p);
    const auto g = sw.grid_point_of.find(p.label);
    if (g != sw.grid_point_of.end()) by_grid_point[g->second.first].push_back(&p);
  }
  const std::string key = "sweep" + std::to_string(index);
  bandFigures(baseName(sw.dir), all, std::to_string(all.size()) + " points", key, false, out_dir, gp, figs);
  constexpr std::size_t kMostGridPoints = 6;  // beyond that, the table says it better than figures
  if (by_grid_point.size() < 2 || by_grid_point.size() > kMostGridPoints) return static_cast<int>(figs.size() - before);
  for (const auto& [g, points] : by_grid_point)
    if (points.size() > 1)
      bandFigures(baseName(sw.dir), points,
                  "grid point " + std::to_string(g) + " (" + sw.grid_point_of.at(points[0]->label).second + "), " +
                      std::to_string(points.size()) + " seeds",
                  key, false, out_dir, gp, figs);
  return static_cast<int>(figs.size() - before);
}

/// Runs of one scenario that differ only in their seed: the same resolved scenario (RUN_META's)
/// but for its `seed` line.
struct SeedGroup {
  std::string scenario;  ///< its name
  std::vector<const ReportRun*> runs;
};

std::vector<SeedGroup> seedGroups(const std::vector<ReportRun>& runs) {
  std::vector<std::pair<std::string, SeedGroup>> groups;  // by the scenario's text, in order
  for (const auto& r : runs) {
    std::istringstream in(r.series.meta.scenario_yaml);
    std::string line, text, name;
    while (std::getline(in, line)) {
      if (line.rfind("name:", 0) == 0) name = line.substr(line.find_first_not_of(' ', 5));
      if (line.rfind("seed:", 0) != 0) text += line + "\n";
    }
    if (text.empty()) continue;
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == text; });
    if (g == groups.end()) g = groups.insert(groups.end(), {text, SeedGroup{name, {}}});
    g->second.runs.push_back(&r);
  }
  std::vector<SeedGroup> out;
  for (auto& [text, g] : groups)
    if (g.runs.size() > 1) out.push_back(std::move(g));
  return out;
}

void writeHtml(std::ostream& o, const std::string& title, const std::vector<ReportRun>& runs,
               const std::vector<ReportSweep>& sweeps, const std::vector<SeedGroup>& seed_groups,
               const std::vector<Figure>& figs, const std::string& vector) {
  // A figure, and its vector file under it when there is one.
  const auto image = [&](const Figure& f) {
    o << "<img src=\"" << html(f.png) << "\" alt=\"" << html(f.caption) << "\">\n";
    if (!vector.empty())
      o << "<p class=cap><a href=\"" << html(GnuplotScript::vectorFile(f.png, vector)) << "\">" << html(vector)
        << "</a></p>\n";
  };
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << html(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:1.5em;max-width:1200px;color:#222}"
       "table{border-collapse:collapse;margin:0.5em 0 1em;font-size:0.85em}"
       "th,td{border:1px solid #bbb;padding:2px 6px;text-align:right}th{background:#eee}"
       "td.l,th.l{text-align:left}.warn{color:#b00;font-weight:bold}.ok{color:#070}"
       "img{display:block;margin:0.4em 0 0;max-width:100%}.cap{margin:0 0 "
       "1em;font-size:0.8em;color:#555}.broken{color:#b00}h2{border-bottom:1px solid #ccc}</style>\n"
    // After load, mark every image that did not decode (the report's test reads these marks).
    << "<script>window.addEventListener('load',function(){var n=0,im=document.images;"
       "for(var i=0;i<im.length;++i)if(!im[i].complete||im[i].naturalWidth===0){++n;"
       "im[i].insertAdjacentHTML('afterend','<p class=\"broken\">image missing: '+im[i].getAttribute('src')+'</p>');}"
       "document.body.setAttribute('data-images',im.length);document.body.setAttribute('data-broken-images',n);});"
       "</script>\n</head><body>\n<h1>"
    << html(title) << "</h1>\n";
  // The runs.
  o << "<h2>Runs</h2>\n<table><tr><th class=l>run</th><th class=l>directory</th><th class=l>vehicle</th>"
       "<th class=l>case</th><th>seed [-]</th><th>duration [s]</th><th class=l>status</th><th class=l>revision</th>"
       "<th class=l>command</th></tr>\n";
  for (const auto& r : runs) {
    const run_meta_t& m = r.series.meta;
    o << "<tr><td class=l>" << html(r.label) << "</td><td class=l>" << html(r.dir) << "</td><td class=l>"
      << html(m.vehicle) << "</td><td class=l>" << html(m.case_name) << "</td><td>" << m.seed << "</td><td>"
      << number(r.series.ticks.column("t").values.back(), 6) << "</td><td class=l>"
      << (r.series.complete() ? "<span class=ok>complete</span>"
                              : "<span class=warn>" + html(r.series.incompleteness()) + "</span>")
      << "</td><td class=l>" << html(m.revision) << (m.revision_dirty ? " (dirty)" : "") << "</td><td class=l>"
      << html(m.command_line) << "</td></tr>\n";
  }
  o << "</table>\n";
  // Metrics side by side.
  if (!runs.empty()) {
    std::vector<nlohmann::json> metrics;
    std::map<std::string, std::string> units;
    for (const auto& r : runs) metrics.push_back(r.metrics);
    for (const auto& n : runs[0].series.meta.input_names) {
      const std::string name = withoutUnit(n);
      units[name] = n.size() > name.size() ? n.substr(name.size() + 1, n.size() - name.size() - 2) : "-";
    }
    o << "<h2>Metrics</h2>\n<p>From <code>aerocosim analyze</code>; differences and ratios against the first run, "
         "<b>"
      << html(runs[0].label) << "</b>. Each row's unit is in its name.</p>\n<table><tr><th class=l>metric [unit]</th>";
    for (const auto& r : runs) o << "<th>" << html(r.label) << "</th>";  // each row's unit is in its name
    for (std::size_t i = 1; i < runs.size(); ++i)
      o << "<th>" << html(runs[i].label) << " &minus; " << html(runs[0].label) << "</th><th>" << html(runs[i].label)
        << " / " << html(runs[0].label) << " [-]</th>";
    o << "</tr>\n";
    for (const auto& row : sideBySide(metrics, units)) {
      o << "<tr><td class=l>" << html(row.name) << " [" << html(row.unit) << "]</td>";
      for (double v : row.values) o << "<td>" << number(v) << "</td>";
      for (std::size_t i = 1; i < row.values.size(); ++i) {
        const double a = row.values[0], b = row.values[i];
        o << "<td>" << number(b - a) << "</td><td>" << (a != 0 ? number(b / a) : "&ndash;") << "</td>";
      }
      o << "</tr>\n";
    }
    o << "</table>\n";
  }
  // Aliasing.
  o << "<h2>Aliasing</h2>\n";
  bool any_mode = false;
  // The runs, and each sweep's points (a stiffness sweep moves the mode).
  std::vector<const ReportRun*> checked;
  for (const auto& r : runs) checked.push_back(&r);
  for (const auto& sw : sweeps)
    for (const auto& p : sw.points) checked.push_back(&p);
  for (const ReportRun* run : checked) {
    const ReportRun& r = *run;
    const auto rows = aliasingCheck(r.series);
    if (rows.empty()) continue;
    if (!any_mode)
      o << "<p>Each vibration mode of the vehicle near hover (how it is obtained: below) against the Nyquist "
           "frequency of each sampler and the controller's delay. A mode above a sampler's Nyquist frequency "
           "appears in its samples at the folded frequency.</p>\n<table><tr><th class=l>run</th><th class=l>mode</th>"
           "<th>mode [Hz]</th><th class=l>sampler</th><th>rate [Hz]</th><th>Nyquist [Hz]</th><th>appears at [Hz]</th>"
           "<th>delay [s]</th><th>delay phase lag at the mode [deg]</th><th class=l>verdict</th></tr>\n";
    any_mode = true;
    for (const auto& a : rows)
      o << "<tr><td class=l>" << html(r.label) << "</td><td class=l>" << html(a.mode) << "</td><td>"
        << number(a.mode_hz) << "</td><td class=l>" << html(a.sampler) << "</td><td>" << number(a.rate_hz)
        << "</td><td>" << number(a.nyquist_hz) << "</td><td>" << number(a.alias_hz) << "</td><td>" << number(a.delay_s)
        << "</td><td>" << number(a.phase_lag_deg, 3) << "</td><td class=l>"
        << (a.verdict == "resolved" ? "<span class=ok>" : "<span class=warn>") << html(a.verdict)
        << "</span></td></tr>\n";
  }
  if (any_mode) {
    o << "</table>\n<ul>";
    for (const ReportRun* r : checked)
      for (const auto& m : r->series.tabulator->modes())
        o << "<li>" << html(r->label) << ", " << html(m.name) << ": " << html(m.how) << "</li>";
    o << "</ul>\n";
  } else {
    o << "<p>No run's vehicle has a vibration mode to check (no elastic joint).</p>\n";
  }
  // The figures, by section: the generic ones the tools name, and between them each vehicle's
  // own (a panel key that is none of these is the section's heading), in order of appearance.
  const std::vector<std::pair<std::string, std::string>> before = {{"outputs", "Flat outputs and references"},
                                                                   {"errors", "Tracking errors"},
                                                                   {"inputs", "Inputs, limits and saturation"},
                                                                   {"rates", "Angular velocities"}};
  const std::vector<std::pair<std::string, std::string>> after = {{"energy", "Energy"},
                                                                  {"sketch", "Stroboscopic sketches"}};
  std::set<std::string> shown;
  auto section = [&](const std::string& key, const std::string& heading) {
    bool head = false;
    for (const auto& f : figs) {
      if (f.section != key) continue;
      if (!head && !heading.empty()) o << "<h2>" << html(heading) << "</h2>\n";
      head = true;
      image(f);
      if (!f.note.empty()) o << "<p class=cap>" << html(f.note) << "</p>\n";
    }
    shown.insert(key);
  };
  for (const auto& [key, heading] : before) section(key, heading);
  for (const auto& [key, heading] : after) shown.insert(key);
  for (const auto& f : figs)
    if (!shown.count(f.section) && f.section.rfind("sweep", 0) != 0 && f.section.rfind("seeds", 0) != 0)
      section(f.section, f.section);
  for (const auto& [key, heading] : after) {
    shown.erase(key);
    section(key, heading);
  }
  // Events.
  o << "<h2>Events</h2>\n";
  std::size_t events = 0;
  for (const auto& r : runs) events += r.series.events.size();
  if (events == 0) {
    o << "<p>No events in these runs.</p>\n";
  } else {
    o << "<p>From the EVENT_* channels; the first " << kMarkedEvents
      << " of each run are marked on the time figures.</p>\n<table><tr><th class=l>run</th><th>t [s]</th>"
         "<th class=l>source</th><th class=l>kind</th><th class=l>detail</th><th>value [-]</th></tr>\n";
    for (const auto& r : runs)
      for (const auto& e : r.series.events)
        o << "<tr><td class=l>" << html(r.label) << "</td><td>" << number(e.t_s, 6) << "</td><td class=l>"
          << html(e.source) << "</td><td class=l>" << html(e.kind) << "</td><td class=l>" << html(e.detail)
          << "</td><td>" << number(e.value) << "</td></tr>\n";
    o << "</table>\n";
  }
  // Envelopes over the seeds of one scenario.
  for (std::size_t g = 0; g < seed_groups.size(); ++g) {
    std::string labels;
    for (const ReportRun* r : seed_groups[g].runs) labels += (labels.empty() ? "" : ", ") + r->label;
    o << "<h2>Envelopes over seeds: " << html(seed_groups[g].scenario) << "</h2>\n<p>" << seed_groups[g].runs.size()
      << " runs of one scenario that differ only in their seed (" << html(labels)
      << "): the band spans their minimum to maximum at each instant, the line is their mean; the inputs with "
         "their limits (dashed).</p>\n";
    section("seeds" + std::to_string(g), "");
  }
  // Sweeps.
  for (std::size_t g = 0; g < sweeps.size(); ++g) {
    const ReportSweep& sw = sweeps[g];
    o << "<h2>Sweep " << html(sw.dir) << "</h2>\n";
    if (sw.points.empty())
      o << "<p class=warn>No point kept its log (run the sweep with --keep-logs for envelopes); its table:</p>\n";
    else
      o << "<p>Envelopes over the " << sw.points.size() << " points whose log was kept: the band spans the "
        << "points' minimum to maximum at each instant, the line is their mean.</p>\n";
    const std::string key = "sweep" + std::to_string(g);
    for (const auto& f : figs)
      if (f.section == key) image(f);
    auto table = [&](const std::vector<std::vector<std::string>>& cells) {
      o << "<table>";
      for (std::size_t r = 0; r < cells.size(); ++r) {
        o << "<tr>";
        for (const auto& c : cells[r]) o << (r == 0 ? "<th>" : "<td>") << html(c) << (r == 0 ? "</th>" : "</td>");
        o << "</tr>\n";
      }
      o << "</table>\n";
    };
    table(sw.csv);
    if (!sw.aggregate.empty()) {
      o << "<p>Per grid point, over its seeds (aggregate.csv): runs by status, and each metric's mean, sample "
        << "standard deviation, minimum and maximum over the completed runs.</p>\n";
      table(sw.aggregate);
    }
  }
  o << "<p style=\"color:#777;font-size:0.8em\">Written by <code>aerocosim report</code>; the figures are redrawn "
       "with <code>gnuplot plots/plots.gp</code> from this directory (data in <code>data/</code>).</p>\n"
       "</body></html>\n";
}

ReportRun loadRun(const std::string& dir, const std::string& label) {
  ReportRun r{dir, label, loadRunSeries(dir), analyzeRun(dir).json, "", {}};
  return r;
}

}  // namespace

int reportCommand(const ReportOptions& o) {
  // What each input is: a run (log.lcm) or a sweep (sweep.csv).
  std::vector<std::string> run_dirs, sweep_dirs;
  for (const auto& in : o.inputs) {
    if (fs::exists(in + "/sweep.csv"))
      sweep_dirs.push_back(in);
    else if (fs::exists(in + "/log.lcm"))
      run_dirs.push_back(in);
    else {
      std::cerr << "aerocosim report: " << in << " is neither a run directory (no log.lcm) nor a sweep directory "
                << "(no sweep.csv)" << std::endl;
      return 2;
    }
  }
  if (fs::exists(o.out_dir) && !(fs::is_directory(o.out_dir) && fs::is_empty(o.out_dir))) {
    std::cerr << "aerocosim report: " << o.out_dir << " exists and is not empty; choose another --out (nothing was "
              << "overwritten)" << std::endl;
    return 2;
  }
  if (findOnPath("gnuplot").empty()) {
    std::cerr << "aerocosim report: gnuplot is not installed (apt-get install gnuplot-nox; scripts/setup.sh installs "
              << "it)" << std::endl;
    return 1;
  }
  std::vector<ReportRun> runs;
  std::vector<ReportSweep> sweeps;
  try {
    std::map<std::string, int> names;
    for (const auto& d : run_dirs) names[baseName(d)]++;
    for (const auto& d : run_dirs) {
      // A run is called by its directory's name (by its path when two share a name) and its case.
      const std::string name = names[baseName(d)] > 1 ? d : baseName(d);
      runs.push_back(loadRun(d, name));
      const std::string variant = runs.back().series.meta.case_name;
      if (name != variant) runs.back().label = name + " (" + variant + ")";
    }
    for (const auto& d : sweep_dirs) {
      ReportSweep sw{d, {}, readCsv(d + "/sweep.csv"), {}, {}};
      if (fs::exists(d + "/aggregate.csv")) sw.aggregate = readCsv(d + "/aggregate.csv");
      std::ifstream sweep_json(d + "/sweep.json");
      const nlohmann::json rows = nlohmann::json::parse(sweep_json, nullptr, false);
      if (rows.is_array())
        for (const auto& row : rows) {
          if (!row.contains("seed") || !row.contains("point") || !row.contains("grid_point")) continue;
          std::string values;
          for (auto it = row["values"].begin(); it != row["values"].end(); ++it)
            values += (values.empty() ? "" : ", ") + it.key() + "=" + it.value().get<std::string>();
          sw.grid_point_of[row["point"].get<std::string>()] = {row["grid_point"].get<int>(), values};
        }
      std::vector<std::string> points;
      for (const auto& e : fs::directory_iterator(d))
        if (fs::exists(e.path() / "run" / "log.lcm")) points.push_back(e.path().string() + "/run");
      std::sort(points.begin(), points.end());
      for (const auto& p : points) {
        ReportRun r{p, baseName(fs::path(p).parent_path().string()), loadRunSeries(p), nlohmann::json::object(), "",
                    {}};
        sw.points.push_back(std::move(r));
      }
      sweeps.push_back(std::move(sw));
    }
  } catch (const std::exception& e) {
    std::cerr << "aerocosim report: " << e.what() << std::endl;
    return 1;
  }
  std::string vehicle;
  std::vector<const ReportRun*> all;
  for (const auto& r : runs) all.push_back(&r);
  for (const auto& sw : sweeps)
    for (const auto& p : sw.points) all.push_back(&p);
  for (const auto* r : all) {
    if (vehicle.empty()) vehicle = r->series.meta.vehicle;
    if (r->series.meta.vehicle != vehicle) {
      std::cerr << "aerocosim report: " << all[0]->dir << " is a " << vehicle << " run, " << r->dir << " a "
                << r->series.meta.vehicle << " run; report runs of one vehicle together" << std::endl;
      return 2;
    }
  }
  std::string title = o.title;
  if (title.empty()) {
    for (const auto& r : runs) title += (title.empty() ? "" : " vs ") + r.label;
    for (const auto& s : sweeps) title += (title.empty() ? "sweep " : " and sweep ") + baseName(s.dir);
    title = "aerocosim report: " + title;
  }
  try {
    fs::create_directories(o.out_dir + "/data");
    fs::create_directories(o.out_dir + "/plots");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      runs[i].data_file = "data/run" + std::to_string(i) + ".tsv";
      writeData(runs[i].series.ticks, o.out_dir + "/" + runs[i].data_file);
      for (const auto& sensor : runs[i].series.sensors) {
        const std::string file = "data/run" + std::to_string(i) + "_" + sensor.channel.channel + ".tsv";
        writeData(sensor.table, o.out_dir + "/" + file);
        runs[i].sensor_files[sensor.channel.channel] = file;
      }
    }
    GnuplotScript gp(o.out_dir);
    std::vector<Figure> figs;
    std::vector<const ReportRun*> shown;
    for (const auto& r : runs) shown.push_back(&r);
    if (!shown.empty()) {
      const auto marks = eventMarks(shown);
      for (const auto& p : panelsOf(shown)) {
        const Display d = displayOf(p);
        const auto curves = scaledBy(panelCurves(shown, p.columns), d.scale);
        if (curves.empty()) continue;
        figs.push_back({p.key, gp.timePlot(p.title, quantityAxis(p.columns, d.unit), curves, {}, {}, marks), p.title});
      }
      inputFigures(shown, gp, figs, marks);
      energyFigure(shown, gp, figs, marks);
      for (std::size_t i = 0; i < runs.size() && i < 4; ++i)
        sketchFigure(runs[i], o.out_dir, static_cast<int>(i), gp, figs);
    }
    const std::vector<SeedGroup> seed_groups = seedGroups(runs);
    for (std::size_t g = 0; g < seed_groups.size(); ++g)
      bandFigures(seed_groups[g].scenario, seed_groups[g].runs, std::to_string(seed_groups[g].runs.size()) + " seeds",
                  "seeds" + std::to_string(g), true, o.out_dir, gp, figs);
    for (std::size_t g = 0; g < sweeps.size(); ++g)
      sweeps[g].figures = sweepFigures(sweeps[g], static_cast<int>(g), o.out_dir, gp, figs);
    gp.render(o.vector);
    OutputFile page(o.out_dir + "/index.html");
    writeHtml(page.stream(), title, runs, sweeps, seed_groups, figs, o.vector);
    page.commit();
    std::cout << "aerocosim report: " << o.out_dir << "/index.html (" << figs.size() << " figures)" << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "aerocosim report: " << e.what() << std::endl;
    return 1;
  }
  int code = 0;
  for (const auto* r : all)
    if (!r->series.complete()) {
      std::cerr << "aerocosim report: " << r->series.incompleteness() << "; the report shows what was logged"
                << std::endl;
      code = 1;
    }
  // A sweep with nothing to plot (no key varied over numbers, no log kept) gives tables only:
  // what was asked is not there. Without logs but with its metrics plotted, it says what is missing.
  for (const auto& sw : sweeps)
    if (sw.points.empty() && sw.figures == 0) {
      std::cerr << "aerocosim report: " << sw.dir
                << ": nothing to plot (no key varied over numbers, and no point kept its log), so the page has its "
                   "tables only; run the sweep with --keep-logs for the envelopes"
                << std::endl;
      code = 1;
    } else if (sw.points.empty()) {
      std::cerr << "aerocosim report: " << sw.dir
                << ": its metrics are plotted; no point kept its log, so there is no envelope (--keep-logs)"
                << std::endl;
    }
  return code;
}

}  // namespace aerocosim
