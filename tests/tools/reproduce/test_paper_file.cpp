// A paper file is checked whole before anything runs: each mistake names the file, the key and
// the fix; the shipped paper files read and give every figure and table of their paper a row.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tools/reproduce/paper_file.h"

namespace aerocosim {
namespace {

const char* kGood = R"(paper:
  title: T
  authors: A
  identifier: I
  items: [Fig. 1, Table I]
experiments:
  - {name: r, scenario: rc_tracking, seeds: [1, 2], quick: {set: {duration_s: 2}, seeds: [1]}}
rows:
  - {item: Fig. 1, verdict: not applicable, why: a sketch}
  - item: Table I
    claim: it tracks
    check: {kind: tracked, runs: [r], metric: /rms_error/p_m, max: 0.1}
)";

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name + "-" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& text) {
  try {
    readPaperFile(write("paper", text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(PaperFile, AGoodFileReads) {
  const PaperFile f = readPaperFile(write("good", kGood));
  ASSERT_EQ(f.experiments.size(), 1u);
  EXPECT_EQ(f.experiments[0].seeds, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(f.experiments[0].quick_set.at("duration_s"), "2");
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_EQ(f.rows[0].fixed_verdict, "not applicable");
  EXPECT_EQ(f.rows[1].check["kind"], "tracked");
}

TEST(PaperFile, EachMistakeNamesItsKey) {
  const std::pair<std::string, std::string> cases[] = {
      {replaced(kGood, "  - {item: Fig. 1, verdict: not applicable, why: a sketch}\n", ""), "no row for Fig. 1"},
      {replaced(kGood, "runs: [r]", "runs: [q]"), "rows[1].check.runs"},
      {replaced(kGood, "kind: tracked", "kind: guessed"), "rows[1].check.kind"},
      {replaced(kGood, "metric: /rms_error/p_m, ", ""), "rows[1].check.metric: missing"},
      {replaced(kGood, "max: 0.1", "maximum: 0.1"), "rows[1].check.maximum: unknown key"},
      {replaced(kGood, "verdict: not applicable", "verdict: reproduced"), "rows[0].verdict"},
      {replaced(kGood, "item: Table I", "item: Table II"), "rows[1].item"},
      {replaced(kGood, "scenario: rc_tracking, seeds: [1, 2], quick: {set: {duration_s: 2}, seeds: [1]}",
                "plan: nowhere.json"),
       "experiments[0].plan: no file"},
      {replaced(kGood, "scenario: rc_tracking", "plan: nowhere.json"), "experiments[0]: set, seeds, quick"},
      {replaced(kGood, "scenario: rc_tracking", "scenario: rc_tracking, probe: [info]"), "needs one of scenario"},
      {replaced(kGood, "seeds: [1, 2]", "seeds: [1.5]"), "experiments[0].seeds"},
      {replaced(kGood, "title: T", "titel: T"), "paper.titel"},
      {replaced(kGood, "name: r,", "name: ../r,"), "experiments[0].name"},
  };
  for (const auto& [text, key] : cases) {
    const std::string e = errorOf(text);
    EXPECT_NE(e.find(key), std::string::npos) << "expected '" << key << "' in: " << e;
    EXPECT_NE(e.find(".yaml"), std::string::npos) << "names the file: " << e;
  }
}

TEST(PaperFile, TheShippedPapersGiveEveryFigureAndTableARow) {
  for (const char* paper : {"pvtol", "omni"}) {
    const PaperFile f = readPaperFile(findPaperFile(paper));  // throws if an item has no row
    EXPECT_GE(f.items.size(), 9u) << paper;
    int judged = 0;
    for (const auto& row : f.rows) judged += row.fixed_verdict.empty() ? 1 : 0;
    EXPECT_GE(judged, 7) << paper << ": most rows are judged from runs";
  }
  EXPECT_THROW(findPaperFile("no-such-paper"), std::invalid_argument);
}

}  // namespace
}  // namespace aerocosim
