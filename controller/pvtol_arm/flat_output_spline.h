#pragma once
/// @file
/// A flat-output trajectory y = [x_m z_m theta12] as uniform B-splines of degree 7 (C^6 at the
/// knots, so every law's outer loop, which needs y^(4) or y^(6), gets a continuous reference):
///   y_i(t) = sum_k c_i[s + k] N_k((t - t0)/h - s),  s = the segment of t, k = 0..7,
/// with N_k the uniform basis polynomials on one segment. The throw planner optimises the
/// coefficients c; the controller follows the plan through the same evaluation on jets, so
/// every derivative it uses is the planner's, exact. Before t0 and after the last knot the
/// outputs hold their end values (the planner makes both ends rest points).

#include <array>
#include <vector>

#include "controller/pvtol_arm/composite_trajectory.h"

namespace aerocosim::pvtol_arm {

class FlatOutputSpline {
 public:
  static constexpr int kDegree = 7;

  /// coefficients[i]: segments + kDegree numbers for output i.
  FlatOutputSpline(double t0, double segment_s, int segments, std::array<std::vector<double>, 3> coefficients);

  double t0() const { return t0_; }
  double t1() const { return t0_ + segment_s_ * segments_; }
  double segmentLength() const { return segment_s_; }
  int segments() const { return segments_; }
  static int coefficientCount(int segments) { return segments + kDegree; }
  const std::array<std::vector<double>, 3>& coefficients() const { return c_; }

  /// Jets of the three outputs at t (order kTrajectoryOrder), and y with its derivatives.
  std::array<TrajectoryJet, 3> jets(double t) const;
  FlatOutputReference at(double t) const;

  /// Where t falls: the segment s (its coefficients are s .. s + kDegree) and the basis
  /// weights of its derivatives: w[r][k] = d^r/dt^r N_k at t, r = 0..max_order (<= 6; the
  /// rows above max_order are left 0).
  struct Basis {
    int segment = 0;
    std::array<std::array<double, kDegree + 1>, kTrajectoryOrder + 1> w{};
  };
  Basis basis(double t, int max_order) const;

 private:
  /// The segment and local coordinate u in [0, 1] of t, clamped to the spline's span.
  void locate(double t, int& segment, double& u) const;

  double t0_, segment_s_;
  int segments_;
  std::array<std::vector<double>, 3> c_;
};

/// poly[k][j]: coefficient of u^j in the uniform B-spline basis polynomial N_k(u), u in [0, 1]
/// (Cox-de Boor on integer knots; sum_k N_k = 1).
const std::array<std::array<double, FlatOutputSpline::kDegree + 1>, FlatOutputSpline::kDegree + 1>&
uniformBsplineBasis();

}  // namespace aerocosim::pvtol_arm
