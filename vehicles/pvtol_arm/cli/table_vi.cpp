#include "vehicles/pvtol_arm/cli/table_vi.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cosim/metrics_json.h"

namespace aerocosim::pvtol_arm {

namespace {

/// How a row picks its figure from the runs of one design.
enum class Pick {
  kFirstRun,          ///< the first run of the task
  kBestWithinLimits,  ///< the best figure among the runs whose inputs never saturated
};

struct Criterion {
  const char* task;
  const char* figure;  ///< what decides
  const char* unit;
  const char* pointer;  ///< JSON pointer into analyze's metrics; "" = the output point's RMS error
  bool higher_is_better;
  Pick pick;
  const char* paper;  ///< Table VI's "+" design
};
// The paper argues Table VI from the tracking error and from the effort of the inputs (Sec. VIII),
// so tracking and grasping have a row for each. A swing is judged by the link speed each arm
// reaches without saturating an input: the link/motor rate ratio would be 1 for a rigid joint by
// construction, so that row could not come out for the rigid arm.
constexpr Criterion kCriteria[] = {
    {"tracking", "rms position error", "m", "", false, Pick::kFirstRun, "rigid"},
    {"tracking", "effort int tau^2 dt", "N^2 m^2 s", "/effort/tau", false, Pick::kFirstRun, "rigid"},
    {"tracking", "effort int u_r^2 dt", "N^2 m^2 s", "/effort/u_r", false, Pick::kFirstRun, "rigid"},
    {"grasp", "rms position error", "m", "", false, Pick::kFirstRun, "rigid"},
    {"grasp", "effort int tau^2 dt", "N^2 m^2 s", "/effort/tau", false, Pick::kFirstRun, "rigid"},
    {"grasp", "effort int u_r^2 dt", "N^2 m^2 s", "/effort/u_r", false, Pick::kFirstRun, "rigid"},
    {"swing", "peak link rate, no input saturated", "rad/s", "/peak_rate/link", true, Pick::kBestWithinLimits,
     "elastic"},
    {"throw", "throw distance past the end effector", "m", "/throw_distance_m", true, Pick::kFirstRun, "elastic"},
};

bool isElasticCase(const std::string& c) { return c == "EC" || c == "EG"; }

/// The criterion's figure of a run; NaN when it has none (did not land, incomplete).
double figureOf(const nlohmann::json& m, const Criterion& c) {
  if (!m.value("complete", true)) return NAN;
  const nlohmann::json::json_pointer at(*c.pointer ? std::string(c.pointer)
                                                   : "/rms_error/" + m.value("output_point", std::string("p_m")));
  return m.contains(at) && m[at].is_number() ? m[at].get<double>() : NAN;
}

/// The entry of one design: the run whose figure counts, or null when the design has no run.
nlohmann::json designEntry(const std::vector<nlohmann::json>& runs, const Criterion& c, bool elastic) {
  nlohmann::json entry;
  int candidates = 0, within_limits = 0;
  for (const auto& m : runs) {
    if (m.value("vehicle", "") != "pvtol_arm" || m.value("task", "") != c.task ||
        isElasticCase(m.value("case", "")) != elastic)
      continue;
    ++candidates;
    const double f = figureOf(m, c);
    if (c.pick == Pick::kFirstRun) {
      if (candidates > 1) continue;
    } else {
      if (!noInputSaturated(m) || !std::isfinite(f)) continue;
      ++within_limits;
      const auto& best = entry.is_null() ? nlohmann::json() : entry["value"];
      if (!best.is_null() && (c.higher_is_better ? f <= best.get<double>() : f >= best.get<double>())) continue;
    }
    entry = {{"run", m.value("run", "")},
             {"case", m.value("case", "")},
             {"value", std::isfinite(f) ? nlohmann::json(f) : nlohmann::json()}};
  }
  if (candidates == 0) return nullptr;
  if (c.pick == Pick::kBestWithinLimits) {
    if (entry.is_null()) entry = {{"run", ""}, {"case", elastic ? "elastic" : "rigid"}, {"value", nullptr}};
    entry["runs"] = candidates;
    entry["runs_within_limits"] = within_limits;
  }
  return entry;
}

std::string missingRunsNote(bool have_rigid, bool have_elastic, const char* task) {
  return std::string("needs a") +
         (have_rigid     ? "n elastic"
          : have_elastic ? " rigid"
                         : " rigid and an elastic") +
         " " + task + " run";
}

}  // namespace

nlohmann::json tableVi(const std::vector<nlohmann::json>& runs) {
  nlohmann::json rows = nlohmann::json::array();
  for (const Criterion& c : kCriteria) {
    nlohmann::json row = {{"task", c.task},
                          {"figure", c.figure},
                          {"unit", c.unit},
                          {"higher_is_better", c.higher_is_better},
                          {"paper", c.paper}};
    const nlohmann::json rigid = designEntry(runs, c, false), elastic = designEntry(runs, c, true);
    if (!rigid.is_null()) row["rigid"] = rigid;
    if (!elastic.is_null()) row["elastic"] = elastic;
    if (rigid.is_null() || elastic.is_null()) {
      row["measured"] = nullptr;
      row["note"] = missingRunsNote(!rigid.is_null(), !elastic.is_null(), c.task);
      rows.push_back(row);
      continue;
    }
    const auto& r = rigid["value"];
    const auto& e = elastic["value"];
    const char* why_none =
        c.pick == Pick::kBestWithinLimits ? "no run within the actuator limits" : "failed, or the object never landed";
    if (r.is_null() && e.is_null()) {
      row["measured"] = nullptr;
      row["note"] = std::string("neither design has the figure (") + why_none + ")";
    } else {
      std::string measured;
      if (r.is_null())
        measured = "elastic";
      else if (e.is_null())
        measured = "rigid";
      else {
        const bool elastic_better =
            c.higher_is_better ? e.get<double>() > r.get<double>() : e.get<double>() < r.get<double>();
        measured = elastic_better ? "elastic" : "rigid";
      }
      row["measured"] = measured;
      row["agrees_with_paper"] = measured == c.paper;
      if (r.is_null() || e.is_null())
        row["note"] =
            std::string("the ") + (r.is_null() ? "rigid" : "elastic") + " design has no figure (" + why_none + ")";
    }
    rows.push_back(row);
  }
  return rows;
}

std::string tableViText(const nlohmann::json& table) {
  std::ostringstream o;
  char line[400];
  std::snprintf(line, sizeof(line), "%-9s %-50s %14s %14s %-8s %-8s %s\n", "task", "figure [unit]", "rigid", "elastic",
                "better", "paper", "agrees");
  o << "Table VI, measured (\"better\" is the design the figure favours; \"paper\" is Table VI's +)\n" << line;
  for (const auto& row : table) {
    auto value = [&](const char* design) -> std::string {
      if (!row.contains(design)) return "-";
      const auto& v = row[design]["value"];
      if (v.is_null()) return row[design]["case"].get<std::string>() + " none";
      char b[48];
      std::snprintf(b, sizeof(b), "%s %.4g", row[design]["case"].get<std::string>().c_str(), v.get<double>());
      return b;
    };
    const std::string figure = row["figure"].get<std::string>() + " [" + row["unit"].get<std::string>() + "]";
    const std::string measured = row["measured"].is_null() ? "-" : row["measured"].get<std::string>();
    const std::string agrees =
        row.contains("agrees_with_paper") ? (row["agrees_with_paper"].get<bool>() ? "yes" : "NO") : "-";
    std::snprintf(line, sizeof(line), "%-9s %-50s %14s %14s %-8s %-8s %s", row["task"].get<std::string>().c_str(),
                  figure.c_str(), value("rigid").c_str(), value("elastic").c_str(), measured.c_str(),
                  row["paper"].get<std::string>().c_str(), agrees.c_str());
    o << line;
    if (row.contains("note")) o << "  (" << row["note"].get<std::string>() << ")";
    o << "\n";
  }
  return o.str();
}

}  // namespace aerocosim::pvtol_arm
