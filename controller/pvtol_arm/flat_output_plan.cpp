#include "controller/pvtol_arm/flat_output_plan.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

namespace {
constexpr const char* kFormat = "aerocosim-flat-output-plan";
/// Every key of a plan file (what planJson writes).
constexpr const char* kKeys[] = {"format",         "version",
                                 "case",           "ke_nm_per_rad",
                                 "degree",         "t0_s",
                                 "segment_s",      "segments",
                                 "outputs",        "coefficients",
                                 "release_time_s", "object_mass_kg",
                                 "z_ground_m",     "planned_distance_past_ee_m"};
}  // namespace

namespace {
nlohmann::ordered_json planJson(const FlatOutputPlan& plan) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["case"] = plan.plant_case;
  j["ke_nm_per_rad"] = plan.ke;
  j["degree"] = FlatOutputSpline::kDegree;
  j["t0_s"] = plan.spline.t0();
  j["segment_s"] = plan.spline.segmentLength();
  j["segments"] = plan.spline.segments();
  j["outputs"] = {"x_m", "z_m", "theta12"};
  j["coefficients"] = plan.spline.coefficients();
  j["release_time_s"] = plan.release_time_s;
  j["object_mass_kg"] = plan.object_mass_kg;
  j["z_ground_m"] = plan.z_ground_m;
  j["planned_distance_past_ee_m"] = plan.planned_distance_past_ee_m;
  return j;
}
}  // namespace

std::string flatOutputPlanJson(const FlatOutputPlan& plan) { return planJson(plan).dump(1) + "\n"; }

std::string flatOutputPlanJsonLine(const FlatOutputPlan& plan) { return planJson(plan).dump(); }

FlatOutputPlan parseFlatOutputPlan(const std::string& text, const std::string& origin) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(origin + ": not JSON (" + e.what() + ")");
  }
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key))
      throw std::runtime_error(origin + ": key '" + key + "' is missing (write plans with `aerocosim plan throw`)");
    return j.at(key);
  };
  if (j.is_object())  // an edited plan: a key it does not know is a typo, not a setting to ignore
    for (const auto& [key, value] : j.items())
      if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
        std::string known;
        for (const char* k : kKeys) known += (known.empty() ? "" : ", ") + std::string(k);
        throw std::runtime_error(origin + ": unknown key '" + key + "' (a plan has " + known + ")");
      }
  try {
    if (need("format") != kFormat)
      throw std::runtime_error(origin + ": format is " + need("format").dump() + ", expected \"" + kFormat + "\"");
    if (need("version") != 1) throw std::runtime_error(origin + ": version " + need("version").dump() + " is not 1");
    if (need("degree") != FlatOutputSpline::kDegree)
      throw std::runtime_error(origin + ": degree " + need("degree").dump() + " is not 7");
    if (need("outputs") != nlohmann::json::array({"x_m", "z_m", "theta12"}))
      throw std::runtime_error(origin + ": outputs are " + need("outputs").dump() +
                               "; a plan's coefficients are those of [\"x_m\", \"z_m\", \"theta12\"], in that order");
    FlatOutputPlan p;
    p.plant_case = need("case").get<std::string>();
    Case plant_case;
    if (!parseCase(p.plant_case, plant_case))
      throw std::runtime_error(origin + ": case '" + p.plant_case + "' is none of RC, RG, EC, EG");
    auto finite = [&](const char* key, double lo, const char* why) {
      const double v = need(key).get<double>();
      if (!std::isfinite(v) || v < lo)
        throw std::runtime_error(origin + ": " + key + " " + need(key).dump() + " must be a finite number" + why);
      return v;
    };
    p.ke = finite("ke_nm_per_rad", 0.0, " >= 0");
    const auto coefficients = need("coefficients").get<std::array<std::vector<double>, 3>>();
    try {
      p.spline = FlatOutputSpline(need("t0_s").get<double>(), need("segment_s").get<double>(),
                                  need("segments").get<int>(), coefficients);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(origin + ": " + e.what());
    }
    const double lowest = -std::numeric_limits<double>::max();
    p.release_time_s = finite("release_time_s", lowest, "");
    if (!(p.release_time_s > p.spline.t0() && p.release_time_s <= p.spline.t1()))
      throw std::runtime_error(origin + ": release_time_s " + need("release_time_s").dump() +
                               " is outside the plan's trajectory (t0_s " + std::to_string(p.spline.t0()) + " to " +
                               std::to_string(p.spline.t1()) + " s): the release must come after t0_s and within it");
    p.object_mass_kg = finite("object_mass_kg", 0.0, " >= 0 [kg]");
    p.z_ground_m = finite("z_ground_m", lowest, "");
    p.planned_distance_past_ee_m = finite("planned_distance_past_ee_m", lowest, "");
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(origin + ": a value has the wrong type (" + e.what() + ")");
  }
}

FlatOutputPlan readFlatOutputPlan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the plan (write one with `aerocosim plan throw --out DIR`)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseFlatOutputPlan(ss.str(), path);
}

}  // namespace aerocosim::pvtol_arm
