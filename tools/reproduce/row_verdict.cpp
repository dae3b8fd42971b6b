#include "tools/reproduce/row_verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cosim/metrics_json.h"

namespace aerocosim {

namespace {

std::vector<std::string> names(const nlohmann::json& j) {
  std::vector<std::string> out;
  if (j.is_array())
    for (const auto& n : j) out.push_back(n.get<std::string>());
  else if (j.is_string())
    out.push_back(j.get<std::string>());
  return out;
}

/// Every run of the experiments named, in order.
std::vector<const nlohmann::json*> runsOf(const nlohmann::json& which, const ExperimentMetrics& metrics) {
  std::vector<const nlohmann::json*> out;
  for (const std::string& n : names(which)) {
    const auto it = metrics.find(n);
    if (it == metrics.end()) continue;
    for (const auto& m : it->second) out.push_back(&m);
  }
  return out;
}

/// One side's figure: the mean of the runs' numbers (or their common text), with the spread.
struct Figure {
  bool measured = false;
  bool is_text = false;
  double value = NAN, min = NAN, max = NAN;
  std::string text;
  int runs = 0;
  std::string missing;  ///< why it is not measured
};

Figure figureOf(const std::vector<const nlohmann::json*>& runs, const std::string& pointer, bool best_within_limits,
                bool higher_is_better) {
  Figure f;
  std::vector<double> values;
  std::vector<std::string> texts;
  for (const nlohmann::json* m : runs) {
    if (!m || m->is_null()) {
      f.missing = "a run left no metrics (it failed before its log could be read)";
      return f;
    }
    if (best_within_limits && !noInputSaturated(*m)) continue;
    const nlohmann::json v = metricAt(*m, pointer);
    if (v.is_number())
      values.push_back(v.get<double>());
    else if (v.is_string())
      texts.push_back(v.get<std::string>());
    else {
      f.missing = "a run has no " + pointer + (m->value("status", "") == "failed" ? " (the run failed)" : "");
      return f;
    }
  }
  f.runs = static_cast<int>(values.size() + texts.size());
  if (f.runs == 0) {
    f.missing = best_within_limits ? "no run within the actuator limits" : "no run";
    return f;
  }
  f.measured = true;
  if (!texts.empty()) {
    f.is_text = true;
    f.text = std::all_of(texts.begin(), texts.end(), [&](const std::string& t) { return t == texts[0]; }) ? texts[0]
                                                                                                          : "mixed";
    return f;
  }
  f.min = *std::min_element(values.begin(), values.end());
  f.max = *std::max_element(values.begin(), values.end());
  if (best_within_limits) {
    f.value = higher_is_better ? f.max : f.min;
  } else {
    double sum = 0.0;
    for (double v : values) sum += v;
    f.value = sum / values.size();
  }
  return f;
}

nlohmann::json toJson(const Figure& f) {
  if (!f.measured) return {{"measured", false}, {"why", f.missing}};
  if (f.is_text) return {{"measured", true}, {"value", f.text}, {"runs", f.runs}};
  nlohmann::json j = {{"measured", true}, {"value", f.value}, {"runs", f.runs}};
  if (f.runs > 1) j["min"] = f.min, j["max"] = f.max;
  return j;
}

std::string describe(const Figure& f) {
  if (f.is_text) return f.text;
  std::string s = pageNumber(f.value);
  if (f.runs > 1) s += " (" + pageNumber(f.min) + " .. " + pageNumber(f.max) + ", " + std::to_string(f.runs) + " runs)";
  return s;
}

double number(const nlohmann::json& check, const char* key, double fallback) {
  return check.contains(key) && check[key].is_number() ? check[key].get<double>() : fallback;
}

}  // namespace

std::string pageNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.4g", v);
  return b;
}

std::string pageValue(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return pageNumber(v.get<double>());
  return v.dump();
}

nlohmann::json metricAt(const nlohmann::json& metrics, const std::string& pointer) {
  const nlohmann::json* at = &metrics;
  std::size_t start = 1;
  if (pointer.empty() || pointer[0] != '/') return nullptr;
  while (start <= pointer.size()) {
    const std::size_t end = std::min(pointer.find('/', start), pointer.size());
    const std::string key = pointer.substr(start, end - start);
    if (at->is_object()) {
      if (!at->contains(key)) return nullptr;
      at = &(*at)[key];
    } else if (at->is_array()) {
      char* rest = nullptr;
      const long i = std::strtol(key.c_str(), &rest, 10);
      if (key.empty() || *rest != '\0') return nullptr;
      const long n = static_cast<long>(at->size());
      const long k = i < 0 ? n + i : i;
      if (k < 0 || k >= n) return nullptr;
      at = &(*at)[k];
    } else {
      return nullptr;
    }
    start = end + 1;
  }
  return *at;
}

