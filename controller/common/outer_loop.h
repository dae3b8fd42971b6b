#pragma once
/// @file
/// Outer loop (98) of the DFL controllers, generalised to a channel of relative degree r,
/// with the integral term of Sec. VIII-A:
///   v = y_d^(r) + K_0 e + K_1 e' + ... + K_{r-1} e^(r-1) + Ki int(e),   e = y_d - y.
/// With y^(r) = v the error obeys e^(r+1) + K_{r-1} e^(r) + ... + K_0 e' + Ki e = 0; the
/// gains put every root at -p: the binomial coefficients of (s + p)^(r+1), or (s + p)^r
/// without the integral. (RC, r = 4: K = 5p^4, 10p^3, 10p^2, 5p and Ki = p^5.)

#include <array>

namespace aerocosim {

constexpr int kMaxRelativeDegree = 6;

/// Outer loop (98) of one flat output: every root of the error polynomial at -pole_radps
/// (its degree is the channel's relative degree, +1 with the integral).
struct ChannelGains {
  double pole_radps = 5.0;  ///< all closed-loop poles placed at -pole_radps
  bool integral = true;     ///< add the integral term of Sec. VIII-A (5 poles instead of 4)
};

struct ChannelLoop {
  int order = 4;                               ///< relative degree r of the channel
  std::array<double, kMaxRelativeDegree> K{};  ///< K_0..K_{r-1} on e, e', ...
  double Ki = 0.0;
};

ChannelLoop placePoles(const ChannelGains& g, int relative_degree);

/// v for one channel; e[j] = y_d^(j) - y^(j), j < order.
inline double outerLoop(const ChannelLoop& c, double yd_r, const std::array<double, kMaxRelativeDegree>& e,
                        double integral_e) {
  double v = yd_r + c.Ki * integral_e;
  for (int j = 0; j < c.order; ++j) v += c.K[j] * e[j];
  return v;
}

}  // namespace aerocosim
