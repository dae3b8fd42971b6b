#pragma once
/// @file
/// The protocol floor of `aerocosim bench`: the same run, tick protocol and message sizes,
/// with components that do no math. With AEROCOSIM_PROTOCOL_FLOOR=<log.lcm of a real run of
/// the scenario> in the environment (benchmarks only; the launcher's children inherit it), the
/// plant integrates nothing and the sensor and controller compute nothing: at each of its ticks
/// a component republishes the bytes it published at that tick in the log (restamped with this
/// run's id and sequence numbers), so every barrier, resend history, log write and decode is as
/// in the real run.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cosim/bus.h"

namespace aerocosim {

class RecordedOutputs {
 public:
  /// What `participant` published in the log: the plant its PLANT_STATE, the others the
  /// channels their DONE_<NAME> lists (protocol messages aside). nullptr if the variable is
  /// unset; throws naming the file if it cannot be read.
  static std::unique_ptr<RecordedOutputs> fromEnvironment(const std::string& participant);
  RecordedOutputs(const std::string& log_path, const std::string& participant);

  /// Republishes the messages recorded at `tick`, in log order.
  void publishAt(int64_t tick, int64_t sim_time_ns, Publisher& out) const;
  std::size_t messages() const { return messages_.size(); }

 private:
  struct Recorded {
    int64_t tick;
    std::string channel;
    std::string bytes;
  };
  std::vector<Recorded> messages_;  ///< in tick order
};

}  // namespace aerocosim
