#include "vehicles/pvtol_arm/cli/table_vi.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace aerocosim::pvtol_arm {

namespace {

struct TaskRule {
  const char* task;
  const char* figure;  ///< what decides
  const char* unit;
  bool higher_is_better;
  const char* paper;  ///< Table VI's "+" design
};
constexpr TaskRule kRules[] = {
    {"tracking", "rms position error", "m", false, "rigid"},
    {"grasp", "rms position error", "m", false, "rigid"},
    {"swing", "link/motor peak rate", "-", true, "elastic"},
    {"throw", "throw distance past the end effector", "m", true, "elastic"},
};

bool isElasticCase(const std::string& c) { return c == "EC" || c == "EG"; }

/// The deciding figure of a run for its task; NaN when it has none (did not land, incomplete).
double figureOf(const nlohmann::json& m, const std::string& task) {
  if (!m.value("complete", true)) return NAN;
  if (task == "throw")
    return m.contains("throw_distance_m") && m["throw_distance_m"].is_number() ? m["throw_distance_m"].get<double>()
                                                                               : NAN;
  if (task == "swing") return m.value("link_velocity_amplification", NAN);
  const std::string point = m.value("output_point", "p_m");
  return m.contains("rms_error") && m["rms_error"].contains(point) ? m["rms_error"][point].get<double>() : NAN;
}

}  // namespace

nlohmann::json tableVi(const std::vector<nlohmann::json>& runs) {
  nlohmann::json rows = nlohmann::json::array();
  for (const TaskRule& rule : kRules) {
    nlohmann::json row = {{"task", rule.task}, {"figure", rule.figure}, {"unit", rule.unit}, {"paper", rule.paper}};
    bool have[2] = {false, false};
    for (const auto& m : runs) {
      if (m.value("vehicle", "") != "pvtol_arm" || m.value("task", "") != rule.task) continue;
      const int design = isElasticCase(m.value("case", "")) ? 1 : 0;
      if (have[design]) continue;  // the first run of each design counts
      have[design] = true;
      const double f = figureOf(m, rule.task);
      row[design ? "elastic" : "rigid"] = {{"run", m.value("run", "")},
                                           {"case", m.value("case", "")},
                                           {"value", std::isfinite(f) ? nlohmann::json(f) : nlohmann::json()}};
    }
    if (!have[0] || !have[1]) {
      row["measured"] = nullptr;
      row["note"] = std::string("needs a") +
                    (have[0]   ? "n elastic"
                     : have[1] ? " rigid"
                               : " rigid and an elastic") +
                    " " + rule.task + " run";
    } else {
      const auto& r = row["rigid"]["value"];
      const auto& e = row["elastic"]["value"];
      std::string measured;
      if (r.is_null() && e.is_null()) {
        row["measured"] = nullptr;
        row["note"] = "neither run has the figure (incomplete, or the object never landed)";
      } else {
        if (r.is_null())
          measured = "elastic";
        else if (e.is_null())
          measured = "rigid";
        else {
          const bool elastic_better =
              rule.higher_is_better ? e.get<double>() > r.get<double>() : e.get<double>() < r.get<double>();
          measured = elastic_better ? "elastic" : "rigid";
        }
        row["measured"] = measured;
        row["agrees_with_paper"] = measured == rule.paper;
        if (r.is_null() || e.is_null())
          row["note"] = std::string("the ") + (r.is_null() ? "rigid" : "elastic") + " run has no figure (failed)";
      }
    }
    rows.push_back(row);
  }
  return rows;
}

std::string tableViText(const nlohmann::json& table) {
  std::ostringstream o;
  char line[400];
  std::snprintf(line, sizeof(line), "%-9s %-38s %14s %14s %-8s %-8s %s\n", "task", "figure [unit]", "rigid", "elastic",
                "better", "paper", "agrees");
  o << "Table VI, measured (\"better\" is the design the figure favours; \"paper\" is Table VI's +)\n" << line;
  for (const auto& row : table) {
    auto value = [&](const char* design) -> std::string {
      if (!row.contains(design)) return "-";
      const auto& v = row[design]["value"];
      if (v.is_null()) return row[design]["case"].get<std::string>() + " failed";
      char b[48];
      std::snprintf(b, sizeof(b), "%s %.4g", row[design]["case"].get<std::string>().c_str(), v.get<double>());
      return b;
    };
    const std::string figure = row["figure"].get<std::string>() + " [" + row["unit"].get<std::string>() + "]";
    const std::string measured = row["measured"].is_null() ? "-" : row["measured"].get<std::string>();
    const std::string agrees =
        row.contains("agrees_with_paper") ? (row["agrees_with_paper"].get<bool>() ? "yes" : "NO") : "-";
    std::snprintf(line, sizeof(line), "%-9s %-38s %14s %14s %-8s %-8s %s", row["task"].get<std::string>().c_str(),
                  figure.c_str(), value("rigid").c_str(), value("elastic").c_str(), measured.c_str(),
                  row["paper"].get<std::string>().c_str(), agrees.c_str());
    o << line;
    if (row.contains("note")) o << "  (" << row["note"].get<std::string>() << ")";
    o << "\n";
  }
  return o.str();
}

}  // namespace aerocosim::pvtol_arm
