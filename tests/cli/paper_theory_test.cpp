#include "cli/paper_theory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/params.hpp"
#include "io/modes_csv.hpp"
#include "io/run_files.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(PaperTheory, ReadsBackTheModesARunWrote) {
  ModeSeries ms(40);
  for (int j = 0; j < 3; ++j) {
    ModeVector c(41, 0.0);
    c[0] = 1;
    for (int m = 1; m <= 40; ++m) c[m] = {0.001 * m + j, -0.002 * m * j};
    ms.append({10 * j, 0.05 * j, 0.01 * j, c});
  }
  const fs::path dir = fresh_dir("boidloop_paper_theory_modes");
  std::ofstream(io::RunFiles(dir).modes()) << io::modes_to_csv(ms);
  const ModeSeries back = read_mode_series(dir);
  ASSERT_EQ(back.samples().size(), 3u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(back.samples()[j].step, 10 * j);
    EXPECT_EQ(back.samples()[j].t, ms.samples()[j].t);
    EXPECT_EQ(back.samples()[j].rotation, ms.samples()[j].rotation);
    for (int m = 1; m <= 40; ++m) EXPECT_EQ(back.samples()[j].c[m], ms.samples()[j].c[m]) << m;
  }
  fs::remove_all(dir);
}

TEST(PaperTheory, AModesFileWithoutAColumnIsBadInput) {
  const fs::path dir = fresh_dir("boidloop_paper_theory_bad");
  std::ofstream(io::RunFiles(dir).modes()) << "step,t,loop_rotation,re_1\n0,0,0,1\n";
  try {
    read_mode_series(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("modes.csv:1"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Table I: the ring's curvature lowers m = 2 by a fifth, the 150-node stencil m = 38 by a
// fifth, and damping makes every root decay at gamma_damp / 2.
TEST(PaperTheory, CorrectionsOfTheDiscreteLoop) {
  const CsvTable t = corrections_table(Params{});
  ASSERT_EQ(t.rows(), 39u);
  std::istringstream in(t.text());
  std::string line;
  std::vector<std::vector<double>> rows;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  EXPECT_NEAR(rows[0][2], 0.773, 0.01);    // m = 2, continuum / Eq. (22)
  EXPECT_NEAR(rows[36][4], 0.815, 0.01);   // m = 38, 150 nodes / continuum
  EXPECT_NEAR(rows[10][6], -0.05, 1e-12);  // growth
  EXPECT_LT(rows[36][7], 0.85);            // the loop's phase velocity at m = 38, below v0
  EXPECT_GT(rows[36][8], 1.0);             // Eq. (24)'s, above
}

}  // namespace
}  // namespace boidloop::cli
