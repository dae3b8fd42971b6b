#include "controller/pvtol_arm/flat_output_plan.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace aerocosim::pvtol_arm {

namespace {
constexpr const char* kFormat = "aerocosim-flat-output-plan";
}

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
  try {
    if (need("format") != kFormat)
      throw std::runtime_error(origin + ": format is " + need("format").dump() + ", expected \"" + kFormat + "\"");
    if (need("version") != 1) throw std::runtime_error(origin + ": version " + need("version").dump() + " is not 1");
    if (need("degree") != FlatOutputSpline::kDegree)
      throw std::runtime_error(origin + ": degree " + need("degree").dump() + " is not 7");
    FlatOutputPlan p;
    p.plant_case = need("case").get<std::string>();
    p.ke = need("ke_nm_per_rad").get<double>();
    const auto coefficients = need("coefficients").get<std::array<std::vector<double>, 3>>();
    try {
      p.spline = FlatOutputSpline(need("t0_s").get<double>(), need("segment_s").get<double>(),
                                  need("segments").get<int>(), coefficients);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(origin + ": " + e.what());
    }
    p.release_time_s = need("release_time_s").get<double>();
    p.object_mass_kg = need("object_mass_kg").get<double>();
    p.z_ground_m = need("z_ground_m").get<double>();
    p.planned_distance_past_ee_m = need("planned_distance_past_ee_m").get<double>();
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
