#pragma once
/// @file
/// The vehicle as Foxglove's 3D panel draws it: a `foxglove.SceneUpdate` (JSON) on channel
/// SCENE, built from the run's PLANT_STATE by its vehicle package (the segments of
/// LogTabulator::sketch, the report's stroboscopic sketch and `aerocosim animate`'s frames) as
/// line lists in a world frame with z up: the PVTOL's body, link and a thrown object; the omni
/// MAV's base and propeller axes, in the plane the package draws (y = 0).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/run_meta_t.hpp"

#include "cosim/log_tabulator.h"
#include "cosim/scenario.h"

namespace aerocosim {

class SceneJson {
 public:
  static constexpr const char* kChannel = "SCENE";
  static constexpr const char* kSchemaName = "foxglove.SceneUpdate";
  /// At most this often in sim time [ns]: a picture, not the 1 kHz state.
  static constexpr int64_t kPeriodNs = 20'000'000;

  /// A new run: its package will draw it. False (no scene for it) when its scenario does not
  /// parse in this build (another build's vehicle, a damaged RUN_META).
  bool setRunMeta(const run_meta_t& meta);
  /// Every message of the run but PLANT_STATE, for what the drawing needs (references, events).
  void onMessage(const std::string& channel, const void* data, std::size_t size);
  /// Every PLANT_STATE of the run, in order: the scene at its time, or nullopt when none is
  /// due yet (or there is no run).
  std::optional<nlohmann::json> onPlantState(const plant_state_t& state);
  /// The JSON Schema of the messages (the fields of foxglove.SceneUpdate that are sent).
  static std::string schemaText();

 private:
  std::unique_ptr<Scenario> scenario_;
  std::unique_ptr<LogTabulator> tabulator_;  ///< over *scenario_, declared after it
  LogTabulator::SketchPlane plane_{};
  std::vector<double> row_;
  int64_t next_ns_ = 0;
};

}  // namespace aerocosim
