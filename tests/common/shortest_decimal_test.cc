// ShortestDecimal: the text of CSV cells and settings.
#include "common/shortest_decimal.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(ShortestDecimalTest, WholeNumbersPrintAsIntegers) {
  EXPECT_EQ(ShortestDecimal(60.0), "60");
  EXPECT_EQ(ShortestDecimal(-3.0), "-3");
  EXPECT_EQ(ShortestDecimal(0.0), "0");
  EXPECT_EQ(ShortestDecimal(-0.0), "-0");
  EXPECT_EQ(ShortestDecimal(1e15), "1000000000000000");
  EXPECT_EQ(ShortestDecimal(9007199254740992.0), "9007199254740992");
}

TEST(ShortestDecimalTest, OtherNumbersAreShortestAndExact) {
  EXPECT_EQ(ShortestDecimal(0.1), "0.1");
  EXPECT_EQ(ShortestDecimal(-2.4), "-2.4");
  EXPECT_EQ(ShortestDecimal(1e300), "1e+300");
  EXPECT_EQ(ShortestDecimal(static_cast<double>(0.1f)), "0.10000000149011612");
  for (double value : {1.0 / 3.0, 5e-324, 1e-300, 9007199254740994.0,
                       std::numeric_limits<double>::max()}) {
    const std::string text = ShortestDecimal(value);
    double back = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, value) << text;
  }
}

TEST(ShortestDecimalTest, NonFiniteNumbersAreNull) {
  EXPECT_EQ(ShortestDecimal(std::nan("")), "null");
  EXPECT_EQ(ShortestDecimal(-std::numeric_limits<double>::infinity()), "null");
}

}  // namespace
}  // namespace ponder
