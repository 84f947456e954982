// results.csv / results.jsonl on disk: appends, the keys found on reopening, a torn last line
// dropped, a changed header refused, and the final sorted table with the last row per run.

#include "sweep/results_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>

#include "io/config.hpp"

namespace boidloop::sweep {
namespace {

namespace fs = std::filesystem;

class ResultsFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("boidloop_results_file_test_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string read(const fs::path& p) const {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void append_raw(const fs::path& p, const std::string& text) const {
    std::ofstream(p, std::ios::binary | std::ios::app) << text;
  }
  // results.jsonl with `rows` appended in order.
  std::unique_ptr<ResultsFile> jsonl_of(std::initializer_list<ResultRow> rows) const {
    auto f = std::make_unique<ResultsFile>(dir_ / "results.jsonl", ResultsFile::Kind::jsonl, "");
    for (const ResultRow& r : rows) f->append(r);
    return f;
  }

  ResultRow row(int point, int replica, const std::string& status = "completed") const {
    ResultRow r = failed_row(spec_, runs_[point * 2 + replica], "");
    r["status"] = status;
    return r;
  }

  fs::path dir_;
  SweepSpec spec_ =
      parse_sweep_spec("[sweep]\nreplicas = 2\n[vary.n_boids]\nvalues = [10, 20]\n", "s.toml");
  std::vector<RunPoint> runs_ = expand(spec_);
};

TEST_F(ResultsFileTest, NewCsvHasTheHeaderAndAppendsRows) {
  const fs::path p = dir_ / "results.csv";
  {
    ResultsFile f(p, ResultsFile::Kind::csv, csv_header(spec_));
    EXPECT_FALSE(f.has({0, 0}));
    f.append(row(1, 0));
    f.append(row(0, 1));
    EXPECT_TRUE(f.has({1, 0}));
    EXPECT_EQ(f.lines().size(), 2u);
  }
  EXPECT_EQ(read(p), csv_header(spec_) + csv_line(row(1, 0)) + csv_line(row(0, 1)));
  // Reopened: the rows are found again.
  const ResultsFile again(p, ResultsFile::Kind::csv, csv_header(spec_));
  EXPECT_TRUE(again.has({1, 0}));
  EXPECT_TRUE(again.has({0, 1}));
  EXPECT_FALSE(again.has({0, 0}));
}

TEST_F(ResultsFileTest, TornLastLineIsDropped) {
  for (const auto kind : {ResultsFile::Kind::csv, ResultsFile::Kind::jsonl}) {
    const fs::path p = dir_ / (kind == ResultsFile::Kind::csv ? "r.csv" : "r.jsonl");
    const std::string header = kind == ResultsFile::Kind::csv ? csv_header(spec_) : "";
    { ResultsFile(p, kind, header).append(row(0, 0)); }
    const std::string whole = read(p);
    const std::string line =
        kind == ResultsFile::Kind::csv ? csv_line(row(1, 1)) : jsonl_line(row(1, 1));
    append_raw(p, line.substr(0, line.size() / 2));  // killed in the middle of a write
    {
      ResultsFile f(p, kind, header);
      EXPECT_TRUE(f.has({0, 0}));
      EXPECT_FALSE(f.has({1, 1}));
      EXPECT_EQ(read(p), whole);
      f.append(row(1, 1));
    }
    EXPECT_EQ(read(p), whole + line);
  }
}

TEST_F(ResultsFileTest, ChangedHeaderIsRefused) {
  const fs::path p = dir_ / "results.csv";
  { ResultsFile(p, ResultsFile::Kind::csv, csv_header(spec_)); }
  try {
    ResultsFile(p, ResultsFile::Kind::csv, "point,replica,dir,seed,d_align,status\n");
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("results.csv: its header is not that of this sweep file"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ResultsFileTest, GarbageLineIsNamed) {
  const fs::path p = dir_ / "results.jsonl";
  append_raw(p, "not json\n");
  try {
    ResultsFile(p, ResultsFile::Kind::jsonl, "");
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("a line is not a results row: not json"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ResultsFileTest, FinishSortsAndKeepsTheLastRowPerRun) {
  const fs::path p = dir_ / "results.jsonl";
  // The retry of (0, 0) replaces its failed row.
  const auto file = jsonl_of({row(1, 1), row(0, 0, "failed"), row(1, 0), row(0, 0)});
  ResultsFile& f = *file;
  f.finish({{0, 0}, {0, 1}, {1, 0}, {1, 1}});
  EXPECT_EQ(read(p), jsonl_line(row(0, 0)) + jsonl_line(row(1, 0)) + jsonl_line(row(1, 1)));
  EXPECT_FALSE(fs::exists(dir_ / "results.jsonl.tmp"));
  f.append(row(0, 1));  // appends go on after finish
  EXPECT_EQ(f.lines().size(), 4u);
}

TEST_F(ResultsFileTest, LastRowsThenFinishRowsWriteTheGivenRows) {
  const fs::path p = dir_ / "results.jsonl";
  const auto file = jsonl_of({row(1, 0), row(0, 0, "failed"), row(0, 0)});
  ResultsFile& f = *file;
  std::vector<ResultRow> rows = f.last_rows({{0, 0}, {0, 1}, {1, 0}});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], row(0, 0));
  EXPECT_EQ(rows[1], row(1, 0));
  rows[1]["status"] = "amended";
  f.finish_rows(rows);
  EXPECT_EQ(read(p), jsonl_line(rows[0]) + jsonl_line(rows[1]));
  EXPECT_TRUE(f.has({1, 0}));
  EXPECT_FALSE(fs::exists(dir_ / "results.jsonl.tmp"));
}

}  // namespace
}  // namespace boidloop::sweep
