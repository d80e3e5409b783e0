#include "core/csv.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::TempDir;

TEST(CsvTest, ReadsHeaderNumbersNanAndMatlabShortFormat) {
  TempDir dir;
  const std::string path = dir.Write("a.csv", "a,b,c\r\n1,2.5e-3,NaN\n\n-4.1235e+02, nan ,\n");
  const CsvTable table = ReadCsv(path);
  ASSERT_EQ(table.header, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0][1], 2.5e-3);
  EXPECT_TRUE(std::isnan(table.rows[0][2]));
  EXPECT_EQ(table.rows[1][0], -412.35);
  EXPECT_TRUE(std::isnan(table.rows[1][1]));
  EXPECT_TRUE(std::isnan(table.rows[1][2]));  // empty cell
  EXPECT_EQ(table.line_of_row[1], 4);         // the blank line 3 is skipped, but counted
}

TEST(CsvTest, RaggedRowNamesFileAndLine) {
  TempDir dir;
  const std::string path = dir.Write("ragged.csv", "a,b\n1,2\n3\n");
  try {
    ReadCsv(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: expected 2 columns, found 1");
  }
}

TEST(CsvTest, NonNumericCellNamesColumnAndHeader) {
  TempDir dir;
  const std::string path = dir.Write("bad.csv", "x,y\n1,abc\n");
  try {
    ReadCsv(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: column 2 (y): expected a number or NaN, found 'abc'");
  }
}

TEST(CsvTest, RejectsTrailingGarbageAndInfinity) {
  double value = 0;
  EXPECT_FALSE(ParseCsvNumber("1.5x", true, &value));
  EXPECT_FALSE(ParseCsvNumber("inf", true, &value));
  EXPECT_FALSE(ParseCsvNumber("", false, &value));
  EXPECT_TRUE(ParseCsvNumber("+3", false, &value));
  EXPECT_EQ(value, 3.0);
}

TEST(CsvTest, MissingAndEmptyFiles) {
  TempDir dir;
  EXPECT_THROW(ReadCsv(dir.File("absent.csv")), InputError);
  EXPECT_THROW(ReadCsv(dir.Write("empty.csv", "")), InputError);
}

TEST(CsvTest, WhitespaceSeparated) {
  const auto cells = SplitCsvLine("1  2.5\t-3 ", true);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[2], "-3");
}

}  // namespace
}  // namespace hoverlab
