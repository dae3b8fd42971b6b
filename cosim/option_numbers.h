#pragma once
/// @file
/// Numbers given on a command line (`--q 0,0,0.1,0`, `--ke 8`): the count asked for and finite,
/// or a std::invalid_argument that names the option (commands exit 2 for it). A NaN or an
/// infinity is no input a model can answer for.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace aerocosim {

/// `value` of --option, which must be finite.
inline double finiteOption(double value, const std::string& option) {
  if (!std::isfinite(value))
    throw std::invalid_argument("--" + option + ": " + std::to_string(value) + " is not a finite number");
  return value;
}

/// The n comma-separated values of --option (`what` says what they are, e.g. "x,z in m").
inline Eigen::VectorXd finiteVectorOption(const std::vector<double>& v, std::size_t n, const std::string& option,
                                          const std::string& what) {
  if (v.size() != n)
    throw std::invalid_argument("--" + option + " needs " + std::to_string(n) + " comma-separated values (" + what +
                                "), got " + std::to_string(v.size()));
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument("--" + option + ": value " + std::to_string(i + 1) + " (" + std::to_string(v[i]) +
                                  ") is not a finite number (" + what + ")");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(n));
}

}  // namespace aerocosim
