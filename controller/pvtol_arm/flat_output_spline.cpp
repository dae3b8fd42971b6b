#include "controller/pvtol_arm/flat_output_spline.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aerocosim::pvtol_arm {

namespace {
constexpr int D = FlatOutputSpline::kDegree;
using Poly = std::array<double, D + 1>;  // coefficients of u^0 .. u^D

/// The basis on one segment from the recursion N_{i,d}(x) = (x - i)/d N_{i,d-1}(x) +
/// (i + d + 1 - x)/d N_{i+1,d-1}(x) with integer knots, restricted to x = D + u.
std::array<Poly, D + 1> computeBasis() {
  // n[i] = N_{i,d} on the interval [D, D + 1) as a polynomial in u, for i = 0 .. 2D.
  std::vector<Poly> n(2 * D + 1, Poly{});
  n[D][0] = 1.0;  // N_{i,0} is 1 on [i, i + 1) only
  for (int d = 1; d <= D; ++d) {
    std::vector<Poly> next(2 * D + 1, Poly{});
    for (int i = 0; i + d <= 2 * D; ++i) {
      // (x - i)/d = (D - i + u)/d;  (i + d + 1 - x)/d = (i + d + 1 - D - u)/d
      for (int j = 0; j <= D; ++j) {
        const double a = n[i][j], b = (i + 1 <= 2 * D) ? n[i + 1][j] : 0.0;
        next[i][j] += (D - i) * a / d + (i + d + 1 - D) * b / d;
        if (j + 1 <= D) next[i][j + 1] += a / d - b / d;
      }
    }
    n = next;
  }
  std::array<Poly, D + 1> basis{};
  for (int k = 0; k <= D; ++k) basis[k] = n[k];
  return basis;
}
}  // namespace

const std::array<std::array<double, D + 1>, D + 1>& uniformBsplineBasis() {
  static const std::array<Poly, D + 1> basis = computeBasis();
  return basis;
}

FlatOutputSpline::FlatOutputSpline(double t0, double segment_s, int segments,
                                   std::array<std::vector<double>, 3> coefficients)
    : t0_(t0), segment_s_(segment_s), segments_(segments), c_(std::move(coefficients)) {
  if (!(segment_s > 0.0) || segments < 1)
    throw std::invalid_argument("flat-output spline: segment length must be > 0 and segments >= 1");
  for (const auto& c : c_)
    if (static_cast<int>(c.size()) != coefficientCount(segments))
      throw std::invalid_argument("flat-output spline: " + std::to_string(c.size()) + " coefficients, expected " +
                                  std::to_string(coefficientCount(segments)) + " (segments + 7)");
}

void FlatOutputSpline::locate(double t, int& segment, double& u) const {
  const double x = (t - t0_) / segment_s_;
  if (x <= 0.0) {
    segment = 0;
    u = 0.0;
  } else if (x >= segments_) {
    segment = segments_ - 1;
    u = 1.0;
  } else {
    segment = std::min(static_cast<int>(std::floor(x)), segments_ - 1);
    u = x - segment;
  }
}

std::array<TrajectoryJet, 3> FlatOutputSpline::jets(double t) const {
  int s;
  double u0;
  locate(t, s, u0);
  const bool inside = t > t0_ && t < t1();
  // u as a jet in time: du/dt = 1/h inside the span; outside it the outputs hold still.
  const TrajectoryJet u = TrajectoryJet::variable(u0, inside ? 1.0 / segment_s_ : 0.0);
  std::array<TrajectoryJet, D + 1> powers;
  powers[0] = TrajectoryJet(1.0);
  for (int j = 1; j <= D; ++j) powers[j] = powers[j - 1] * u;
  const auto& basis = uniformBsplineBasis();
  std::array<TrajectoryJet, D + 1> n;  // N_k(u(t)) as jets
  for (int k = 0; k <= D; ++k) {
    n[k] = TrajectoryJet(0.0);
    for (int j = 0; j <= D; ++j) n[k] += basis[k][j] * powers[j];
  }
  std::array<TrajectoryJet, 3> y;
  for (int i = 0; i < 3; ++i) {
    y[i] = TrajectoryJet(0.0);
    for (int k = 0; k <= D; ++k) y[i] += c_[i][s + k] * n[k];
  }
  return y;
}

FlatOutputReference FlatOutputSpline::at(double t) const {
  const auto y = jets(t);
  FlatOutputReference r;
  for (int j = 0; j <= kTrajectoryOrder; ++j)
    for (int i = 0; i < 3; ++i) r.d[j][i] = y[i].derivative(j);
  return r;
}

FlatOutputSpline::Basis FlatOutputSpline::basis(double t, int max_order) const {
  if (max_order < 0 || max_order > kTrajectoryOrder)
    throw std::invalid_argument("flat-output spline: basis derivatives up to order " + std::to_string(max_order) +
                                ", at most " + std::to_string(kTrajectoryOrder));
  Basis b;
  double u;
  locate(t, b.segment, u);
  const auto& poly = uniformBsplineBasis();
  for (int r = 0; r <= max_order; ++r) {
    const double h_r = std::pow(segment_s_, r);  // d/dt = (1/h) d/du
    for (int k = 0; k <= D; ++k) {
      // d^r/du^r of sum_j p_j u^j by Horner, with the falling factorials j (j-1) .. (j-r+1).
      double acc = 0.0;
      for (int j = D; j >= r; --j) {
        double falling = 1.0;
        for (int m = 0; m < r; ++m) falling *= (j - m);
        acc = acc * u + falling * poly[k][j];
      }
      b.w[r][k] = acc / h_r;
    }
  }
  return b;
}

}  // namespace aerocosim::pvtol_arm
