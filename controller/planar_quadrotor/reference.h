#pragma once
/// @file
/// The planar quadrotor's reference of its flat outputs y = (x, z): a start point and
/// rest-to-rest moves of either output, each a polynomial of degree 11 whose derivatives 1..5
/// vanish at both ends. The law needs y^(4) continuous (its outer loop feeds it forward); one
/// order more keeps the rate of the torque continuous too. Evaluated on jets, so every
/// derivative is exact.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "models/math/jet.h"

namespace aerocosim::planar_quadrotor {

constexpr int kReferenceOrder = 6;
using ReferenceJet = Jet<kReferenceOrder>;

/// A rest-to-rest move of one flat output.
struct Move {
  int output = 0;  ///< 0: x, 1: z
  double t0_s = 0.0;
  double t1_s = 1.0;
  double delta = 0.0;  ///< [m] change of the output over the move (z down)
};

/// y and its derivatives at one time: d[j] = d^j y / dt^j, j = 0..kReferenceOrder.
struct FlatReference {
  std::array<Eigen::Vector2d, kReferenceOrder + 1> d;
};

class Reference {
 public:
  /// Throws std::invalid_argument for a move of no output or with t1_s <= t0_s.
  Reference(const Eigen::Vector2d& start, std::vector<Move> moves);
  std::array<ReferenceJet, 2> jets(double t) const;
  FlatReference at(double t) const;

 private:
  Eigen::Vector2d start_;
  std::vector<Move> moves_;
};

/// The rest-to-rest polynomial: s(tau) = 0 for tau <= 0, 1 for tau >= 1, derivatives 1..5 zero
/// at both ends.
ReferenceJet restToRest(const ReferenceJet& tau);

}  // namespace aerocosim::planar_quadrotor
