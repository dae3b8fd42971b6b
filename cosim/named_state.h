#pragma once
/// @file
/// What a person watching the bus reads (lcm-spy, any LCM tool): the vehicle's state, its
/// inputs as applied and its errors as one typed message with named fields (a vehicle's
/// `<vehicle>_state_t` in lcmtypes/), which the plant host publishes every plant_hz / named_hz
/// ticks (`aerocosim run --named-hz`, 50 Hz by default, off in sweeps). The message's fields
/// are named as `aerocosim export`'s columns: each is filled from the vehicle's LogTabulator
/// row of that name (the same numbers the export writes), or from the input of that name as
/// applied, or `energy`; a field the run does not have is NaN. No code per field: the .lcm
/// definition (cosim/lcm_type_catalog.h) says which fields, in which order.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aerocosim/plant_state_t.hpp"

#include "cosim/lcm_type_catalog.h"
#include "cosim/log_tabulator.h"

namespace aerocosim {

class Publisher;
struct Scenario;

class NamedState {
 public:
  /// `type`: an aerocosim type of the header and numbers only (double, float, integers);
  /// throws std::logic_error if it is none (a build error of the vehicle's package).
  NamedState(const Scenario& scenario, std::string channel, const std::string& type);
  ~NamedState();
  const std::string& channel() const { return channel_; }
  /// A message of the run the drawing of the errors needs (references, set-points, events).
  void onMessage(const std::string& channel, const void* data, int size);
  /// The same, decoded (an Inbox handler's, the plant's own events): encoded again for the tabulator.
  template <typename Msg>
  void onDecoded(const std::string& channel, const Msg& m) {
    const int size = m.getEncodedSize();
    decoded_.resize(static_cast<std::size_t>(size));
    if (m.encode(decoded_.data(), 0, size) == size) onMessage(channel, decoded_.data(), size);
  }
  /// Every truth state, in order: the tabulator follows the run (a throw's release is seen at
  /// its tick), whether or not this state is published.
  void observe(const plant_state_t& truth);
  /// The message of the state observed last, published on channel().
  void publish(const plant_state_t& truth, Publisher& out);
  /// The message's bytes for the state observed last (its header zero): what publish() sends.
  const std::vector<uint8_t>& encode(const plant_state_t& truth);

 private:
  struct Source {
    enum Kind { Nan, Column, Input, Energy } kind = Nan;
    int index = 0;
  };
  std::string channel_;
  const LcmType* type_;
  std::unique_ptr<LogTabulator> tabulator_;
  std::vector<Source> sources_;  ///< one per field after the header
  std::vector<double> row_;
  std::vector<uint8_t> bytes_, decoded_;
};

/// A vehicle's named state whose errors need one channel of the run (its reference or set-point,
/// of type Msg): subscribed on `inbox` and fed to it. The plant owns both the inbox and the
/// state, so the state outlives every call of the handler.
template <typename Msg, typename InboxT>
std::unique_ptr<NamedState> namedStateHearing(const Scenario& s, InboxT& inbox, const std::string& channel,
                                              const std::string& type, const std::string& heard) {
  auto named = std::make_unique<NamedState>(s, channel, type);
  NamedState* n = named.get();
  inbox.template on<Msg>(heard, [n, heard](const Msg& m) { n->onDecoded(heard, m); });
  return named;
}

}  // namespace aerocosim
