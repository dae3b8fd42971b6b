#pragma once
/// @file
/// The aerocosim message types as written: each .lcm file's text and the fingerprint lcm-gen
/// gave the type (lcmtypes/CMakeLists.txt generates the table at configure time).

#include <cstdint>
#include <string>
#include <vector>

namespace aerocosim {

struct LcmTypeSource {
  std::string name;  ///< e.g. "plant_state_t"
  int64_t hash;      ///< its fingerprint, as it leads every encoded message
  std::string text;  ///< the .lcm file
};

const std::vector<LcmTypeSource>& lcmTypeSources();

}  // namespace aerocosim
