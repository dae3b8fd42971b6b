// A reference sample with four derivatives, evaluated later by its Taylor polynomial: exact for
// a quartic (the polynomial is the quartic), the sample itself at its own time.
#include <cmath>

#include <gtest/gtest.h>

#include "cosim/reference_sample.h"

namespace aerocosim {
namespace {

TEST(ReferenceSample, IsExactForAQuarticAndTheSampleAtItsOwnTime) {
  // y(t) = 1 + 2 (t - 0.5) - 3 (t - 0.5)^2 + 0.5 (t - 0.5)^3 + 4 (t - 0.5)^4, sampled at t = 0.5 s.
  const auto y = [](double t) {
    const double h = t - 0.5;
    return 1 + 2 * h - 3 * h * h + 0.5 * h * h * h + 4 * h * h * h * h;
  };
  const auto y_dot = [](double t) {
    const double h = t - 0.5;
    return 2 - 6 * h + 1.5 * h * h + 16 * h * h * h;
  };
  reference_t r{};
  r.header.sim_time_ns = 500'000'000;
  r.center_of_mass = 1;
  r.y[1] = 1, r.y_d1[1] = 2, r.y_d2[1] = -6, r.y_d3[1] = 3, r.y_d4[1] = 96;
  ReferenceSample s;
  EXPECT_FALSE(s.valid());
  s.set(r);
  EXPECT_TRUE(s.valid() && s.centerOfMass());
  EXPECT_EQ(s.at(1, 500'000'000), 1.0);
  EXPECT_EQ(s.rateAt(1, 500'000'000), 2.0);
  for (const int64_t t_ns : {500'001'000LL, 501'000'000LL, 520'000'000LL, 900'000'000LL}) {
    const double t = static_cast<double>(t_ns) * 1e-9;
    EXPECT_NEAR(s.at(1, t_ns), y(t), 1e-13) << t;
    EXPECT_NEAR(s.rateAt(1, t_ns), y_dot(t), 1e-12) << t;
  }
  EXPECT_EQ(s.at(0, 700'000'000), 0.0) << "an entry whose derivatives are zero stays where it is";
}

}  // namespace
}  // namespace aerocosim
