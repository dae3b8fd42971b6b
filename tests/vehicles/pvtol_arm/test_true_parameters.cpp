// Table IV deviations: drawn from the seed, within their bounds, off when disabled.
#include <cmath>

#include <gtest/gtest.h>

#include "vehicles/pvtol_arm/true_parameters.h"

namespace aerocosim::pvtol_arm {
namespace {

Scenario withDeviations(uint64_t seed, bool enabled = true) {
  Scenario s = parseScenario(std::string("vehicle:\n  type: pvtol_arm\n  case: EC\n  deviations:\n    enabled: ") +
                                 (enabled ? "true" : "false") + "\n    stiffness_pct: 5\n",
                             "test");
  s.seed = seed;
  return s;
}

TEST(TrueParameters, DrawnWithinTheTableIVBoundsFromTheSeed) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario s = withDeviations(seed);
    const Params& n = configOf(s).params;
    const Params t = trueParameters(s);
    auto within = [](double truth, double nominal, double pct) {
      return std::fabs(truth / nominal - 1.0) <= pct / 100.0;
    };
    EXPECT_TRUE(within(t.m1, n.m1, 2) && within(t.mm, n.mm, 2) && within(t.m2, n.m2, 2)) << seed;
    EXPECT_TRUE(within(t.J1, n.J1, 10) && within(t.J2, n.J2, 10) && within(t.Jm, n.Jm, 10)) << seed;
    EXPECT_TRUE(within(t.ke, n.ke, 5)) << seed;
    EXPECT_LE(std::fabs(t.d2.y() - n.d2.y()), 0.01) << seed;
    EXPECT_LE(std::fabs(t.dG.y() - n.dG.y()), 0.01) << seed;
    EXPECT_EQ(t.d2.x(), n.d2.x()) << "Table IV deviates d2 in z only";
    EXPECT_NE(t.m1, n.m1) << seed;
    const Params again = trueParameters(s);
    EXPECT_EQ(again.J1, t.J1) << "same seed, same draw";
  }
  EXPECT_NE(trueParameters(withDeviations(1)).J1, trueParameters(withDeviations(2)).J1);
}

TEST(TrueParameters, NominalWhenDisabled) {
  const Scenario s = withDeviations(3, false);
  const Params t = trueParameters(s);
  const Params& n = configOf(s).params;
  EXPECT_EQ(t.m1, n.m1);
  EXPECT_EQ(t.Jm, n.Jm);
  EXPECT_EQ(t.d2, n.d2);
}

}  // namespace
}  // namespace aerocosim::pvtol_arm
