#pragma once
/// @file
/// A run's messages as JSON for the tools people already use (MCAP export, the Foxglove bridge):
/// every aerocosim message through the generic decode of its .lcm definition
/// (cosim/lcm_type_catalog.h), with a JSON Schema per channel; PLANT_STATE's arrays named by the
/// run's RUN_META (q.x_m, v.theta12_dot, u_applied.u_t, ...), its schema giving each its unit.

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "aerocosim/run_meta_t.hpp"

#include "cosim/lcm_type_catalog.h"

namespace aerocosim {

struct JsonMessage {
  const LcmType* type = nullptr;
  std::string schema_name;  ///< "aerocosim.tick_t"; PLANT_STATE's names the vehicle and case
  nlohmann::json value;
  int64_t sim_time_ns = 0, tick = 0, seq = 0, run_id = 0;  ///< from its header
};

class MessageJson {
 public:
  /// The run whose RUN_META names PLANT_STATE's entries (nullopt: arrays stay arrays).
  void setRunMeta(const std::optional<run_meta_t>& meta) { meta_ = meta; }
  const std::optional<run_meta_t>& runMeta() const { return meta_; }
  /// The message as JSON; nullopt for bytes of no aerocosim type, or that are not one whole message.
  std::optional<JsonMessage> translate(const std::string& channel, const void* data, std::size_t size) const;
  /// The JSON Schema of the messages translate() gives for `m`'s channel, as text.
  std::string schemaText(const std::string& channel, const JsonMessage& m) const;

 private:
  bool named(const std::string& channel, const LcmType& type) const;
  std::optional<run_meta_t> meta_;
};

/// JSON as text, any byte that is not UTF-8 replaced (a logged string is not trusted).
std::string jsonText(const nlohmann::json& j);

}  // namespace aerocosim
