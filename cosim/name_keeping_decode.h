#pragma once
/// @file
/// Decodes of the lockstep's messages that list channel names (tick_t, done_t) into a reused
/// message, keeping each name it already holds when the bytes carry the same one. A barrier
/// lists the same fifteen or so names tick after tick, and every participant decodes every
/// tick: assigning them again was most of a tick's decode. Each is lcm-gen's decode step by
/// step (same checks, same fields written in the same order, same return value), except that
/// an equal name is compared instead of assigned: the message ends the same.

#include "aerocosim/done_t.hpp"
#include "aerocosim/tick_t.hpp"

namespace aerocosim {

/// What Msg::decode(data, 0, size) returns (bytes read, or < 0), leaving the message as it does.
int decodeKeepingNames(tick_t& t, const void* data, int size);
int decodeKeepingNames(done_t& d, const void* data, int size);

/// Every other type: its own decode.
template <typename Msg>
int decodeKeepingNames(Msg& m, const void* data, int size) {
  return m.decode(data, 0, size);
}

}  // namespace aerocosim
