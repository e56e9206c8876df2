// The progress lines of long commands in a log: a line per update for short runs, about
// twenty evenly spaced ones and the last for long runs.
#include <gtest/gtest.h>

#include "progress_bar.hpp"

using dwmpc::app::progressBar;
using dwmpc::app::progressLineDue;

namespace {

std::vector<int> printedUpdates(int total) {
  std::vector<int> printed;
  int last = 0;
  for (int done = 1; done <= total; ++done)
    if (progressLineDue(done, total, last)) {
      printed.push_back(done);
      last = done;
    }
  return printed;
}

}  // namespace

TEST(Progress, ShortRunsPrintEveryUpdate) {
  EXPECT_EQ(printedUpdates(3), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(printedUpdates(20).size(), 20u);
}

TEST(Progress, LongRunsPrintAboutTwentyLinesEndingWithTheLast) {
  for (int total : {21, 100, 200, 1001}) {
    const std::vector<int> printed = printedUpdates(total);
    EXPECT_GE(printed.size(), 20u) << total;
    EXPECT_LE(printed.size(), 21u) << total;
    EXPECT_EQ(printed.front(), 1) << total;
    EXPECT_EQ(printed.back(), total) << total;
    for (std::size_t i = 1; i < printed.size(); ++i)  // evenly spaced: no gap above a twentieth, rounded up
      EXPECT_LE(printed[i] - printed[i - 1], (total + 19) / 20) << total;
  }
}

TEST(Progress, BarFillsWithTheFraction) {
  EXPECT_EQ(progressBar(0, 4, 8), "[        ] 0/4");
  EXPECT_EQ(progressBar(2, 4, 8), "[####    ] 2/4");
  EXPECT_EQ(progressBar(4, 4, 8), "[########] 4/4");
}
