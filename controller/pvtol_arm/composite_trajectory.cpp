#include "controller/pvtol_arm/composite_trajectory.h"

#include <cmath>
#include <stdexcept>

namespace aerocosim::pvtol_arm {

int flatOutputIndex(const std::string& name) {
  if (name == "x_m") return 0;
  if (name == "z_m") return 1;
  if (name == "theta12") return 2;
  throw std::invalid_argument("unknown flat output '" + name + "' (use x_m, z_m or theta12)");
}

namespace {

/// Coefficients of the smooth step of order n: S(x) = x^(n+1) sum_k C(n+k, k) C(2n+1, n-k) (-x)^k,
/// whose derivatives 1..n vanish at x = 0 and x = 1.
std::array<double, 2 * kTrajectoryOrder + 2> smoothStepCoefficients() {
  auto binom = [](int n, int k) {
    double b = 1.0;
    for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
    return b;
  };
  const int n = kTrajectoryOrder;
  std::array<double, 2 * kTrajectoryOrder + 2> c{};
  for (int k = 0; k <= n; ++k) c[n + 1 + k] = binom(n + k, k) * binom(2 * n + 1, n - k) * (k % 2 ? -1.0 : 1.0);
  return c;
}

}  // namespace

TrajectoryJet smoothStep(const TrajectoryJet& tau) {
  static const auto coeffs = smoothStepCoefficients();
  if (tau.value() <= 0.0) return TrajectoryJet(0.0);
  if (tau.value() >= 1.0) return TrajectoryJet(1.0);
  TrajectoryJet acc(0.0);  // Horner
  for (int k = static_cast<int>(coeffs.size()) - 1; k >= 0; --k) acc = acc * tau + TrajectoryJet(coeffs[k]);
  return acc;
}

CompositeTrajectory::CompositeTrajectory(const TrajectoryConfig& c) : start_(c.start) {
  for (const auto& m : c.moves) moves_.push_back({flatOutputIndex(m.output), m.t0_s, m.t1_s, m.delta});
  for (const auto& s : c.sines)
    sines_.push_back({flatOutputIndex(s.output), s.t0_s, s.t1_s, s.amplitude, 2.0 * M_PI * s.frequency_hz, s.fade_s});
}

std::array<TrajectoryJet, 3> CompositeTrajectory::jets(double t) const {
  const TrajectoryJet time = TrajectoryJet::variable(t, 1.0);
  std::array<TrajectoryJet, 3> y{TrajectoryJet(start_[0]), TrajectoryJet(start_[1]), TrajectoryJet(start_[2])};
  for (const auto& m : moves_) y[m.output] += m.delta * smoothStep((time - m.t0) / (m.t1 - m.t0));
  for (const auto& s : sines_) {
    if (t <= s.t0 || t >= s.t1) continue;
    const TrajectoryJet window = smoothStep((time - s.t0) / s.fade) * smoothStep((s.t1 - time) / s.fade);
    y[s.output] += s.amplitude * window * sin(s.omega * (time - s.t0));
  }
  return y;
}

FlatOutputReference CompositeTrajectory::at(double t) const {
  const auto y = jets(t);
  FlatOutputReference r;
  for (int j = 0; j <= kTrajectoryOrder; ++j)
    for (int i = 0; i < 3; ++i) r.d[j][i] = y[i].derivative(j);
  return r;
}

}  // namespace aerocosim::pvtol_arm
