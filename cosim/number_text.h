#pragma once
/// @file
/// Numbers as text in their shortest round-trip form: the fewest digits that read back as
/// exactly the same double ("0.2", not "0.20000000000000001"), for every file we write.

#include <charconv>
#include <cmath>
#include <string>

namespace aerocosim {

/// "nan", "inf", "-inf" for the non-finite.
inline std::string shortestNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, r.ptr);
}

}  // namespace aerocosim
