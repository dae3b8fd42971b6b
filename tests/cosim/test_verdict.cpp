// A run whose plant stopped for a runaway state is lost by then: the plant's error is read back
// from its text, and the earlier of the vehicle's own verdict and the runaway stands.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cosim/state_runaway.h"
#include "cosim/verdict.h"

namespace aerocosim {
namespace {

TEST(StateRunaway, TheErrorReadsBackAsTheRunaway) {
  const std::string text = stateRunawayError({7.207, "quat_x", 22439.850035}).what();
  EXPECT_EQ(text, "plant: the state diverged at t = 7.207000 s (quat_x = 22439.850035)");
  for (const std::string& wrapped : {text, "failed: " + text, "plant: " + text + "; more"}) {
    const auto r = parseStateRunaway(wrapped);
    ASSERT_TRUE(r) << wrapped;
    EXPECT_DOUBLE_EQ(r->time_s, 7.207);
    EXPECT_EQ(r->component, "quat_x");
    EXPECT_DOUBLE_EQ(r->value, 22439.850035);
  }
  const auto nan = parseStateRunaway(stateRunawayError({1.0, "vx[m/s]", std::nan("")}).what());
  ASSERT_TRUE(nan);
  EXPECT_TRUE(std::isnan(nan->value));
  EXPECT_FALSE(parseStateRunaway("plant: the plant received no valid command in 40 ticks"));
  EXPECT_FALSE(parseStateRunaway("running"));
  EXPECT_TRUE(runsAway(1.1e4));
  EXPECT_TRUE(runsAway(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(runsAway(-9999.0));
}

TEST(Verdict, ARunawayLosesATrackedVehicleButNotAnEarlierLoss) {
  const std::string failed = std::string("failed: ") + stateRunawayError({7.2, "x[m]", -1e5}).what();
  nlohmann::json tracked;
  writeVerdict(tracked, std::nullopt);
  judgeRunaway(tracked, failed);
  EXPECT_EQ(tracked["verdict"]["status"], "lost");
  EXPECT_DOUBLE_EQ(tracked["verdict"]["time_s"].get<double>(), 7.2);
  EXPECT_EQ(tracked["verdict"]["quantity"], "plant state x[m] (ran away)");
  EXPECT_DOUBLE_EQ(tracked["verdict"]["value"].get<double>(), 1e5);
  EXPECT_NE(verdictText(tracked).find("t = 7.200 s"), std::string::npos) << verdictText(tracked);

  nlohmann::json earlier;
  writeVerdict(earlier, LostVehicle{4.5, "position error [m]", 0.6, 0.5});
  judgeRunaway(earlier, failed);
  EXPECT_DOUBLE_EQ(earlier["verdict"]["time_s"].get<double>(), 4.5);
  EXPECT_EQ(earlier["verdict"]["quantity"], "position error [m]");

  nlohmann::json not_finite;
  writeVerdict(not_finite, std::nullopt);
  judgeRunaway(not_finite, stateRunawayError({2.0, "vz[m/s]", std::nan("")}).what());
  EXPECT_TRUE(not_finite["verdict"]["value"].is_number()) << "a verdict's value is a number: " << not_finite.dump();
  EXPECT_FALSE(verdictText(not_finite).empty());

  nlohmann::json finished;
  writeVerdict(finished, std::nullopt);
  judgeRunaway(finished, "finished");
  EXPECT_EQ(finished["verdict"]["status"], "tracked");
}

}  // namespace
}  // namespace aerocosim
