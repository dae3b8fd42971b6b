// `aerocosim reproduce` end to end: every figure and table of the paper has a row on the page,
// every verdict is computed from the runs (the runs' own metrics give it back, and a changed
// paper value changes it), and every contradicted row names its cause.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kVerdicts = {"reproduced", "qualitatively", "contradicted", "not applicable",
                                         "not measured"};

bool known(const std::string& verdict) {
  return kVerdicts.count(verdict) || verdict.rfind("reproduced within ", 0) == 0;
}

/// The value at a pointer of a run's summary.json, the last array element for -1.
nlohmann::json at(nlohmann::json j, const std::string& pointer) {
  std::string p = pointer;
  std::size_t last = p.find("/-1");
  if (last != std::string::npos) {
    const nlohmann::json arr = j[nlohmann::json::json_pointer(p.substr(0, last))];
    return arr.back()[nlohmann::json::json_pointer(p.substr(last + 3))];
  }
  return j[nlohmann::json::json_pointer(p)];
}

void expectAPage(const std::string& paper, const std::string& dir) {
  const auto doc = readJson(dir + "/reproduce.json");
  EXPECT_TRUE(fs::exists(dir + "/index.html"));
  EXPECT_TRUE(doc["quick"].get<bool>());
  std::set<std::string> with_row;
  int judged = 0;
  for (const auto& row : doc["rows"]) {
    with_row.insert(row["item"].get<std::string>());
    const std::string verdict = row["verdict"].get<std::string>();
    EXPECT_TRUE(known(verdict)) << row.dump();
    EXPECT_NE(verdict, "not measured") << paper << ": " << row.dump();
    if (verdict == "contradicted") {
      ASSERT_TRUE(row.contains("cause")) << row.dump();
      EXPECT_TRUE(row["cause"].is_string()) << "a contradicted row names its cause: " << row.dump();
    }
    if (verdict == "not applicable") continue;
    ++judged;
    EXPECT_FALSE(row["run_dirs"].empty() && !row.contains("plan")) << row.dump();
    // A value row's figure is the runs' own: the mean of the metric in their summary.json.
    if (row["check"]["kind"] == "value" && !row.contains("plan")) {
      double sum = 0.0;
      for (const auto& d : row["run_dirs"])
        sum += at(readJson(dir + "/" + d.get<std::string>() + "/summary.json"), row["check"]["metric"]).get<double>();
      EXPECT_NEAR(row["ours"]["value"].get<double>(), sum / row["run_dirs"].size(), 1e-12) << row.dump();
    }
    if (fs::exists(dir + "/figures")) {
      EXPECT_TRUE(row.contains("figure")) << row.dump();
    }
  }
  for (const auto& item : doc["paper"]["items"]) EXPECT_TRUE(with_row.count(item.get<std::string>())) << item;
  EXPECT_GE(judged, 7) << paper;
  for (const auto& r : doc["runs"]) EXPECT_TRUE(r["result"].get<bool>()) << r.dump();
}

