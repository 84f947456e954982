#include "cli/paper_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;

TEST(PaperTable, TextIsTheHeaderThenOneLinePerRow) {
  CsvTable t({"a", "b"});
  t.add({"1", "x"});
  t.add({"2", "y"});
  EXPECT_EQ(t.text(), "a,b\n1,x\n2,y\n");
  EXPECT_EQ(t.rows(), 2u);
}

TEST(PaperTable, RowOfTheWrongWidthIsRefused) {
  CsvTable t({"a", "b"});
  EXPECT_THROW(t.add({"1"}), std::invalid_argument);
  EXPECT_EQ(t.rows(), 0u);
}

TEST(PaperTable, NumbersKeepTenDigitsAndSpellNonFiniteValues) {
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(1.0 / 3), "0.3333333333");
  EXPECT_EQ(csv_number(1e-4), "0.0001");
  EXPECT_EQ(csv_number(std::nan("")), "nan");
  EXPECT_EQ(csv_number(-INFINITY), "-inf");
}

using PaperTableFile = CliTest;

TEST_F(PaperTableFile, WrittenTableReadsBackByColumnName) {
  CsvTable t({"t", "name", "v"});
  t.add({"0", "a", csv_number(0.25)});
  t.add({"1", "b", "nan"});
  t.write(path("t.csv"));
  EXPECT_FALSE(std::filesystem::exists(path("t.csv.tmp")));
  const auto cols = read_csv_columns(path("t.csv"), {"v", "t"});
  ASSERT_EQ(cols.size(), 2u);
  EXPECT_EQ(cols[1], (std::vector<double>{0, 1}));
  EXPECT_EQ(cols[0][0], 0.25);
  EXPECT_TRUE(std::isnan(cols[0][1]));
}

TEST_F(PaperTableFile, ReadingErrorsNameTheFileColumnAndLine) {
  write("bad.csv", "t,v\n0,1\n1,oops\n");
  try {
    read_csv_columns(path("bad.csv"), {"v"});
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "bad.csv:3: column 'v' = 'oops' is not a number")) << e.what();
  }
  try {
    read_csv_columns(path("bad.csv"), {"w"});
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "no column 'w'")) << e.what();
  }
  EXPECT_THROW(read_csv_columns(path("none.csv"), {"t"}), std::runtime_error);
}

}  // namespace
}  // namespace boidloop::cli
