#pragma once
/// @file
/// Composite reference of the flat outputs y = [x_m z_m theta12] (or [x_c z_c theta12]): a
/// start point, rest-to-rest moves (13th-order polynomials, zero derivatives up to the 6th
/// at both ends) and sines faded in and out with the same polynomial. The reference is C^6,
/// as the EG law needs (y^(6) in its outer loop; the others need C^4, see (98)), and it is
/// evaluated on jets, so every derivative is exact and analytic.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/math/jet.h"

namespace aerocosim::pvtol_arm {

/// A rest-to-rest move of one flat output, smooth to the 6th derivative.
struct TrajectoryMove {
  std::string output = "x_m";  ///< x_m, z_m or theta12
  double t0_s = 0.0;
  double t1_s = 1.0;
  double delta = 0.0;  ///< [m or rad] change of the output over the move
};

/// A sine on one flat output, faded in and out smoothly.
struct TrajectorySine {
  std::string output = "theta12";
  double t0_s = 0.0;
  double t1_s = 1.0;
  double amplitude = 0.0;  ///< [m or rad]
  double frequency_hz = 1.0;
  double fade_s = 0.5;
};

/// Composite trajectory of the flat outputs y = [x_m z_m theta12]: start + moves + sines.
struct TrajectoryConfig {
  Eigen::Vector3d start{0.0, -1.0, 0.0};
  std::vector<TrajectoryMove> moves;
  std::vector<TrajectorySine> sines;
};

constexpr int kTrajectoryOrder = 6;
using TrajectoryJet = Jet<kTrajectoryOrder>;

/// y and its derivatives at one time: d[j][i] = d^j y_i / dt^j, j = 0..6.
struct FlatOutputReference {
  std::array<std::array<double, 3>, kTrajectoryOrder + 1> d{};
};

class CompositeTrajectory {
 public:
  explicit CompositeTrajectory(const TrajectoryConfig& config);
  FlatOutputReference at(double t) const;
  /// The jets themselves (for the flatness maps and tests).
  std::array<TrajectoryJet, 3> jets(double t) const;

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

/// The rest-to-rest polynomial of degree 13: s(0) = 0, s(1) = 1, derivatives 1..6 zero at
/// both ends; constant outside [0, 1].
TrajectoryJet smoothStep(const TrajectoryJet& tau);

/// Index of a flat output name: x_m 0, z_m 1, theta12 2.
int flatOutputIndex(const std::string& name);

}  // namespace aerocosim::pvtol_arm
