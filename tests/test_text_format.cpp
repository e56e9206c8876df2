// Summaries and JSON are formatted with printf formats: the figures of a diverged run
// (torques of 1e300 Nm) come out whole, not cut off at a buffer's end.
#include <gtest/gtest.h>

#include <cstdlib>

#include "summary_lines.hpp"
#include "text_format.hpp"

using dwmpc::app::figure;
using dwmpc::app::formatText;

TEST(TextFormat, AHugeFigureComesOutWholeAndReadsBack) {
  const std::string text = formatText("\"max_commanded\": %.3f}", 1e300);
  ASSERT_GT(text.size(), 300u);
  EXPECT_EQ(text.back(), '}');
  EXPECT_DOUBLE_EQ(std::strtod(text.c_str() + 17, nullptr), 1e300);
}

TEST(TextFormat, FormatsLikePrintf) {
  EXPECT_EQ(formatText("%s %d %.2f", "joint", 3, 1.005), "joint 3 1.00");
  EXPECT_EQ(formatText("plain"), "plain");
  EXPECT_EQ(figure(NAN), "-");
  EXPECT_EQ(figure(-1e200, "%.1f").size(), 203u);
}
