#pragma once
/// @file
/// Outer loop (98) of the DFL controllers, with the integral term of Sec. VIII-A:
///   v = y_d^(4) + K1 e + K2 e' + K3 e'' + K4 e''' + Ki int(e),  e = y_d - y.
/// With y^(4) = v the error obeys e^(5) + K4 e^(4) + K3 e''' + K2 e'' + K1 e' + Ki e = 0;
/// the gains place every root at -p (binomial coefficients of (s + p)^5, or (s + p)^4
/// without the integral).

#include <array>

#include "cosim/scenario.h"

namespace aerocosim {

struct ChannelLoop {
  std::array<double, 4> K{};  ///< K1..K4 on e, e', e'', e'''
  double Ki = 0.0;
};

ChannelLoop placePoles(const ChannelGains& g);

/// v for one channel; e[j] = y_d^(j) - y^(j), j = 0..3.
inline double outerLoop(const ChannelLoop& c, double yd4, const std::array<double, 4>& e, double integral_e) {
  return yd4 + c.K[0] * e[0] + c.K[1] * e[1] + c.K[2] * e[2] + c.K[3] * e[3] + c.Ki * integral_e;
}

}  // namespace aerocosim
