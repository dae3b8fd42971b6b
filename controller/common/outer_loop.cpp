#include "controller/common/outer_loop.h"

#include <cmath>
#include <stdexcept>

namespace aerocosim {
namespace {

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

}  // namespace

ChannelLoop placePoles(const ChannelGains& g, int r) {
  if (r < 1 || r > kMaxRelativeDegree) throw std::invalid_argument("relative degree out of range");
  const double p = g.pole_radps;
  ChannelLoop c;
  c.order = r;
  const int n = g.integral ? r + 1 : r;  // degree of the closed-loop error polynomial
  const int shift = g.integral ? 1 : 0;  // with the integral, K_j multiplies s^(j+1)
  for (int j = 0; j < r; ++j) c.K[j] = binomial(n, j + shift) * std::pow(p, n - j - shift);
  c.Ki = g.integral ? std::pow(p, n) : 0.0;
  return c;
}

}  // namespace aerocosim
