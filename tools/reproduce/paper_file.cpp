#include "tools/reproduce/paper_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "cosim/number_text.h"
#include "tools/run/scenario_catalog.h"

namespace aerocosim {

namespace {

namespace fs = std::filesystem;

nlohmann::json toJson(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) j[kv.first.as<std::string>()] = toJson(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& v : n) j.push_back(toJson(v));
    return j;
  }
  if (!n.IsScalar()) return nullptr;
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted: a string
  if (s == "true" || s == "false") return s == "true";
  try {
    std::size_t used = 0;
    if (s.find_first_of(".eE") == std::string::npos) {  // an integer stays one (a seed, a count)
      const long long i = std::stoll(s, &used);
      if (used == s.size()) return static_cast<int64_t>(i);
    }
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  return s;
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw std::invalid_argument(path_ + ": " + key + ": " + why);
  }
  void onlyKeys(const nlohmann::json& j, const std::string& where, const std::set<std::string>& known) const {
    if (!j.is_object()) fail(where, "must be a mapping");
    for (const auto& [k, v] : j.items())
      if (!known.count(k)) {
        std::string list;
        for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
        fail(where + "." + k, "unknown key (known: " + list + ")");
      }
  }
  std::string text(const nlohmann::json& j, const std::string& where, const char* key, bool required) const {
    if (!j.contains(key)) {
      if (required) fail(where + "." + key, "missing");
      return "";
    }
    if (j[key].is_string()) return j[key].get<std::string>();
    if (j[key].is_number()) return j[key].dump();
    fail(where + "." + key, "must be text");
  }
  std::map<std::string, std::string> sets(const nlohmann::json& j, const std::string& where) const {
    std::map<std::string, std::string> out;
    if (!j.is_object()) fail(where, "must map scenario keys to values, e.g. {duration_s: 4}");
    for (const auto& [k, v] : j.items()) {
      if (v.is_object()) fail(where + "." + k, "must be one value");
      out[k] = v.is_string() ? v.get<std::string>() : v.dump();
    }
    return out;
  }
  std::vector<int64_t> seeds(const nlohmann::json& j, const std::string& where) const {
    std::vector<int64_t> out;
    if (!j.is_array() || j.empty()) fail(where, "must be a list of seeds, e.g. [1, 2, 3]");
    for (const auto& s : j) {
      if (!s.is_number() || s.get<double>() < 0 || s.get<double>() != static_cast<double>(s.get<int64_t>()))
        fail(where, "a seed must be an integer >= 0, not " + s.dump());
      out.push_back(s.get<int64_t>());
    }
    return out;
  }

 private:
  std::string path_;
};

/// The fields a check of each kind needs (row_verdict.h), and no others.
void checkFields(const Reader& r, const nlohmann::json& c, const std::string& where) {
  static const std::map<std::string, std::pair<std::set<std::string>, std::set<std::string>>> kinds = {
      {"value", {{"run", "metric", "paper"}, {"tolerance", "absolute", "unit"}}},
      {"order", {{"a", "b", "metric", "paper_better"}, {"better", "tie", "within_limits", "unit"}}},
      {"close", {{"a", "b", "metric"}, {"tolerance", "unit"}}},
      {"tracked", {{"runs", "metric"}, {"max", "unit"}}},
  };
  const std::string kind = c.value("kind", "");
  const auto k = kinds.find(kind);
  if (k == kinds.end()) r.fail(where + ".kind", "'" + kind + "' is not a kind of check: value, order, close, tracked");
  std::set<std::string> known = k->second.first;
  known.insert(k->second.second.begin(), k->second.second.end());
  known.insert("kind");
  r.onlyKeys(c, where, known);
  for (const std::string& key : k->second.first)
    if (!c.contains(key)) r.fail(where + "." + key, "missing (a " + kind + " check needs it)");
  if (c["metric"].get<std::string>().rfind('/', 0) != 0)
    r.fail(where + ".metric", "must be a JSON pointer into a run's summary.json, e.g. /rms_error/p_m");
  if (kind == "value" && !c["paper"].is_number()) r.fail(where + ".paper", "must be the paper's number");
  if (kind == "order" && c["paper_better"] != "a" && c["paper_better"] != "b")
    r.fail(where + ".paper_better", "must be a or b: the side the paper says is better");
}