nlohmann::json judgeRow(const PaperRow& row, const ExperimentMetrics& metrics) {
  nlohmann::json out = {{"item", row.item}, {"claim", row.claim}};
  if (!row.fixed_verdict.empty()) {
    out["verdict"] = row.fixed_verdict;
    out["note"] = row.why;
    return out;
  }
  const nlohmann::json& c = row.check;
  out["check"] = c;
  const std::string kind = c.value("kind", "");
  const std::string metric = c.value("metric", "");
  const std::string unit = c.value("unit", "");
  std::string verdict, note;
  auto not_measured = [&](const std::string& why) {
    verdict = "not measured";
    note = why;
  };
  if (kind == "value") {
    const Figure f = figureOf(runsOf(c["run"], metrics), metric, false, true);
    const double paper = number(c, "paper", NAN);
    out["paper"] = paper;
    out["ours"] = toJson(f);
    if (!f.measured || f.is_text) {
      not_measured(f.measured ? metric + " is not a number" : f.missing);
    } else {
      const bool absolute = c.value("absolute", false);
      const double tol = number(c, "tolerance", 0.1);
      const double off = absolute ? std::fabs(f.value - paper) : std::fabs(f.value - paper) / std::fabs(paper);
      const std::string within = absolute ? pageNumber(tol) + " " + unit : pageNumber(tol * 100) + " %";
      verdict = off <= tol ? "reproduced within " + within : off <= 3 * tol ? "qualitatively" : "contradicted";
      note = "ours " + describe(f) + " " + unit + ", the paper's " + pageNumber(paper) + " " + unit + ": " +
             (absolute ? pageNumber(f.value - paper) + " " + unit : pageNumber(100 * (f.value - paper) / paper) + " %");
    }
  } else if (kind == "order" || kind == "close") {
    const std::string better = c.value("better", "lower");
    const bool higher = better == "higher";
    const bool best_within_limits = c.value("within_limits", false);
    const Figure a = figureOf(runsOf(c["a"], metrics), metric, best_within_limits, higher);
    const Figure b = figureOf(runsOf(c["b"], metrics), metric, best_within_limits, higher);
    out["ours"] = {{"a", toJson(a)}, {"b", toJson(b)}};
    auto joined = [](const std::vector<std::string>& n) {
      std::string s;
      for (const auto& x : n) s += (s.empty() ? "" : "|") + x;
      return s;
    };
    const std::string a_name = joined(names(c["a"])), b_name = joined(names(c["b"]));
    if (!a.measured || !b.measured) {
      not_measured((a.measured ? b.missing : a.missing));
    } else if (kind == "close") {
      const double tol = number(c, "tolerance", 0.1);
      const double rel = std::fabs(a.value - b.value) / std::max(std::fabs(a.value), std::fabs(b.value));
      out["paper"] = "within " + pageNumber(tol * 100) + " % of each other";
      verdict = rel <= tol ? "reproduced" : "contradicted";
      note = a_name + " " + describe(a) + ", " + b_name + " " + describe(b) + " " + unit + ": " +
             pageNumber(rel * 100) + " % apart";
    } else {
      const std::string paper_better = c.value("paper_better", "a");
      out["paper"] = (paper_better == "a" ? a_name : b_name) + " better";
      std::string winner;  // "a", "b" or "" (a tie)
      if (a.is_text || b.is_text) {
        const bool a_good = a.text == better, b_good = b.text == better;
        winner = a_good == b_good ? "" : a_good ? "a" : "b";
      } else {
        const double tie = number(c, "tie", 0.0);
        const double rel = std::fabs(a.value - b.value) / std::max(std::fabs(a.value), std::fabs(b.value));
        if (rel > tie && a.value != b.value) winner = (a.value > b.value) == higher ? "a" : "b";
      }
      verdict = winner.empty() ? "qualitatively" : winner == paper_better ? "reproduced" : "contradicted";
      note = a_name + " " + describe(a) + ", " + b_name + " " + describe(b) + (unit.empty() ? "" : " " + unit) + ": " +
             (winner.empty() ? "a tie" : (winner == "a" ? a_name : b_name) + " better");
    }
  } else if (kind == "tracked") {
    const auto runs = runsOf(c["runs"], metrics);
    const Figure f = figureOf(runs, metric, false, false);
    const double max = number(c, "max", INFINITY);
    out["paper"] = "tracked" + (std::isfinite(max) ? ", " + metric + " <= " + pageNumber(max) + " " + unit : "");
    std::string lost;
    for (const nlohmann::json* m : runs)
      if (m && !m->is_null() && m->contains("verdict") && (*m)["verdict"].value("status", "") == "lost") {
        const auto& v = (*m)["verdict"];
        lost = "lost at t = " + pageNumber(v.value("time_s", NAN)) + " s (" + v.value("quantity", "") + ")";
        break;
      }
    out["ours"] = toJson(f);
    if (!lost.empty()) {
      verdict = "contradicted";
      note = "the vehicle was " + lost;
      out["ours"]["verdict"] = "lost";
    } else if (!f.measured || f.is_text) {
      not_measured(f.measured ? metric + " is not a number" : f.missing);
    } else {
      verdict = f.max <= max ? "reproduced" : "qualitatively";
      note = "tracked; " + metric + " " + describe(f) + " " + unit + (f.max <= max ? "" : ", over " + pageNumber(max));
    }
  } else {
    not_measured("unknown check kind '" + kind + "'");
  }
  out["verdict"] = verdict;
  out["note"] = note;
  const bool reproduced = verdict.rfind("reproduced", 0) == 0;
  if (!reproduced && verdict != "not measured")
    out["cause"] = row.cause.empty() ? nlohmann::json() : nlohmann::json(row.cause);
  return out;
}

}  // namespace aerocosim
