// The analyzers' tick-stamped series: matched by tick in tick order, a tick met twice keeps the
// value it was given last, as the maps they replaced did.
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "cosim/tick_samples.h"

namespace aerocosim {
namespace {

TEST(TickSamples, OutOfOrderTicksAreSortedAndTheLastValueOfATickWins) {
  TickSamples<double> s;
  s.add(3, 30.0);
  s.add(1, 10.0);
  s.add(3, 31.0);
  s.add(2, 20.0);
  const auto& by_tick = s.byTick();
  ASSERT_EQ(by_tick.size(), 3u);
  EXPECT_EQ(by_tick[0], std::make_pair(int64_t{1}, 10.0));
  EXPECT_EQ(by_tick[1], std::make_pair(int64_t{2}, 20.0));
  EXPECT_EQ(by_tick[2], std::make_pair(int64_t{3}, 31.0));
}

TEST(TickSamples, OnlyTheTicksBothHoldAreMatched) {
  TickSamples<std::array<double, 2>> reference;
  TickSamples<int> truth;
  for (int64_t k = 0; k < 10; k += 2) reference.add(k, {1.0 * k, 2.0 * k});  // every other tick
  for (int64_t k = 9; k >= 3; --k) truth.add(k, static_cast<int>(k) * 10);   // from 3 on, backwards
  std::vector<int64_t> ticks;
  forEachCommonTick(reference, truth, [&](int64_t tick, const std::array<double, 2>& y, int x) {
    EXPECT_EQ(y[1], 2.0 * tick);
    EXPECT_EQ(x, tick * 10);
    ticks.push_back(tick);
  });
  EXPECT_EQ(ticks, std::vector<int64_t>({4, 6, 8}));
}

}  // namespace
}  // namespace aerocosim
