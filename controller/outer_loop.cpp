#include "controller/outer_loop.h"

#include <cmath>

namespace aerocosim {

ChannelLoop placePoles(const ChannelGains& g) {
  const double p = g.pole_radps;
  ChannelLoop c;
  if (g.integral) {  // (s+p)^5 = s^5 + 5p s^4 + 10p^2 s^3 + 10p^3 s^2 + 5p^4 s + p^5
    c.K = {5 * std::pow(p, 4), 10 * std::pow(p, 3), 10 * p * p, 5 * p};
    c.Ki = std::pow(p, 5);
  } else {  // (s+p)^4 = s^4 + 4p s^3 + 6p^2 s^2 + 4p^3 s + p^4
    c.K = {std::pow(p, 4), 4 * std::pow(p, 3), 6 * p * p, 4 * p};
  }
  return c;
}

}  // namespace aerocosim
