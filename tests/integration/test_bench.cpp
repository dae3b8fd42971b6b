// `aerocosim bench` on a short run: every figure is there, positive, and the figures agree
// with each other (no timing thresholds: a busy machine only scales them all; the best of two
// runs each, so that a neighbour on the machine slows one of them less).
#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

TEST(Bench, JsonHoldsEveryFigureAndTheFloorsAreNotSlowerThanTheRuns) {
  const CommandResult r =
      runCommand(aerocosim() + " bench --scenario rc_tracking --scenario omni_pjd2 --duration 0.5 --repeat 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  for (const char* scenario : {"rc_tracking", "omni_pjd2"}) {
    ASSERT_TRUE(j.contains(scenario)) << r.output;
    const auto& s = j.at(scenario);
    for (const char* key : {"inprocess_rtf", "multiprocess_rtf", "floor_rtf", "compute_rtf", "peak_rss_mb"}) {
      ASSERT_TRUE(s.contains(key)) << scenario << " " << key;
      EXPECT_GT(s.at(key).get<double>(), 0.0) << scenario << " " << key;
    }
    EXPECT_DOUBLE_EQ(s.at("duration_s").get<double>(), 0.5);
    // Wake-ups per sim second of the multi-process runs: each process's, adding up to the total.
    for (const char* key : {"multiprocess_wakeups_per_sim_s", "floor_wakeups_per_sim_s"}) {
      const auto& by = s.at(std::string(key) + "_by_process");
      double sum = 0;
      for (const char* process : {"plant", "sensor", "controller", "logger"}) {
        ASSERT_TRUE(by.contains(process)) << key << " " << by.dump();
        EXPECT_GE(by.at(process).get<double>(), 0.0);
        sum += by.at(process).get<double>();
      }
      EXPECT_NEAR(s.at(key).get<double>(), sum, 1e-9 * (1 + sum)) << key;
    }
    const std::string transport = s.at("multiprocess_transport");
    EXPECT_TRUE(transport == "netns" || transport == "host loopback") << transport;
    // The compute floor does the in-process run's math and none of its messaging; the
    // protocol floor does the multi-process run's messaging and none of its math. Each is
    // faster, up to the noise of a shared machine (the factor 2 of slack).
    EXPECT_GT(2.0 * s.at("compute_rtf").get<double>(), s.at("inprocess_rtf").get<double>()) << s.dump();
    EXPECT_GT(2.0 * s.at("floor_rtf").get<double>(), s.at("multiprocess_rtf").get<double>()) << s.dump();
    // One process is faster than four over the network.
    EXPECT_GT(2.0 * s.at("inprocess_rtf").get<double>(), s.at("multiprocess_rtf").get<double>()) << s.dump();
    // The whole command holds the run's loop (one run: the same one measured both ways).
    for (const char* mode : {"inprocess", "multiprocess"}) {
      const double command = s.at(std::string("command_") + mode + "_rtf").get<double>();
      EXPECT_GT(command, 0.0) << mode;
      EXPECT_LT(command, s.at(std::string(mode) + "_rtf").get<double>()) << mode << ": " << s.dump();
    }
    EXPECT_GT(s.at("analyze_mb_per_s").get<double>(), 0.0);
    // The summary's pass is a part of the command: more than nothing, and the command holds it.
    const double summary = s.at("summary_fraction").get<double>();
    EXPECT_GT(summary, 0.0) << s.dump();
    EXPECT_LT(summary * s.at("duration_s").get<double>() / s.at("inprocess_rtf").get<double>(),
              s.at("duration_s").get<double>() / s.at("command_inprocess_rtf").get<double>())
        << s.dump();
    // The Python reader's figure, or null where python3 has no numpy.
    EXPECT_TRUE(s.at("python_mb_per_s").is_null() || s.at("python_mb_per_s").get<double>() > 0.0) << s.dump();
  }
  const auto& w = j.at("workflow");
  EXPECT_EQ(w.at("sweep_runs").get<int>(), 16);
  EXPECT_DOUBLE_EQ(w.at("sweep_duration_s").get<double>(), 0.5);
  EXPECT_GT(w.at("sweep_speedup_2_jobs").get<double>(), 0.0);
  EXPECT_NEAR(w.at("sweep_speedup_2_jobs").get<double>(),
              w.at("sweep_jobs1_s").get<double>() / w.at("sweep_jobs2_s").get<double>(), 1e-12);
  EXPECT_FALSE(w.contains("plan_s")) << "plans are timed only with --plans";
}

TEST(Bench, AnUnknownScenarioIsAUsageError) {
  const CommandResult r = runCommand(aerocosim() + " bench --scenario no_such_scenario --duration 0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_scenario"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace aerocosim::testing
