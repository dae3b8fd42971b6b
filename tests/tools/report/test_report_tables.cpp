// The report's side-by-side metrics: every run's figures in one row per metric, a blank (NaN)
// where a run has none or its metric failed, the vehicle's rows (headline, details) by name.
#include <cmath>

#include <gtest/gtest.h>

#include "tools/report/report_tables.h"

namespace aerocosim {
namespace {

const MetricRow* rowNamed(const std::vector<MetricRow>& rows, const std::string& name) {
  for (const auto& r : rows)
    if (r.name == name) return &r;
  return nullptr;
}

TEST(ReportTables, AThrowRunShowsItsFlownAndPlannedDistanceBesideARunWithout) {
  const auto tracking = nlohmann::json::parse(R"({"rms_error": {"x_m": 0.01}, "energy_change": 1.0})");
  const auto thrown = nlohmann::json::parse(
      R"({"rms_error": {"x_m": 0.02},
          "headline": [{"name": "rms_x_m", "unit": "m", "value": 0.02},
                       {"name": "throw_distance_m", "unit": "m", "value": 1.8}],
          "details": [{"name": "planned_throw_distance_m", "unit": "m", "value": 1.7}]})");
  const auto rows = sideBySide({tracking, thrown}, {});
  const MetricRow* flown = rowNamed(rows, "throw_distance_m");
  const MetricRow* planned = rowNamed(rows, "planned_throw_distance_m");
  ASSERT_NE(flown, nullptr);
  ASSERT_NE(planned, nullptr);
  EXPECT_EQ(flown->unit, "m");
  ASSERT_EQ(flown->values.size(), 2u);
  EXPECT_TRUE(std::isnan(flown->values[0]));
  EXPECT_EQ(flown->values[1], 1.8);
  EXPECT_EQ(planned->values[1], 1.7);
  const MetricRow* rms = rowNamed(rows, "rms_x_m");
  ASSERT_NE(rms, nullptr);
  EXPECT_EQ(rms->values, (std::vector<double>{0.01, 0.02}));
}

TEST(ReportTables, RowsAreFoundByNameAndAFailedMetricIsBlank) {
  const auto a = nlohmann::json::parse(R"({"headline": [{"name": "rms_p", "unit": "m", "value": 0.1},
                                                        {"name": "peak", "unit": "N", "value": 3.0}]})");
  const auto b = nlohmann::json::parse(R"({"headline": [{"name": "peak", "unit": "N", "value": 4.0},
                                                        {"name": "rms_p", "unit": "m", "value": null}]})");
  const auto rows = sideBySide({a, b}, {});
  EXPECT_EQ(rowNamed(rows, "peak")->values, (std::vector<double>{3.0, 4.0}));
  const MetricRow* rms = rowNamed(rows, "rms_p");
  EXPECT_EQ(rms->values[0], 0.1);
  EXPECT_TRUE(std::isnan(rms->values[1])) << "a failed metric is no number, never 0";
}

}  // namespace
}  // namespace aerocosim
