#include "core/csv_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/csv.h"

namespace hoverlab {
namespace {

TEST(CsvWriterTest, FullPrecisionRoundTripsEveryDouble) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-1e6, 1e6);
  for (int i = 0; i < 10000; ++i) {
    const double x = any(rng) * std::pow(10.0, static_cast<double>(i % 40 - 20));
    double back = 0;
    ASSERT_TRUE(ParseCsvNumber(FormatNumber(x), false, &back));
    EXPECT_EQ(back, x);  // %.17g is exact for binary64
  }
}

TEST(CsvWriterTest, NanIsWrittenAsMatlabDoes) {
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "NaN");
  std::ostringstream out;
  WriteCsvRow(out, {1.0, std::numeric_limits<double>::quiet_NaN(), -0.5});
  EXPECT_EQ(out.str(), "1,NaN,-0.5\n");
}

}  // namespace
}  // namespace hoverlab
