#include "cosim/named_state.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "cosim/bus.h"
#include "cosim/scenario.h"
#include "cosim/vehicle.h"

namespace aerocosim {
namespace {

/// Big-endian, as LCM encodes.
template <typename T>
void put(std::vector<uint8_t>& out, T value) {
  uint8_t raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(raw[sizeof(T) - 1 - i]);
}

std::string withoutUnit(const std::string& name) { return name.substr(0, name.find('[')); }

}  // namespace

NamedState::NamedState(const Scenario& scenario, std::string channel, const std::string& type)
    : channel_(std::move(channel)), type_(LcmTypeCatalog::aerocosim().byName(type)) {
  if (!type_ || type_->fields.empty() || type_->fields[0].type != "header_t")
    throw std::logic_error("NamedState: " + type + " is no aerocosim type led by a header_t");
  tabulator_ = scenario.vehiclePackage().makeTabulator(scenario);
  const auto columns = tabulator_->columns();
  row_.assign(columns.size(), 0.0);
  std::vector<std::string> inputs;
  for (const auto& n : scenario.vehiclePackage().makePlant(scenario)->inputNames()) inputs.push_back(withoutUnit(n));
  for (std::size_t f = 1; f < type_->fields.size(); ++f) {
    const LcmField& field = type_->fields[f];
    if (!field.dims.empty() || (field.type != "double" && field.type != "float" && field.type != "int8_t" &&
                                field.type != "int16_t" && field.type != "int32_t" && field.type != "int64_t"))
      throw std::logic_error("NamedState: " + type + "." + field.name + " is not a number");
    Source s;
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c].name == field.name) s = {Source::Column, static_cast<int>(c)};
    for (std::size_t i = 0; i < inputs.size() && s.kind == Source::Nan; ++i)
      if (inputs[i] == field.name) s = {Source::Input, static_cast<int>(i)};
    if (field.name == "energy") s = {Source::Energy, 0};
    sources_.push_back(s);
  }
}

NamedState::~NamedState() = default;

void NamedState::onMessage(const std::string& channel, const void* data, int size) {
  tabulator_->onMessage(channel, data, size);
}

void NamedState::observe(const plant_state_t& truth) { tabulator_->fillRow(truth, row_.data()); }

const std::vector<uint8_t>& NamedState::encode(const plant_state_t& truth) {
  bytes_.clear();
  put<int64_t>(bytes_, type_->hash);
  for (int i = 0; i < 4; ++i) put<int64_t>(bytes_, 0);  // the header: Publisher::publishEncoded stamps it
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t f = 0; f < sources_.size(); ++f) {
    const Source& s = sources_[f];
    double v = nan;
    if (s.kind == Source::Column)
      v = row_[static_cast<std::size_t>(s.index)];
    else if (s.kind == Source::Input && s.index < static_cast<int>(truth.u_applied.size()))
      v = truth.u_applied[static_cast<std::size_t>(s.index)];
    else if (s.kind == Source::Energy)
      v = truth.energy;
    const std::string& t = type_->fields[f + 1].type;
    const auto whole = [&](double x) { return std::isfinite(x) ? std::llround(x) : 0LL; };
    if (t == "double")
      put<double>(bytes_, v);
    else if (t == "float")
      put<float>(bytes_, static_cast<float>(v));
    else if (t == "int8_t")
      put<int8_t>(bytes_, static_cast<int8_t>(whole(v)));
    else if (t == "int16_t")
      put<int16_t>(bytes_, static_cast<int16_t>(whole(v)));
    else if (t == "int32_t")
      put<int32_t>(bytes_, static_cast<int32_t>(whole(v)));
    else
      put<int64_t>(bytes_, static_cast<int64_t>(whole(v)));
  }
  return bytes_;
}

void NamedState::publish(const plant_state_t& truth, Publisher& out) {
  const std::vector<uint8_t>& bytes = encode(truth);
  out.publishEncoded(channel_, bytes.data(), bytes.size(), truth.header.tick, truth.header.sim_time_ns);
}

}  // namespace aerocosim
