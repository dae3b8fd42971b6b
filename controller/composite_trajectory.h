#pragma once
/// @file
/// Composite reference of the flat outputs y = [x_m z_m theta12]: a start point, rest-to-rest
/// moves (9th-order polynomials, zero derivatives up to the 4th at both ends) and sines
/// faded in and out with the same polynomial. Evaluated on jets, so every derivative the
/// outer loop (98) needs (up to y^(4)) is exact and analytic.

#include <array>
#include <vector>

#include "cosim/scenario.h"
#include "models/math/jet.h"

namespace aerocosim {

/// y and its derivatives at one time: d[j][i] = d^j y_i / dt^j, j = 0..4.
struct FlatOutputReference {
  std::array<std::array<double, 3>, 5> d{};
};

class CompositeTrajectory {
 public:
  explicit CompositeTrajectory(const TrajectoryConfig& config);
  FlatOutputReference at(double t) const;
  /// The jets themselves (for the flatness maps and tests).
  std::array<Jet<4>, 3> jets(double t) const;

 private:
  struct Move {
    int output;
    double t0, t1, delta;
  };
  struct Sine {
    int output;
    double t0, t1, amplitude, omega, fade;
  };
  Eigen::Vector3d start_;
  std::vector<Move> moves_;
  std::vector<Sine> sines_;
};

/// The rest-to-rest polynomial s(tau) = tau^5 (126 - 420 tau + 540 tau^2 - 315 tau^3 + 70 tau^4),
/// s(0) = 0, s(1) = 1, derivatives 1..4 zero at both ends; constant outside [0, 1].
Jet<4> smoothStep(const Jet<4>& tau);

/// Index of a flat output name: x_m 0, z_m 1, theta12 2.
int flatOutputIndex(const std::string& name);

}  // namespace aerocosim
