// A design curve's points are experiments made from a template ("{x}" replaced); a point counts
// only where its result does (a solved plan, a kept vehicle, an existing equilibrium), and the
// page says why a point does not, from the result itself; a flown series is run only where its
// plan was solved.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tools/reproduce/design_curve.h"
#include "tools/reproduce/paper_file.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;

std::string freshDir(const std::string& name) {
  const std::string d = testing::TempDir() + "/" + name + "-" + std::to_string(::getpid());
  fs::remove_all(d);
  fs::create_directories(d + "/plans");
  return d;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

const char* kCurveFile = R"(paper: {title: T, authors: A, identifier: I, items: [Fig. 1]}
experiments:
  - {name: rigid, plan: plans/rigid.plan.json}
rows:
  - {item: Fig. 1, verdict: not applicable, why: a sketch}
curves:
  - name: d_vs_ke
    title: distance against k_e
    x: {label: k_e, unit: Nm/rad, values: [8, 10, 30], log: true}
    y: {label: d_f, unit: m}
    series:
      - {name: planned, title: planned, plan: "plans/ke{x}.plan.json", metric: /distance_past_ee_m,
         ok: /succeeded, why_not: [/status, /max_violation_quantity]}
      - {name: flown, title: flown, scenario: ec_throw, seeds: [1, 2], where: planned,
         set: {vehicle.params.ke: "{x}", vehicle.throw.plan: "{paper_dir}/plans/ke{x}.json"}, metric: /throw_distance_m}
    lines:
      - {title: rigid arm, experiment: rigid, metric: /distance_past_ee_m}
)";

struct CurveFixture {
  std::string dir = freshDir("design-curve");
  PaperFile f;
  CurveFixture() {
    writeText(dir + "/plans/ke8.plan.json", R"({"succeeded": true, "distance_past_ee_m": 1.87})");
    writeText(dir + "/plans/ke10.plan.json",
              R"({"succeeded": false, "status": "restoration_failed", "max_violation_quantity": "u_r",
                  "distance_past_ee_m": 1.80})");
    writeText(dir + "/plans/ke30.plan.json", R"({"succeeded": true, "distance_past_ee_m": 1.72})");
    writeText(dir + "/plans/rigid.plan.json", R"({"succeeded": true, "distance_past_ee_m": 1.70})");
    writeText(dir + "/paper.yaml", kCurveFile);
    f = readPaperFile(dir + "/paper.yaml");
  }
};

TEST(DesignCurve, EachPointIsTheTemplateAtItsX) {
  CurveFixture t;
  ASSERT_EQ(t.f.curves.size(), 1u);
  const DesignCurve& c = t.f.curves[0];
  EXPECT_TRUE(c.log_x);
  const PaperExperiment p = curvePoint(c, c.series[1], 10);
  EXPECT_EQ(p.name, "d_vs_ke.flown.10");
  EXPECT_EQ(p.set.at("vehicle.params.ke"), "10");
  // {paper_dir}: the paper file's folder, relative to where the command runs.
  const fs::path plan = p.set.at("vehicle.throw.plan");
  EXPECT_TRUE(plan.is_relative()) << plan;
  EXPECT_EQ(fs::absolute(plan).lexically_normal(), (fs::path(t.dir) / "plans/ke10.json").lexically_normal());
  EXPECT_EQ(p.seeds, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(curvePoint(c, c.series[0], 8).plan, (fs::path(t.dir) / "plans/ke8.plan.json").lexically_normal().string());

  // The flown series only where the plan was solved: not at k_e 10.
  std::vector<std::string> names;
  for (const PaperExperiment& e : curveExperiments(t.f)) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"d_vs_ke.planned.8", "d_vs_ke.planned.10", "d_vs_ke.planned.30",
                                             "d_vs_ke.flown.8", "d_vs_ke.flown.30"}));
}

TEST(DesignCurve, APointCountsOnlyWhereItsResultDoesAndSaysWhyNot) {
  CurveFixture t;
  ExperimentMetrics m;
  for (const char* x : {"8", "10", "30"})
    m[std::string("d_vs_ke.planned.") + x].push_back(
        nlohmann::json::parse(std::ifstream(t.dir + "/plans/ke" + x + ".plan.json")));
  m["d_vs_ke.flown.8"] = {{{"throw_distance_m", 1.9}}, {{"throw_distance_m", 2.1}}};
  m["d_vs_ke.flown.30"] = {{{"throw_distance_m", 1.8}},
                           {{"verdict", {{"status", "lost"}, {"time_s", 2.5}, {"quantity", "attitude"}}}}};
  m["rigid"] = {{{"distance_past_ee_m", 1.70}}};
  const nlohmann::json curves = evaluateCurves(t.f, m, {});
  ASSERT_EQ(curves.size(), 1u);
  const auto& planned = curves[0]["series"][0]["points"];
  EXPECT_TRUE(planned[0]["counts"].get<bool>());
  EXPECT_DOUBLE_EQ(planned[0]["value"].get<double>(), 1.87);
  EXPECT_FALSE(planned[1]["counts"].get<bool>());
  EXPECT_TRUE(planned[1]["value"].is_null()) << "an unsolved plan's distance is not drawn";
  EXPECT_EQ(planned[1]["why_not"], "status: restoration_failed; max_violation_quantity: u_r");
  const auto& flown = curves[0]["series"][1]["points"];
  EXPECT_NEAR(flown[0]["value"].get<double>(), 2.0, 1e-12) << "the mean over the seeds";
  EXPECT_FALSE(flown[1]["counts"].get<bool>());
  EXPECT_NE(flown[1]["why_not"].get<std::string>().find("not run"), std::string::npos);
  EXPECT_FALSE(flown[2]["counts"].get<bool>()) << "one of its seeds lost the vehicle";
  EXPECT_EQ(flown[2]["why_not"], "1 of 2 seeds: vehicle lost (attitude) at 2.5 s");
  EXPECT_DOUBLE_EQ(flown[2]["value"].get<double>(), 1.8) << "the seed that kept it, shown beside";
  EXPECT_DOUBLE_EQ(curves[0]["lines"][0]["value"].get<double>(), 1.70);
  const std::string html = curvesSection(curves);
  EXPECT_NE(html.find("restoration_failed"), std::string::npos);
  EXPECT_NE(html.find("at 2.5 s; the other 1: 1.8</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("rigid arm: 1.7 m"), std::string::npos) << html;
}

TEST(DesignCurve, EachMistakeNamesItsKey) {
  CurveFixture t;
  const std::pair<std::string, std::string> cases[] = {
      {"where: planned", "where: flown"},          {"plans/ke{x}.plan.json", "plans/kx{x}.plan.json"},
      {"values: [8, 10, 30]", "values: [8, ten]"}, {"metric: /throw_distance_m", "metric: throw_distance_m"},
      {"experiment: rigid", "experiment: rigidd"}, {"name: flown", "name: planned"},
  };
  const char* keys[] = {"curves[0].series[1].where",  "curves[0].series[0].plan: no file", "curves[0].x.values",
                        "curves[0].series[1].metric", "curves[0].lines[0].experiment",     "curves[0].series[1].name"};
  for (std::size_t i = 0; i < std::size(cases); ++i) {
    std::string text = kCurveFile;
    text.replace(text.find(cases[i].first), cases[i].first.size(), cases[i].second);
    writeText(t.dir + "/bad.yaml", text);
    try {
      readPaperFile(t.dir + "/bad.yaml");
      ADD_FAILURE() << "read: " << cases[i].second;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(keys[i]), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aerocosim
