#include "controller/planar_quadrotor/reference.h"

#include <stdexcept>
#include <string>

namespace aerocosim::planar_quadrotor {
namespace {

constexpr int kFlatDerivatives = 5;  // derivatives that vanish at both ends of a move

/// S(x) = x^(n+1) sum_k C(n+k, k) C(2n+1, n-k) (-x)^k: the polynomial of degree 2n+1 with
/// S(0) = 0, S(1) = 1 and derivatives 1..n zero at 0 and 1.
std::array<double, 2 * kFlatDerivatives + 2> restToRestCoefficients() {
  auto binom = [](int n, int k) {
    double b = 1.0;
    for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
    return b;
  };
  const int n = kFlatDerivatives;
  std::array<double, 2 * kFlatDerivatives + 2> c{};
  for (int k = 0; k <= n; ++k) c[n + 1 + k] = binom(n + k, k) * binom(2 * n + 1, n - k) * (k % 2 ? -1.0 : 1.0);
  return c;
}

}  // namespace

ReferenceJet restToRest(const ReferenceJet& tau) {
  static const auto coeffs = restToRestCoefficients();
  if (tau.value() <= 0.0) return ReferenceJet(0.0);
  if (tau.value() >= 1.0) return ReferenceJet(1.0);
  ReferenceJet acc(0.0);  // Horner
  for (int k = static_cast<int>(coeffs.size()) - 1; k >= 0; --k) acc = acc * tau + ReferenceJet(coeffs[k]);
  return acc;
}

Reference::Reference(const Eigen::Vector2d& start, std::vector<Move> moves) : start_(start), moves_(std::move(moves)) {
  for (std::size_t i = 0; i < moves_.size(); ++i) {
    if (moves_[i].output != 0 && moves_[i].output != 1)
      throw std::invalid_argument("move " + std::to_string(i) + ": output must be 0 (x) or 1 (z)");
    if (!(moves_[i].t1_s > moves_[i].t0_s))
      throw std::invalid_argument("move " + std::to_string(i) + ": t1_s must be after t0_s");
  }
}

std::array<ReferenceJet, 2> Reference::jets(double t) const {
  const ReferenceJet time = ReferenceJet::variable(t, 1.0);
  std::array<ReferenceJet, 2> y{ReferenceJet(start_[0]), ReferenceJet(start_[1])};
  for (const Move& m : moves_) y[m.output] += m.delta * restToRest((time - m.t0_s) / (m.t1_s - m.t0_s));
  return y;
}

FlatReference Reference::at(double t) const {
  const auto y = jets(t);
  FlatReference r;
  for (int j = 0; j <= kReferenceOrder; ++j) r.d[j] = Eigen::Vector2d(y[0].derivative(j), y[1].derivative(j));
  return r;
}

}  // namespace aerocosim::planar_quadrotor
