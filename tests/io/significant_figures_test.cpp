// significant(): the numbers of metrics.md and the console in significant figures, so that a
// small error is not printed as 0.0000 and a large one keeps no meaningless decimals.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "uuvtrack/io/results_writer.h"

namespace uuvtrack {
namespace {

TEST(SignificantFigures, FourFiguresWhateverTheSize) {
  EXPECT_EQ(significant(0.46608), "0.4661");
  EXPECT_EQ(significant(14.0322), "14.03");
  EXPECT_EQ(significant(489.22), "489.2");
  EXPECT_EQ(significant(1825.4), "1825");
  EXPECT_EQ(significant(0.0025194), "0.002519");
  EXPECT_EQ(significant(-0.036), "-0.03600");
  // Rounding up across a power of ten keeps four figures, not five.
  EXPECT_EQ(significant(9.99996), "10.00");
  EXPECT_EQ(significant(0.099996), "0.1000");
}

TEST(SignificantFigures, TinyHugeAndSpecialValues) {
  EXPECT_EQ(significant(2.5194e-5), "2.519e-05");  // was 0.0000 with 4 decimals
  EXPECT_EQ(significant(3.2e7), "3.200e+07");
  EXPECT_EQ(significant(0.0), "0");
  EXPECT_EQ(significant(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(significant(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(significant(0.12345, 2), "0.12");
}

}  // namespace
}  // namespace uuvtrack
