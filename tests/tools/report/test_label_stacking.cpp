// Event labels on a time figure never overlap: close in time, they take different heights; far
// apart, the same one; with more close labels than heights, the height freed first.
#include <gtest/gtest.h>

#include "tools/report/report_plots.h"

namespace aerocosim {
namespace {

TEST(LabelStacking, LabelsCloseInTimeTakeDifferentHeightsAndFarOnesTheLowest) {
  // On a 10 s plot a character is ~0.06 s: "grasp" (5 + 2 characters) ends ~0.41 s after it starts.
  std::vector<VerticalMark> marks = {
      {1.0, "grasp", 1}, {1.1, "impact_end", 1}, {1.2, "model_switch", 1}, {5.0, "release", 1}, {5.05, "landing", 2}};
  stackLabels(marks, 10.0);
  EXPECT_EQ(marks[0].level, 0);
  EXPECT_EQ(marks[1].level, 1);
  EXPECT_EQ(marks[2].level, 2);
  EXPECT_EQ(marks[3].level, 0) << "far from the others: the lowest height again";
  EXPECT_EQ(marks[4].level, 1);
  // No two labels at one height overlap in time.
  for (std::size_t a = 0; a < marks.size(); ++a)
    for (std::size_t b = a + 1; b < marks.size(); ++b)
      if (marks[a].level == marks[b].level) {
        EXPECT_GT(marks[b].t - marks[a].t, 10.0 / 170.0 * (marks[a].label.size() + 2)) << a << " " << b;
      }
}

TEST(LabelStacking, MoreCloseLabelsThanHeightsReuseTheOneFreedFirst) {
  std::vector<VerticalMark> marks;
  for (int i = 0; i <= kLabelLevels; ++i) marks.push_back({1.0 + 0.001 * i, "phase", 1});
  stackLabels(marks, 100.0);
  for (int i = 0; i < kLabelLevels; ++i) EXPECT_EQ(marks[static_cast<std::size_t>(i)].level, i);
  EXPECT_EQ(marks.back().level, 0);
}

}  // namespace
}  // namespace aerocosim
