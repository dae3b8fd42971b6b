#include "tools/interchange/message_json.h"

#include <vector>

#include "cosim/bus.h"
#include "cosim/channels.h"
#include "tools/analysis/log_analysis.h"  // withoutUnit

namespace aerocosim {
namespace {

/// PLANT_STATE's arrays and the RUN_META list that names their entries.
struct NamedArray {
  const char* field;
  std::vector<std::string> run_meta_t::*names;
};
const NamedArray kNamedArrays[] = {
    {"q", &run_meta_t::q_names},
    {"v", &run_meta_t::v_names},
    {"u_cmd", &run_meta_t::input_names},
    {"u_applied", &run_meta_t::input_names},
    {"saturated", &run_meta_t::input_names},
    {"input_power", &run_meta_t::input_names},
    {"work", &run_meta_t::input_names},
    {"extra", &run_meta_t::extra_names},
};

std::string unitOf(const std::string& name_with_unit) {
  const auto b = name_with_unit.find('[');
  const auto e = name_with_unit.find(']', b);
  return b == std::string::npos || e == std::string::npos ? "" : name_with_unit.substr(b + 1, e - b - 1);
}

/// Each array an object keyed by RUN_META's names, where the sizes agree; an array RUN_META
/// does not name stays one.
void nameArrays(const run_meta_t& meta, nlohmann::json& state) {
  for (const auto& a : kNamedArrays) {
    const auto& names = meta.*a.names;
    auto it = state.find(a.field);
    if (it == state.end() || !it->is_array() || it->size() != names.size()) continue;
    nlohmann::json named = nlohmann::json::object();
    for (std::size_t i = 0; i < names.size(); ++i) named[withoutUnit(names[i])] = (*it)[i];
    *it = std::move(named);
  }
}

void nameArraysInSchema(const run_meta_t& meta, nlohmann::json& schema) {
  for (const auto& a : kNamedArrays) {
    const auto& names = meta.*a.names;
    auto& p = schema["properties"][a.field];
    const nlohmann::json items = p.value("items", nlohmann::json::object());
    const std::string about = p.value("description", "");
    nlohmann::json props = nlohmann::json::object();
    for (const auto& n : names) {
      nlohmann::json e = items;
      const std::string unit = unitOf(n);
      e["description"] = n + (about.empty() ? "" : ": " + about);
      if (!unit.empty()) e["unit"] = unit;
      props[withoutUnit(n)] = e;
    }
    p = {{"type", "object"}, {"properties", props}};
    if (!about.empty()) p["description"] = about;
  }
}

}  // namespace

std::string jsonText(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool MessageJson::named(const std::string& channel, const LcmType& type) const {
  return meta_ && channel == channels::kPlantState && type.name == "plant_state_t";
}

std::optional<JsonMessage> MessageJson::translate(const std::string& channel, const void* data,
                                                  std::size_t size) const {
  const LcmTypeCatalog& catalog = LcmTypeCatalog::aerocosim();
  JsonMessage m;
  m.type = catalog.typeOf(data, size);
  if (!m.type) return std::nullopt;
  auto value = catalog.toJson(*m.type, data, size);
  RawHeader h;
  if (!value || !peekHeader(data, size, h)) return std::nullopt;
  m.value = std::move(*value);
  m.sim_time_ns = h.sim_time_ns;
  m.tick = h.tick;
  m.seq = h.seq;
  m.run_id = h.run_id;
  m.schema_name = "aerocosim." + m.type->name;
  if (named(channel, *m.type)) {
    nameArrays(*meta_, m.value);
    m.schema_name += " (" + meta_->vehicle + " " + meta_->case_name + ")";
  }
  return m;
}

std::string MessageJson::schemaText(const std::string& channel, const JsonMessage& m) const {
  nlohmann::json s = LcmTypeCatalog::aerocosim().jsonSchema(*m.type);
  if (named(channel, *m.type)) nameArraysInSchema(*meta_, s);
  return jsonText(s);
}

}  // namespace aerocosim
