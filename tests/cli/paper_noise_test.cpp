#include "cli/paper_noise.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace boidloop::cli {
namespace {

PresetRun noise_run(int index, double noise_rot, double d_align, const std::string& flock) {
  PresetRun run;
  run.index = index;
  run.varied = {{"noise_rot", noise_rot}, {"d_align", d_align}};
  run.record.status = "completed";
  run.record.flock = flock;
  run.record.params = {{"start", "still"}};
  return run;
}

std::vector<std::string> lines_of(const CsvTable& t) {
  std::istringstream in(t.text());
  std::vector<std::string> out;
  for (std::string s; std::getline(in, s);) out.push_back(s);
  return out;
}

TEST(PaperNoise, TheTwoPresetsTableIsDensityFirst) {
  EXPECT_EQ(noise_presets(), (std::vector<std::string>{"noise", "noise_sparse"}));
}

TEST(PaperNoise, EachRowGivesWhereTheGasEndsAndWhereTheBulletStarts) {
  // Quiet row: gas, circulating, bullet along d_align. Noisy row: gas up to 0.2, then a
  // sloshing flock, no bullet. Loudest row: gas everywhere, so no line at all.
  const std::vector<PresetRun> runs{
      noise_run(0, 0, 0.01, "gas"),   noise_run(1, 0, 0.2, "circulating"),
      noise_run(2, 0, 1.3, "bullet"), noise_run(3, 0.8, 0.01, "gas"),
      noise_run(4, 0.8, 0.2, "gas"),  noise_run(5, 0.8, 1.3, "sloshing"),
      noise_run(6, 3, 0.01, "gas"),   noise_run(7, 3, 0.2, "gas"),
      noise_run(8, 3, 1.3, "gas")};
  CsvTable t({"preset", "n_boids", "density", "noise_rot", "noise_per_density", "line",
              "d_align_lo", "d_align_hi"});
  add_noise_lines(t, "noise_sparse", 100, preset_points(runs));
  EXPECT_EQ(lines_of(t), (std::vector<std::string>{
                             "preset,n_boids,density,noise_rot,noise_per_density,line,d_align_lo,"
                             "d_align_hi",
                             "noise_sparse,100,0.25,0,0,gas_end,0.01,0.2",
                             "noise_sparse,100,0.25,0.8,3.2,gas_end,0.2,1.3",
                             "noise_sparse,100,0.25,0,0,bullet_start,0.2,1.3"}));
}

}  // namespace
}  // namespace boidloop::cli