/// It names a directory.
void checkName(const Reader& r, const std::string& name, const std::string& where) {
  if (name.empty()) r.fail(where, "must not be empty");
  for (char ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.')
      r.fail(where, "'" + name + "': use letters, digits, '_', '-' and '.' (it names a directory)");
}

/// An experiment's own keys (scenario | plan | probe, set, seeds, quick, expect_lost) and
/// `extra` ones (its name; a curve series' keys), read by the caller.
PaperExperiment readExperiment(const Reader& r, const nlohmann::json& e, const std::string& where,
                               const std::string& path, std::set<std::string> extra) {
  std::set<std::string> known = {"scenario", "plan", "probe", "set", "seeds", "quick", "expect_lost"};
  known.insert(extra.begin(), extra.end());
  r.onlyKeys(e, where, known);
  PaperExperiment x;
  if (extra.count("name")) x.name = r.text(e, where, "name", true);
  x.scenario = r.text(e, where, "scenario", false);
  x.plan = r.text(e, where, "plan", false);
  if (e.contains("probe")) {
    if (!e["probe"].is_array() || e["probe"].empty())
      r.fail(where + ".probe", "must be the arguments of an aerocosim command that prints JSON, e.g. [model, ...]");
    for (const auto& a : e["probe"]) x.probe.push_back(a.is_string() ? a.get<std::string>() : a.dump());
  }
  if (int{!x.scenario.empty()} + int{!x.plan.empty()} + int{!x.probe.empty()} != 1)
    r.fail(where, "needs one of scenario (a run), plan (a plan.json) and probe (a command printing JSON)");
  x.plan_as_written = x.plan;
  if (!x.plan.empty()) x.plan = (fs::path(path).parent_path() / x.plan).lexically_normal().string();
  if (e.contains("set")) x.set = r.sets(e["set"], where + ".set");
  // A path in a set value is relative to where the command runs: {paper_dir} names the paper
  // file's folder instead, so the file works from anywhere.
  // Relative to the working directory (the runs start there), so a page's commands name no
  // machine's absolute paths.
  const std::string paper_dir = fs::proximate(fs::absolute(fs::path(path).parent_path())).string();
  for (auto& [k, v] : x.set)
    if (v.rfind("{paper_dir}", 0) == 0) v = (fs::path(paper_dir) / v.substr(12)).lexically_normal().string();
  if (e.contains("seeds")) x.seeds = r.seeds(e["seeds"], where + ".seeds");
  if (e.contains("quick")) {
    r.onlyKeys(e["quick"], where + ".quick", {"set", "seeds"});
    if (e["quick"].contains("set")) x.quick_set = r.sets(e["quick"]["set"], where + ".quick.set");
    if (e["quick"].contains("seeds")) x.quick_seeds = r.seeds(e["quick"]["seeds"], where + ".quick.seeds");
  }
  if (e.contains("expect_lost")) {
    if (!e["expect_lost"].is_boolean()) r.fail(where + ".expect_lost", "must be true or false");
    x.expect_lost = e["expect_lost"].get<bool>();
  }
  if (x.scenario.empty() && (!x.set.empty() || !x.seeds.empty() || e.contains("quick") || x.expect_lost))
    r.fail(where, "set, seeds, quick and expect_lost are for a scenario run, not a plan or a probe");
  return x;
}

std::vector<double> numbers(const Reader& r, const nlohmann::json& j, const std::string& where) {
  std::vector<double> out;
  if (!j.is_array() || j.empty()) r.fail(where, "must be a list of numbers, e.g. [8, 10, 30]");
  for (const auto& v : j) {
    if (!v.is_number()) r.fail(where, v.dump() + " is not a number");
    out.push_back(v.get<double>());
  }
  return out;
}

double scaleOf(const Reader& r, const nlohmann::json& j, const std::string& where) {
  if (!j.contains("scale")) return 1.0;
  if (!j["scale"].is_number() || j["scale"].get<double>() == 0.0)
    r.fail(where + ".scale", "must be a non-zero number (the value drawn is the metric times it)");
  return j["scale"].get<double>();
}

std::string pointer(const Reader& r, const nlohmann::json& j, const std::string& where, const char* key,
                    bool required) {
  const std::string p = r.text(j, where, key, required);
  if (!p.empty() && p.front() != '/') r.fail(where + "." + key, "must be a JSON pointer, e.g. /distance_past_ee_m");
  return p;
}

DesignCurve readCurve(const Reader& r, const PaperFile& f, const nlohmann::json& c, const std::string& where,
                      const std::string& path) {
  r.onlyKeys(c, where, {"name", "title", "note", "x", "y", "series", "lines"});
  DesignCurve d;
  d.name = r.text(c, where, "name", true);
  checkName(r, d.name, where + ".name");
  d.title = r.text(c, where, "title", true);
  d.note = r.text(c, where, "note", false);
  if (!c.contains("x") || !c.contains("y")) r.fail(where, "needs x {label, unit, values} and y {label, unit}");
  r.onlyKeys(c["x"], where + ".x", {"label", "unit", "values", "log"});
  r.onlyKeys(c["y"], where + ".y", {"label", "unit", "log"});
  d.x_label = r.text(c["x"], where + ".x", "label", true);
  d.x_unit = r.text(c["x"], where + ".x", "unit", false);
  d.y_label = r.text(c["y"], where + ".y", "label", true);
  d.y_unit = r.text(c["y"], where + ".y", "unit", false);
  if (!c["x"].contains("values")) r.fail(where + ".x.values", "missing: the x values of the curve");
  d.x = numbers(r, c["x"]["values"], where + ".x.values");
  for (const auto& [axis, log] : {std::pair{"x", &d.log_x}, {"y", &d.log_y}})
    if (c[axis].contains("log")) {
      if (!c[axis]["log"].is_boolean()) r.fail(where + "." + axis + ".log", "must be true or false (a log scale)");
      *log = c[axis]["log"].get<bool>();
    }
  if (!c.contains("series") || !c["series"].is_array() || c["series"].empty())
    r.fail(where + ".series", "must be a list of {name, title, scenario | plan | probe, metric, ...}");
  for (std::size_t k = 0; k < c["series"].size(); ++k) {
    const auto& s = c["series"][k];
    const std::string w = where + ".series[" + std::to_string(k) + "]";
    CurveSeries cs;
    cs.point = readExperiment(r, s, w, path, {"name", "title", "x", "metric", "scale", "ok", "why_not", "where"});
    cs.name = cs.point.name;
    checkName(r, cs.name, w + ".name");
    for (const auto& other : d.series)
      if (other.name == cs.name) r.fail(w + ".name", "'" + cs.name + "' is given twice");
    cs.title = r.text(s, w, "title", true);
    cs.x = s.contains("x") ? numbers(r, s["x"], w + ".x") : d.x;
    cs.metric = pointer(r, s, w, "metric", true);
    cs.scale = scaleOf(r, s, w);
    cs.ok = pointer(r, s, w, "ok", false);
    if (s.contains("why_not")) {
      if (!s["why_not"].is_array()) r.fail(w + ".why_not", "must be a list of JSON pointers");
      for (const auto& p : s["why_not"]) {
        if (!p.is_string() || p.get<std::string>().rfind('/', 0) != 0)
          r.fail(w + ".why_not", p.dump() + " is not a JSON pointer");
        cs.why_not.push_back(p.get<std::string>());
      }
    }
    cs.where = r.text(s, w, "where", false);
    if (!cs.where.empty()) {
      const auto it =
          std::find_if(d.series.begin(), d.series.end(), [&](const CurveSeries& o) { return o.name == cs.where; });
      if (it == d.series.end() || it->point.plan.empty())
        r.fail(w + ".where", "'" + cs.where + "' is not an earlier plan series of this curve");
    }
    for (double x : cs.x) {
      const PaperExperiment p = curvePoint(d, cs, x);
      if (!p.plan.empty() && !fs::is_regular_file(p.plan)) r.fail(w + ".plan", "no file " + p.plan);
    }
    d.series.push_back(cs);
  }
  if (c.contains("lines")) {
    if (!c["lines"].is_array()) r.fail(where + ".lines", "must be a list of {title, experiment, metric}");
    for (std::size_t k = 0; k < c["lines"].size(); ++k) {
      const auto& l = c["lines"][k];
      const std::string w = where + ".lines[" + std::to_string(k) + "]";
      r.onlyKeys(l, w, {"title", "experiment", "metric", "scale"});
      CurveLine line{r.text(l, w, "title", true), r.text(l, w, "experiment", true), pointer(r, l, w, "metric", true),
                     scaleOf(r, l, w)};
      if (!f.experiment(line.experiment)) r.fail(w + ".experiment", "'" + line.experiment + "' is not an experiment");
      d.lines.push_back(line);
    }
  }
  return d;
}

std::string substituted(std::string text, const std::string& x) {
  for (auto at = text.find("{x}"); at != std::string::npos; at = text.find("{x}", at + x.size()))
    text.replace(at, 3, x);
  return text;
}

}  // namespace

