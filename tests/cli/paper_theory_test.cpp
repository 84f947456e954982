#include "cli/paper_theory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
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

}  // namespace
}  // namespace boidloop::cli
