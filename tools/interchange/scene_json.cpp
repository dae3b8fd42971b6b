#include "tools/interchange/scene_json.h"

#include <array>

namespace aerocosim {
namespace {

// The sketch's parts: body, arm or link, end effector / propeller axis, a free body.
constexpr std::array<std::array<double, 3>, 4> kColours = {
    {{0.12, 0.31, 0.61}, {0.82, 0.41, 0.12}, {0.18, 0.55, 0.34}, {0.70, 0.13, 0.13}}};

nlohmann::json point(double x, double y, bool flip_y) { return {{"x", x}, {"y", 0.0}, {"z", flip_y ? -y : y}}; }

}  // namespace

bool SceneJson::setRunMeta(const run_meta_t& meta) {
  tabulator_.reset();
  scenario_.reset();
  try {
    scenario_ = std::make_unique<Scenario>(parseScenario(meta.scenario_yaml, "RUN_META of the run on the bus"));
    tabulator_ = scenario_->vehiclePackage().makeTabulator(*scenario_);
  } catch (const std::exception&) {
    tabulator_.reset();
    scenario_.reset();
    return false;
  }
  plane_ = tabulator_->sketchPlane();
  row_.assign(tabulator_->columns().size(), 0.0);
  next_ns_ = 0;
  return true;
}

void SceneJson::onMessage(const std::string& channel, const void* data, std::size_t size) {
  if (tabulator_) tabulator_->onMessage(channel, data, static_cast<int>(size));
}

std::optional<nlohmann::json> SceneJson::onPlantState(const plant_state_t& state) {
  if (!tabulator_) return std::nullopt;
  tabulator_->fillRow(state, row_.data());  // every state: the tabulator follows the run (a throw's release)
  if (state.header.sim_time_ns < next_ns_) return std::nullopt;
  next_ns_ = state.header.sim_time_ns + kPeriodNs;
  const auto segments = tabulator_->sketch(row_.data());
  nlohmann::json lines = nlohmann::json::array();
  for (std::size_t part = 0; part < kColours.size(); ++part) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& g : segments)
      if (static_cast<std::size_t>(g.part) == part) {
        points.push_back(point(g.x0, g.y0, plane_.flip_y));
        points.push_back(point(g.x1, g.y1, plane_.flip_y));
      }
    if (points.empty()) continue;
    const auto& c = kColours[part];
    lines.push_back(
        {{"type", 2},  // LINE_LIST: each pair of points a segment
         {"pose",
          {{"position", {{"x", 0}, {"y", 0}, {"z", 0}}}, {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}}}},
         {"thickness", 4},
         {"scale_invariant", true},  // pixels, whatever the zoom
         {"points", points},
         {"color", {{"r", c[0]}, {"g", c[1]}, {"b", c[2]}, {"a", 1}}},
         {"colors", nlohmann::json::array()},
         {"indices", nlohmann::json::array()}});
  }
  const int64_t t = state.header.sim_time_ns;
  const nlohmann::json stamp = {{"sec", t / 1'000'000'000}, {"nsec", t % 1'000'000'000}};
  return nlohmann::json{{"deletions", nlohmann::json::array()},
                        {"entities",
                         {{{"timestamp", stamp},
                           {"frame_id", "world"},
                           {"id", "vehicle"},
                           {"lifetime", {{"sec", 0}, {"nsec", 0}}},
                           {"frame_locked", false},
                           {"metadata", {{{"key", "sim_time_ns"}, {"value", std::to_string(t)}}}},
                           {"arrows", nlohmann::json::array()},
                           {"cubes", nlohmann::json::array()},
                           {"spheres", nlohmann::json::array()},
                           {"cylinders", nlohmann::json::array()},
                           {"lines", lines},
                           {"triangles", nlohmann::json::array()},
                           {"texts", nlohmann::json::array()},
                           {"models", nlohmann::json::array()}}}}};
}

std::string SceneJson::schemaText() {
  const nlohmann::json number = {{"type", "number"}};
  const nlohmann::json vec3 = {{"type", "object"}, {"properties", {{"x", number}, {"y", number}, {"z", number}}}};
  const nlohmann::json time = {{"type", "object"}, {"properties", {{"sec", number}, {"nsec", number}}}};
  const nlohmann::json colour = {{"type", "object"},
                                 {"properties", {{"r", number}, {"g", number}, {"b", number}, {"a", number}}}};
  const nlohmann::json line = {
      {"type", "object"},
      {"properties",
       {{"type", {{"type", "integer"}, {"description", "0 LINE_STRIP, 1 LINE_LOOP, 2 LINE_LIST"}}},
        {"pose", {{"type", "object"}}},
        {"thickness", number},
        {"scale_invariant", {{"type", "boolean"}}},
        {"points", {{"type", "array"}, {"items", vec3}}},
        {"color", colour},
        {"colors", {{"type", "array"}, {"items", colour}}},
        {"indices", {{"type", "array"}, {"items", {{"type", "integer"}}}}}}}};
  const nlohmann::json entity = {{"type", "object"},
                                 {"properties",
                                  {{"timestamp", time},
                                   {"frame_id", {{"type", "string"}}},
                                   {"id", {{"type", "string"}}},
                                   {"lifetime", time},
                                   {"frame_locked", {{"type", "boolean"}}},
                                   {"lines", {{"type", "array"}, {"items", line}}}}}};
  return nlohmann::json{
      {"title", kSchemaName},
      {"description", "the vehicle as its package draws it, for the 3D panel (world frame, z up)"},
      {"type", "object"},
      {"properties", {{"deletions", {{"type", "array"}}}, {"entities", {{"type", "array"}, {"items", entity}}}}}}
      .dump();
}

}  // namespace aerocosim