PaperExperiment curvePoint(const DesignCurve& c, const CurveSeries& s, double x) {
  const std::string xs = shortestNumber(x);
  PaperExperiment p = s.point;
  p.name = c.name + "." + s.name + "." + xs;
  p.plan = substituted(p.plan, xs);
  p.plan_as_written = substituted(p.plan_as_written, xs);
  for (auto& [k, v] : p.set) v = substituted(v, xs);
  for (auto& a : p.probe) a = substituted(a, xs);
  return p;
}

std::vector<std::string> PaperRow::experiments() const {
  std::vector<std::string> out;
  for (const char* key : {"run", "runs", "a", "b"}) {
    if (!check.contains(key)) continue;
    const auto& v = check[key];
    if (v.is_array())
      for (const auto& n : v) out.push_back(n.get<std::string>());
    else
      out.push_back(v.get<std::string>());
  }
  return out;
}

const PaperExperiment* PaperFile::experiment(const std::string& name) const {
  for (const auto& e : experiments)
    if (e.name == name) return &e;
  return nullptr;
}

std::string findPaperFile(const std::string& name_or_path) {
  if (fs::is_regular_file(name_or_path)) return name_or_path;
  std::string where;
  for (const std::string& dir : scenarioDirectories()) {
    const fs::path p = fs::path(dir) / "papers" / (name_or_path + ".yaml");
    if (fs::is_regular_file(p)) return p.string();
    where += (where.empty() ? "" : ", ") + (fs::path(dir) / "papers").string();
  }
  throw std::invalid_argument("no paper file '" + name_or_path + "' (looked for " + name_or_path + ".yaml in " + where +
                              "); the papers are pvtol and omni, or give a paper file");
}