TEST(Reproduce, OmniQuickGivesEveryFigureARowJudgedFromTheRuns) {
  const std::string dir = freshDir("reproduce-omni");
  const CommandResult r = runCommand(aerocosim() + " reproduce omni --quick --no-progress --out " + dir + "/page");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectAPage("omni", dir + "/page");
  EXPECT_TRUE(fs::exists(dir + "/page/figures/fig3/index.html"));
  // The paper's controller (K_I = 60) loses the vehicle, and the page says so and why.
  const auto doc = readJson(dir + "/page/reproduce.json");
  int lost = 0;
  for (const auto& row : doc["rows"])
    if (row["item"] == "Fig. 3" && row["verdict"] == "contradicted") {
      ++lost;
      EXPECT_NE(row["note"].get<std::string>().find("lost at t = "), std::string::npos) << row.dump();
    }
  EXPECT_EQ(lost, 2);
  // Beyond the paper: PJD1's thrust excess falls as its pendulum gets longer, at every pitch;
  // where the equilibrium branch folds, the page gives the model's reason.
  ASSERT_EQ(doc["curves"].size(), 2u);
  const auto& by_c = doc["curves"][0];
  EXPECT_EQ(by_c["name"], "pjd1_thrust_excess_vs_c");
  EXPECT_TRUE(fs::exists(dir + "/page/" + by_c["figure"].get<std::string>()));
  for (const auto& series : by_c["series"]) {
    double previous = 1e9;
    for (const auto& p : series["points"]) {
      if (!p["counts"].get<bool>()) {
        EXPECT_NE(p["why_not"].get<std::string>().find("reason: "), std::string::npos) << p.dump();
        continue;
      }
      EXPECT_LT(p["value"].get<double>(), previous) << series["name"] << " at c = " << p["x"];
      previous = p["value"].get<double>();
    }
  }
  EXPECT_DOUBLE_EQ(by_c["lines"][0]["value"].get<double>(), 0.0) << "PJD2: no internal force (Proposition 1)";

  // The same paper file with the paper's number changed: the verdict follows the runs, and a
  // contradiction without a cause is said.
  std::ifstream in(AEROCOSIM_SOURCE_DIR "/scenarios/papers/omni.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "metric: /phases/1/thrust_ratio, paper: 1.0,";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "metric: /phases/1/thrust_ratio, paper: 1.5,");
  writeText(dir + "/changed.yaml", text);
  const CommandResult c = runCommand(aerocosim() + " reproduce " + dir + "/changed.yaml --quick --no-figures " +
                                     "--no-progress --out " + dir + "/changed");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_NE(c.output.find("NOT FOUND YET"), std::string::npos) << c.output;
  const auto changed = readJson(dir + "/changed/reproduce.json");
  for (const auto& row : changed["rows"])
    if (row["item"] == "Fig. 5" && row["check"]["paper"] == 1.5) {
      EXPECT_EQ(row["verdict"], "contradicted") << row.dump();
      EXPECT_TRUE(row["cause"].is_null());
    }
  EXPECT_FALSE(fs::exists(dir + "/changed/figures"));

  const CommandResult again = runCommand(aerocosim() + " reproduce omni --quick --out " + dir + "/page");
  EXPECT_EQ(again.exit_code, 2) << "nothing is overwritten: " << again.output;
  const CommandResult bad = runCommand(aerocosim() + " reproduce nowhere --out " + dir + "/bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("pvtol and omni"), std::string::npos) << bad.output;
}

TEST(Reproduce, PvtolQuickGivesEveryFigureARowJudgedFromTheRuns) {
  const std::string dir = freshDir("reproduce-pvtol");
  const CommandResult r = runCommand(aerocosim() + " reproduce pvtol --quick --no-progress --out " + dir + "/page");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectAPage("pvtol", dir + "/page");
  // The paper's own throw problem, from the committed plans, beside the paper's 188 / 209 cm.
  int plans = 0;
  const auto doc = readJson(dir + "/page/reproduce.json");
  for (const auto& row : doc["rows"])
    if (row.contains("plan")) {
      ++plans;
      EXPECT_TRUE(row["ours"]["value"].is_number()) << row.dump();
    }
  EXPECT_EQ(plans, 5);
  // Beyond the paper: the throw against k_e, planned from the committed plans and flown where
  // one was solved; where none was, the page names the bound IPOPT's last iterate is over.
  ASSERT_EQ(doc["curves"].size(), 1u);
  const auto& curve = doc["curves"][0];
  EXPECT_TRUE(fs::exists(dir + "/page/" + curve["figure"].get<std::string>()));
  const auto& planned = curve["series"][0]["points"];
  const auto& flown = curve["series"][1]["points"];
  ASSERT_EQ(planned.size(), flown.size());
  int solved = 0;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    if (!planned[i]["counts"].get<bool>()) {
      EXPECT_NE(planned[i]["why_not"].get<std::string>().find("max_violation_quantity: "), std::string::npos);
      EXPECT_FALSE(flown[i].contains("dirs")) << "no plan, nothing flown: " << flown[i].dump();
      continue;
    }
    ++solved;
    if (flown[i]["counts"].get<bool>()) {  // each flight lands beyond its plan (the 30 Hz sampling)
      const double ratio = flown[i]["value"].get<double>() / planned[i]["value"].get<double>();
      EXPECT_GT(ratio, 1.0) << flown[i].dump();
      EXPECT_LT(ratio, 1.15) << flown[i].dump();
    }
  }
  EXPECT_EQ(solved, static_cast<int>(planned.size())) << "the exact Hessian plans every k_e from 3 to 100";
  double rigid = 0;
  for (const auto& l : curve["lines"])
    if (l["title"] == "RC, planned") rigid = l["value"].get<double>();
  EXPECT_GT(rigid, 1.6);
  // The elastic arm throws farther, but for the softest spring, whose deflection bound (20 deg)
  // caps what it can store (docs/reproduction.md).
  for (const auto& p : planned)
    if (p["counts"].get<bool>()) {
      if (p["x"].get<double>() >= 5.0)
        EXPECT_GT(p["value"].get<double>(), rigid) << "the elastic arm throws farther: " << p.dump();
      else
        EXPECT_LT(p["value"].get<double>(), rigid) << "k_e 3 stores too little: " << p.dump();
    }
}

}  // namespace
}  // namespace aerocosim::testing
