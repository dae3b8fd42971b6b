// What this file proves: the shipped pq_tracking scenario, run in one process through the
// launcher (plant, sensors, controller, logger over the direct transport), tracks its 1 m / 0.5 m
// moves with small errors under deviated parameters and noisy 30 Hz / 500 Hz sensors, loses no
// message, closes its energy balance, and does it again bit for bit.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/analysis/log_analysis.h"
#include "tools/analysis/log_compare.h"
#include "tools/run/launcher.h"

namespace aerocosim::planar_quadrotor {
namespace {

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(AEROCOSIM_TEST_OUT_DIR) + "/" + name + "-" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  return dir;
}

nlohmann::json runInProcess(const std::string& out) {
  RunOptions o;
  o.scenario_path = std::string(AEROCOSIM_SOURCE_DIR) + "/scenarios/pq_tracking.yaml";
  o.out_dir = out;
  o.inprocess = true;
  o.progress = false;
  EXPECT_EQ(runCommand(o), 0);
  nlohmann::json j;
  std::ifstream(out + "/summary.json") >> j;
  return j;
}

TEST(PlanarQuadrotorClosedLoop, PqTrackingInProcessTracksWithinTheStatedBounds) {
  const std::string dir = freshDir("pq-tracking");
  const nlohmann::json s = runInProcess(dir + "/run");
  ASSERT_EQ(s["status"], "complete");
  // Bounds: RMS position error below 6 mm and at worst 2 cm, over 10 s with moves of 1 m and
  // 0.5 m, mass and inertia off by up to 2 % / 10 % and sensor noise of 1 cm (3 sigma). The run
  // makes 3.5 / 10.6 mm; the same law fed the 30 Hz position as it is (not carried to the
  // attitude sample's time) makes 8.7 / 21 mm.
  EXPECT_LT(s["rms_error"]["p"].get<double>(), 0.006);
  EXPECT_LT(s["max_error"]["p"].get<double>(), 0.02);
  EXPECT_GT(s["reference_samples"].get<int>(), 4900);  // every controller tick was checked
  EXPECT_EQ(s["lost_messages"].get<int>(), 0);
  EXPECT_LT(s["energy_balance_error"].get<double>(), 1e-8);
  EXPECT_LT(s["thrust_n"]["peak_ratio_to_limit"].get<double>(), 1.0);  // no saturation was needed
  EXPECT_EQ(s["saturation_s"]["u_t"].get<double>(), 0.0);
}

TEST(PlanarQuadrotorClosedLoop, PqTrackingRunsTheSameTwice) {
  const std::string dir = freshDir("pq-twice");
  runInProcess(dir + "/a");
  runInProcess(dir + "/b");
  // As `aerocosim diff` compares: every payload but the run id, provenance and HEALTH.
  const LogComparison c = compareLogs(logPathOf(dir + "/a"), logPathOf(dir + "/b"), {"HEALTH"});
  EXPECT_TRUE(c.identical) << c.first_difference;
  EXPECT_GT(c.messages_compared, 40000);
}

}  // namespace
}  // namespace aerocosim::planar_quadrotor