PaperFile readPaperFile(const std::string& path) {
  const Reader r(path);
  nlohmann::json doc;
  try {
    doc = toJson(YAML::LoadFile(path));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": not YAML: " + e.what());
  }
  r.onlyKeys(doc, "(top)", {"paper", "experiments", "rows", "curves"});
  PaperFile f;
  f.path = path;
  if (!doc.contains("paper")) r.fail("paper", "missing: title, authors, identifier and items of the paper");
  const auto& paper = doc["paper"];
  r.onlyKeys(paper, "paper", {"title", "authors", "identifier", "items"});
  f.title = r.text(paper, "paper", "title", true);
  f.authors = r.text(paper, "paper", "authors", true);
  f.identifier = r.text(paper, "paper", "identifier", true);
  if (!paper.contains("items") || !paper["items"].is_array() || paper["items"].empty())
    r.fail("paper.items", "must list every figure and table of the paper, e.g. [Fig. 1, Table I]");
  for (const auto& i : paper["items"]) f.items.push_back(i.is_string() ? i.get<std::string>() : i.dump());

  if (!doc.contains("experiments") || !doc["experiments"].is_array())
    r.fail("experiments", "must be a list of {name, scenario | plan, ...}");
  for (std::size_t k = 0; k < doc["experiments"].size(); ++k) {
    const std::string where = "experiments[" + std::to_string(k) + "]";
    PaperExperiment x = readExperiment(r, doc["experiments"][k], where, path, {"name"});
    if (f.experiment(x.name)) r.fail(where + ".name", "'" + x.name + "' is given twice");
    checkName(r, x.name, where + ".name");
    if (!x.plan.empty() && !fs::is_regular_file(x.plan)) r.fail(where + ".plan", "no file " + x.plan);
    f.experiments.push_back(x);
  }

  if (!doc.contains("rows") || !doc["rows"].is_array()) r.fail("rows", "must be a list of {item, claim, check}");
  const std::set<std::string> items(f.items.begin(), f.items.end());
  std::set<std::string> covered;
  for (std::size_t k = 0; k < doc["rows"].size(); ++k) {
    const auto& row = doc["rows"][k];
    const std::string where = "rows[" + std::to_string(k) + "]";
    r.onlyKeys(row, where, {"item", "claim", "check", "verdict", "why", "cause"});
    PaperRow p;
    p.item = r.text(row, where, "item", true);
    if (!items.count(p.item)) r.fail(where + ".item", "'" + p.item + "' is not in paper.items");
    covered.insert(p.item);
    p.claim = r.text(row, where, "claim", false);
    p.cause = r.text(row, where, "cause", false);
    p.fixed_verdict = r.text(row, where, "verdict", false);
    p.why = r.text(row, where, "why", false);
    if (!p.fixed_verdict.empty()) {
      if (p.fixed_verdict != "not applicable" || row.contains("check") || p.why.empty())
        r.fail(where + ".verdict", "only 'not applicable' is written in, with a why and no check");
    } else {
      if (!row.contains("check") || !row["check"].is_object())
        r.fail(where + ".check", "missing: the check that judges the claim from the runs");
      if (p.claim.empty()) r.fail(where + ".claim", "missing: what the paper says");
      p.check = row["check"];
      checkFields(r, p.check, where + ".check");
      // Every run a check names is an experiment of this file.
      for (const char* key : {"run", "runs", "a", "b"}) {
        if (!p.check.contains(key)) continue;
        const nlohmann::json names = p.check[key].is_array() ? p.check[key] : nlohmann::json::array({p.check[key]});
        for (const auto& n : names)
          if (!n.is_string() || !f.experiment(n.get<std::string>()))
            r.fail(where + ".check." + key, n.dump() + " is not an experiment of this file");
      }
    }
    f.rows.push_back(p);
  }
  for (const auto& i : f.items)
    if (!covered.count(i)) r.fail("rows", "no row for " + i + " (every figure and table of the paper has one)");
  if (doc.contains("curves")) {
    if (!doc["curves"].is_array()) r.fail("curves", "must be a list of {name, title, x, y, series}");
    for (std::size_t k = 0; k < doc["curves"].size(); ++k) {
      const std::string where = "curves[" + std::to_string(k) + "]";
      f.curves.push_back(readCurve(r, f, doc["curves"][k], where, path));
      for (std::size_t i = 0; i + 1 < f.curves.size(); ++i)
        if (f.curves[i].name == f.curves.back().name)
          r.fail(where + ".name", "'" + f.curves[i].name + "' is given twice");
    }
  }
  return f;
}

}  // namespace aerocosim
