// The small string helpers: "did you mean" suggestions and CSV fields.
#include <gtest/gtest.h>

#include <dwmpc/util/strings.hpp>

using namespace dwmpc;

TEST(Strings, ClosestNamesComeFirst) {
  EXPECT_EQ(editDistance("FL_hip_jont", "FL_hip_joint"), 1u);
  EXPECT_EQ(closestNames("FL_hip_jont", {"RR_calf_joint", "FL_hip_joint", "FR_hip_joint"}, 2),
            "'FL_hip_joint', 'FR_hip_joint'");
}

TEST(Strings, CsvFieldsQuoteWhatWouldSplitThem) {
  EXPECT_EQ(csvField("iteration taken"), "iteration taken");
  EXPECT_EQ(csvField("front: exception: bad size, 3 rows"), "\"front: exception: bad size, 3 rows\"");
  EXPECT_EQ(csvField("say \"no\""), "\"say \"\"no\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
}
