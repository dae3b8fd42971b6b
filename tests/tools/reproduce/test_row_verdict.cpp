// Each verdict of `aerocosim reproduce` is computed from the runs' metrics: the same row gives
// another verdict when the runs say otherwise, and a run without the metric is "not measured".
#include <gtest/gtest.h>

#include "tools/reproduce/row_verdict.h"

namespace aerocosim {
namespace {

PaperRow rowWith(const nlohmann::json& check) {
  PaperRow r;
  r.item = "Fig. 9";
  r.claim = "a claim";
  r.check = check;
  r.cause = "a cause";
  return r;
}

nlohmann::json run(double distance, const std::string& verdict = "tracked") {
  return {{"throw_distance_m", distance},
          {"verdict", {{"status", verdict}, {"time_s", 4.5}, {"quantity", "position error"}}},
          {"saturation_s", {{"tau", 0.0}, {"u_r", 0.0}}},
          {"phases", nlohmann::json::array({{{"e", 1.0}}, {{"e", 2.0}}})}};
}

TEST(RowVerdict, AValueIsJudgedByItsDistanceFromThePapers) {
  const PaperRow row = rowWith({{"kind", "value"},
                                {"run", "x"},
                                {"metric", "/throw_distance_m"},
                                {"paper", 2.0},
                                {"tolerance", 0.1},
                                {"unit", "m"}});
  EXPECT_EQ(judgeRow(row, {{"x", {run(2.1)}}})["verdict"], "reproduced within 10 %");
  EXPECT_EQ(judgeRow(row, {{"x", {run(2.5)}}})["verdict"], "qualitatively");
  const auto far = judgeRow(row, {{"x", {run(1.0)}}});
  EXPECT_EQ(far["verdict"], "contradicted");
  EXPECT_EQ(far["cause"], "a cause");
  EXPECT_DOUBLE_EQ(far["ours"]["value"].get<double>(), 1.0);
  // Several seeds: their mean, with the spread.
  const auto seeds = judgeRow(row, {{"x", {run(1.9), run(2.3)}}});
  EXPECT_DOUBLE_EQ(seeds["ours"]["value"].get<double>(), 2.1);
  EXPECT_DOUBLE_EQ(seeds["ours"]["min"].get<double>(), 1.9);
  EXPECT_EQ(judgeRow(row, {{"x", {nullptr}}})["verdict"], "not measured");
  EXPECT_EQ(judgeRow(row, {{"x", {{{"status", "failed"}}}}})["verdict"], "not measured");
  PaperRow absolute = row;
  absolute.check["absolute"] = true;
  absolute.check["tolerance"] = 0.05;
  EXPECT_EQ(judgeRow(absolute, {{"x", {run(2.04)}}})["verdict"], "reproduced within 0.05 m");
}

TEST(RowVerdict, AnOrderIsWhichSideTheRunsFavour) {
  nlohmann::json check = {{"kind", "order"},    {"a", "rigid"},       {"b", "elastic"}, {"metric", "/throw_distance_m"},
                          {"better", "higher"}, {"paper_better", "b"}};
  const PaperRow row = rowWith(check);
  EXPECT_EQ(judgeRow(row, {{"rigid", {run(1.8)}}, {"elastic", {run(1.97)}}})["verdict"], "reproduced");
  EXPECT_EQ(judgeRow(row, {{"rigid", {run(2.0)}}, {"elastic", {run(1.97)}}})["verdict"], "contradicted");
  check["tie"] = 0.05;
  EXPECT_EQ(judgeRow(rowWith(check), {{"rigid", {run(2.0)}}, {"elastic", {run(1.97)}}})["verdict"], "qualitatively");
  // A text: which side keeps its vehicle.
  const PaperRow kept = rowWith({{"kind", "order"},
                                 {"a", "soft"},
                                 {"b", "stiff"},
                                 {"metric", "/verdict/status"},
                                 {"better", "tracked"},
                                 {"paper_better", "b"}});
  EXPECT_EQ(judgeRow(kept, {{"soft", {run(0, "lost")}}, {"stiff", {run(0)}}})["verdict"], "reproduced");
  EXPECT_EQ(judgeRow(kept, {{"soft", {run(0)}}, {"stiff", {run(0, "lost")}}})["verdict"], "contradicted");
  // Within the limits: a saturated run does not count, however fast.
  nlohmann::json fast = run(9.0);
  fast["saturation_s"]["u_r"] = 0.5;
  PaperRow limits = row;
  limits.check["within_limits"] = true;
  limits.check["a"] = nlohmann::json::array({"r1", "r2"});
  EXPECT_EQ(judgeRow(limits, {{"r1", {run(1.0)}}, {"r2", {fast}}, {"elastic", {run(2.0)}}})["verdict"], "reproduced");
  EXPECT_EQ(judgeRow(limits, {{"r1", {fast}}, {"r2", {fast}}, {"elastic", {run(2.0)}}})["verdict"], "not measured");
}

TEST(RowVerdict, CloseAndTrackedAreJudgedFromTheRuns) {
  const PaperRow close =
      rowWith({{"kind", "close"}, {"a", "a"}, {"b", "b"}, {"metric", "/throw_distance_m"}, {"tolerance", 0.25}});
  EXPECT_EQ(judgeRow(close, {{"a", {run(1.0)}}, {"b", {run(1.2)}}})["verdict"], "reproduced");
  EXPECT_EQ(judgeRow(close, {{"a", {run(1.0)}}, {"b", {run(2.0)}}})["verdict"], "contradicted");
  const PaperRow tracked = rowWith(
      {{"kind", "tracked"}, {"runs", nlohmann::json::array({"a", "b"})}, {"metric", "/phases/-1/e"}, {"max", 3.0}});
  EXPECT_EQ(judgeRow(tracked, {{"a", {run(0)}}, {"b", {run(0)}}})["verdict"], "reproduced");
  const auto lost = judgeRow(tracked, {{"a", {run(0)}}, {"b", {run(0, "lost")}}});
  EXPECT_EQ(lost["verdict"], "contradicted");
  EXPECT_NE(lost["note"].get<std::string>().find("lost at t = 4.5 s"), std::string::npos) << lost.dump();
  PaperRow strict = tracked;
  strict.check["max"] = 1.5;
  EXPECT_EQ(judgeRow(strict, {{"a", {run(0)}}})["verdict"], "qualitatively");
}

TEST(RowVerdict, MetricPointersReachArraysFromTheEnd) {
  const nlohmann::json m = run(1.0);
  EXPECT_EQ(metricAt(m, "/phases/-1/e"), 2.0);
  EXPECT_EQ(metricAt(m, "/phases/0/e"), 1.0);
  EXPECT_TRUE(metricAt(m, "/phases/2/e").is_null());
  EXPECT_TRUE(metricAt(m, "/nothing").is_null());
  EXPECT_TRUE(metricAt(m, "no-slash").is_null());
}

}  // namespace
}  // namespace aerocosim
