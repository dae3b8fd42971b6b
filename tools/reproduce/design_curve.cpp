#include "tools/reproduce/design_curve.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "cosim/metrics_json.h"
#include "cosim/number_text.h"
#include "cosim/output_file.h"
#include "tools/report/html_text.h"
#include "tools/report/report_plots.h"

namespace aerocosim {

namespace {

namespace fs = std::filesystem;

/// Whether one result counts for its point, and why not: no result, a lost vehicle, the
/// series' `ok` false, or no number at the metric.
bool counts(const CurveSeries& s, const nlohmann::json& m, std::string& why_not) {
  if (!m.is_object()) {
    why_not = "no result";
    return false;
  }
  if (metricAt(m, "/verdict/status") == "lost") {
    const nlohmann::json at = metricAt(m, "/verdict/time_s"), what = metricAt(m, "/verdict/quantity");
    why_not = "vehicle lost" + (what.is_string() ? " (" + what.get<std::string>() + ")" : std::string()) +
              (at.is_number() ? " at " + pageNumber(at.get<double>()) + " s" : std::string());
    return false;
  }
  const bool ok = s.ok.empty() || metricAt(m, s.ok) == true;
  if (ok && metricAt(m, s.metric).is_number()) return true;
  std::string parts;
  for (const std::string& p : s.why_not) {
    const nlohmann::json v = metricAt(m, p);
    if (!v.is_null()) parts += (parts.empty() ? "" : "; ") + p.substr(p.rfind('/') + 1) + ": " + pageValue(v);
  }
  why_not = !parts.empty() ? parts : ok ? "no " + s.metric : s.ok + " is not true";
  return false;
}

std::string axisLabel(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " [" + unit + "]";
}

}  // namespace

std::vector<PaperExperiment> curveExperiments(const PaperFile& f) {
  std::vector<PaperExperiment> out;
  for (const DesignCurve& c : f.curves)
    for (const CurveSeries& s : c.series) {
      const CurveSeries* gate = nullptr;
      for (const CurveSeries& o : c.series)
        if (!s.where.empty() && o.name == s.where) gate = &o;
      for (double x : s.x) {
        if (gate) {
          std::string why;
          if (!counts(*gate, jsonFileOrNull(curvePoint(c, *gate, x).plan), why)) continue;
        }
        out.push_back(curvePoint(c, s, x));
      }
    }
  return out;
}

nlohmann::json evaluateCurves(const PaperFile& f, const ExperimentMetrics& metrics,
                              const std::map<std::string, std::vector<std::string>>& dirs_of) {
  nlohmann::json curves = nlohmann::json::array();
  for (const DesignCurve& c : f.curves) {
    nlohmann::json series = nlohmann::json::array();
    for (const CurveSeries& s : c.series) {
      nlohmann::json points = nlohmann::json::array();
      for (double x : s.x) {
        const std::string name = curvePoint(c, s, x).name;
        const auto m = metrics.find(name);
        nlohmann::json point = {{"x", x}, {"experiment", name}};
        if (m == metrics.end()) {  // not run: its gate's point did not count
          point["counts"] = false;
          point["value"] = nullptr;
          point["why_not"] = "not run: no " + s.where + " point";
          points.push_back(point);
          continue;
        }
        double sum = 0.0;
        int n = 0;
        std::string why_not, first_why_not;
        for (const nlohmann::json& r : m->second)
          if (counts(s, r, why_not)) {
            sum += metricAt(r, s.metric).get<double>() * s.scale;
            ++n;
          } else if (first_why_not.empty()) {
            first_why_not = why_not;
          }
        const int all = static_cast<int>(m->second.size());
        point["counts"] = n > 0 && n == all;
        // The mean of the results that count, also where others do not (shown beside why not).
        point["value"] = n > 0 ? nlohmann::json(sum / n) : nlohmann::json();
        point["results"] = all;
        point["counted"] = n;
        if (n < all)
          point["why_not"] = all > 1
                                 ? std::to_string(all - n) + " of " + std::to_string(all) + " seeds: " + first_why_not
                                 : first_why_not;
        if (const auto d = dirs_of.find(name); d != dirs_of.end()) point["dirs"] = d->second;
        points.push_back(point);
      }
      series.push_back({{"name", s.name}, {"title", s.title}, {"metric", s.metric}, {"points", points}});
    }
    nlohmann::json lines = nlohmann::json::array();
    for (const CurveLine& l : c.lines) {
      double sum = 0.0;
      int n = 0;
      if (const auto m = metrics.find(l.experiment); m != metrics.end())
        for (const nlohmann::json& r : m->second)
          if (metricAt(r, l.metric).is_number()) {
            sum += metricAt(r, l.metric).get<double>() * l.scale;
            ++n;
          }
      lines.push_back({{"title", l.title},
                       {"experiment", l.experiment},
                       {"metric", l.metric},
                       {"value", n > 0 ? nlohmann::json(sum / n) : nlohmann::json()}});
    }
    curves.push_back({{"name", c.name},
                      {"title", c.title},
                      {"note", c.note},
                      {"x", {{"label", c.x_label}, {"unit", c.x_unit}, {"log", c.log_x}}},
                      {"y", {{"label", c.y_label}, {"unit", c.y_unit}, {"log", c.log_y}}},
                      {"series", series},
                      {"lines", lines}});
  }
  return curves;
}

void drawCurves(nlohmann::json& curves, const std::string& out_dir) {
  if (curves.empty()) return;
  const std::string dir = out_dir + "/curves";
  fs::create_directories(dir);
  GnuplotScript plots(dir);
  for (auto& c : curves) {
    // One row per x of any series, a column per series (NaN where it has no value there).
    std::map<double, std::vector<double>> rows;
    const std::size_t n = c["series"].size();
    for (std::size_t i = 0; i < n; ++i)
      for (const auto& p : c["series"][i]["points"]) {
        auto& row = rows.try_emplace(p["x"].get<double>(), n, std::nan("")).first->second;
        if (p["counts"].get<bool>()) row[i] = p["value"].get<double>();
      }
    const std::string tsv = c["name"].get<std::string>() + ".tsv";
    OutputFile data(dir + "/" + tsv);
    data.stream() << "# " << c["x"]["label"].get<std::string>();
    for (const auto& s : c["series"]) data.stream() << "\t" << s["title"].get<std::string>();
    data.stream() << "\n";
    for (const auto& [x, values] : rows) {
      data.stream() << shortestNumber(x);
      for (double v : values) data.stream() << "\t" << (std::isnan(v) ? std::string("NaN") : shortestNumber(v));
      data.stream() << "\n";
    }
    data.commit();
    std::vector<XySeries> series;
    for (std::size_t i = 0; i < n; ++i)
      series.push_back(
          {tsv, static_cast<int>(i) + 2, c["series"][i]["title"].get<std::string>(), static_cast<int>(i) + 1});
    std::vector<LevelLine> levels;
    for (const auto& l : c["lines"])
      if (l["value"].is_number())
        levels.push_back(
            {l["value"].get<double>(), l["title"].get<std::string>(), static_cast<int>(n + levels.size()) + 1});
    const std::string png = plots.xyPlot(
        c["title"].get<std::string>(), axisLabel(c["x"]["label"].get<std::string>(), c["x"]["unit"].get<std::string>()),
        axisLabel(c["y"]["label"].get<std::string>(), c["y"]["unit"].get<std::string>()), c["x"]["log"].get<bool>(),
        c["y"]["log"].get<bool>(), rows.begin()->first, rows.rbegin()->first, series, levels);
    c["figure"] = "curves/" + png;
  }
  plots.render();
}

std::string curvesSection(const nlohmann::json& curves) {
  if (curves.empty()) return "";
  std::ostringstream o;
  o << "<h2>Beyond the paper: design curves</h2>\n";
  for (const auto& c : curves) {
    o << "<h3>" << htmlText(c["title"].get<std::string>()) << "</h3>\n";
    if (!c["note"].get<std::string>().empty()) o << "<p>" << htmlText(c["note"].get<std::string>()) << "</p>\n";
    if (c.contains("figure"))
      o << "<p><img src=\"" << htmlText(c["figure"].get<std::string>()) << "\" alt=\""
        << htmlText(c["title"].get<std::string>()) << "\"></p>\n";
    const std::string y_unit = c["y"]["unit"].get<std::string>();
    o << "<table><tr><th>" << htmlText(axisLabel(c["x"]["label"].get<std::string>(), c["x"]["unit"].get<std::string>()))
      << "</th>";
    for (const auto& s : c["series"])
      o << "<th>" << htmlText(axisLabel(s["title"].get<std::string>(), y_unit)) << "</th>";
    o << "</tr>\n";
    std::map<double, std::vector<const nlohmann::json*>> rows;
    const std::size_t n = c["series"].size();
    for (std::size_t i = 0; i < n; ++i)
      for (const auto& p : c["series"][i]["points"])
        rows.try_emplace(p["x"].get<double>(), n, nullptr).first->second[i] = &p;
    for (const auto& [x, cells] : rows) {
      o << "<tr><td>" << shortestNumber(x) << "</td>";
      for (const nlohmann::json* p : cells) {
        if (!p) {
          o << "<td class=\"na\"></td>";
        } else if ((*p)["counts"].get<bool>()) {
          o << "<td>" << pageNumber((*p)["value"].get<double>()) << "</td>";
        } else {
          o << "<td class=\"no\">" << htmlText((*p).value("why_not", ""));
          if ((*p)["value"].is_number())
            o << "; the other " << (*p)["counted"].get<int>() << ": " << pageNumber((*p)["value"].get<double>());
          o << "</td>";
        }
      }
      o << "</tr>\n";
    }
    o << "</table>\n";
    for (const auto& l : c["lines"])
      o << "<p>" << htmlText(l["title"].get<std::string>()) << ": "
        << (l["value"].is_number() ? pageNumber(l["value"].get<double>()) + " " + htmlText(y_unit)
                                   : std::string("no result"))
        << "</p>\n";
  }
  return o.str();
}

}  // namespace aerocosim
