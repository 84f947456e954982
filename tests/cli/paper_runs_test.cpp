#include "cli/paper_runs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli/cli_test_support.hpp"
#include "sweep/sweep.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliTest;
using testing::contains;

fs::path preset(const std::string& name, bool quick = false) {
  const fs::path dir = fs::path(BOIDLOOP_SOURCE_DIR) / "configs" / "paper";
  return (quick ? dir / "quick" : dir) / (name + ".toml");
}

// Table II: value_i = first * factor^(i-1), 11 runs, with the start and fixed differences of
// docs/model.md's table.
struct Series {
  const char* name;
  const char* key;
  double first, factor;
  bool still;
};

TEST(PaperPresets, EveryTableIISeriesHasItsElevenValues) {
  for (const Series& s :
       {Series{"fig1a", "alpha_bend", 1e-4, 1.7, false},
        Series{"fig1b", "alpha_bend", 1e-4, 1.7, false},
        Series{"fig1c", "mass_ratio", 1, 1.5, false}, Series{"fig1d", "d_align", 0.01, 1.6, true},
        Series{"fig1e", "u_repel", 0.03, 1.5, false}}) {
    const sweep::SweepSpec spec = sweep::read_sweep_spec(preset(s.name).string());
    ASSERT_EQ(spec.vary.size(), 1u) << s.name;
    EXPECT_EQ(spec.vary[0].key, s.key) << s.name;
    ASSERT_EQ(spec.vary[0].values.size(), 11u) << s.name;
    for (int i = 0; i < 11; ++i)
      EXPECT_NEAR(spec.vary[0].values[i], s.first * std::pow(s.factor, i), 1e-12 * s.first)
          << s.name << " i = " << i;
    EXPECT_EQ(spec.base.t_max, 50) << s.name;
    EXPECT_EQ(spec.base.start == Start::still, s.still) << s.name;
    EXPECT_EQ(spec.base.d_repel, std::string(s.name) == "fig1b" ? 0.35 : 0.1) << s.name;
  }
}

TEST(PaperPresets, Fig2GridsSpanTheRangesOfTableII) {
  struct Grid {
    const char* name;
    const char* key;
    double lo, hi, align_hi;
  };
  for (const Grid& g :
       {Grid{"fig2a", "d_repel", 0.04, 0.4, 3.3}, Grid{"fig2b", "mass_ratio", 1, 32, 3.3},
        Grid{"fig2c", "n_boids", 100, 800, 1.3}}) {
    const sweep::SweepSpec spec = sweep::read_sweep_spec(preset(g.name).string());
    ASSERT_EQ(spec.vary.size(), 2u) << g.name;
    EXPECT_EQ(spec.vary[0].key, g.key);
    EXPECT_EQ(spec.vary[1].key, "d_align");
    const auto& y = spec.vary[0].values;
    const auto& x = spec.vary[1].values;
    EXPECT_EQ(*std::min_element(y.begin(), y.end()), g.lo) << g.name;
    EXPECT_EQ(*std::max_element(y.begin(), y.end()), g.hi) << g.name;
    EXPECT_NEAR(x.front(), 0.01, 1e-12) << g.name;
    EXPECT_NEAR(x.back(), g.align_hi, 1e-12) << g.name;
    // A coarse grid, refined along d_align, from both starts with at least 4 runs a point.
    EXPECT_GE(x.size(), 5u) << g.name;
    EXPECT_EQ(spec.refine.key, "d_align") << g.name;
    EXPECT_LE(spec.refine.until_factor, 1.5) << g.name;
    EXPECT_EQ(spec.starts,
              (std::vector<int>{static_cast<int>(Start::rotating), static_cast<int>(Start::still)}))
        << g.name;
    EXPECT_GE(sweep::runs_per_point(spec), 4) << g.name;
  }
}

TEST(PaperPresets, Fig2cDerivesTheRepelDistanceFromTheBoidNumber) {
  const sweep::SweepSpec spec = sweep::read_sweep_spec(preset("fig2c").string());
  for (const sweep::RunPoint& p : sweep::expand(spec))
    EXPECT_NEAR(p.params.d_repel, 0.1 * std::sqrt(p.params.n_boids / 400.0), 1e-12);
}

TEST(PaperPresets, Fig4HasTheFiveSetsOfFig3) {
  for (bool quick : {false, true}) {
    const auto points = sweep::expand(sweep::read_sweep_spec(preset("fig4", quick).string()));
    ASSERT_EQ(points.size(), 5u);
    const double ratio[] = {3, 10, 25, 10, 10}, bend[] = {1e-3, 1e-3, 1e-3, 1e-2, 1e-4};
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(points[i].params.mass_ratio, ratio[i]);
      EXPECT_EQ(points[i].params.alpha_bend, bend[i]);
      EXPECT_TRUE(points[i].params.start == Start::rotating);
    }
  }
}

// Each quick preset is a subset of its full one: the same series, fewer values, shorter runs.
TEST(PaperPresets, QuickPresetsAreReducedVersionsOfTheFullOnes) {
  for (const char* name : {"fig1a", "fig1b", "fig1c", "fig1d", "fig1e", "fig2a", "fig2b", "fig2c",
                           "fig4", "scaling_n", "scaling_mass"}) {
    const sweep::SweepSpec full = sweep::read_sweep_spec(preset(name).string());
    const sweep::SweepSpec quick = sweep::read_sweep_spec(preset(name, true).string());
    EXPECT_EQ(quick.name, full.name);
    ASSERT_EQ(quick.vary.size(), full.vary.size()) << name;
    for (std::size_t k = 0; k < full.vary.size(); ++k)
      EXPECT_EQ(quick.vary[k].key, full.vary[k].key) << name;
    EXPECT_LE(sweep::expand(quick).size(), sweep::expand(full).size()) << name;
    EXPECT_LT(quick.base.t_max, full.base.t_max) << name;
    EXPECT_TRUE(quick.base.start == full.base.start) << name;
    EXPECT_EQ(quick.base.d_repel, full.base.d_repel) << name;
    EXPECT_EQ(quick.starts, full.starts) << name;
    EXPECT_EQ(quick.refine.key, full.refine.key) << name;
  }
}

TEST(PaperPresets, ScalingsSpanAFactor64InNBoidsAndAreRefined) {
  const sweep::SweepSpec n = sweep::read_sweep_spec(preset("scaling_n").string());
  ASSERT_EQ(n.vary.size(), 2u);
  EXPECT_EQ(n.vary[0].key, "n_boids");
  const auto& boids = n.vary[0].values;
  EXPECT_EQ(
      *std::max_element(boids.begin(), boids.end()) / *std::min_element(boids.begin(), boids.end()),
      64);
  const sweep::SweepSpec m = sweep::read_sweep_spec(preset("scaling_mass").string());
  EXPECT_EQ(m.vary[0].key, "mass_ratio");
  for (const sweep::SweepSpec* s : {&n, &m}) {
    EXPECT_EQ(s->vary[1].key, "d_align");
    EXPECT_EQ(s->refine.key, "d_align");
    EXPECT_EQ(s->base.t_max, 50);
  }
}

// A preset of two 2 t_R runs in a source tree of the test's own.
class PaperRuns : public CliTest {
 protected:
  PaperContext context() {
    write("src/configs/default.toml",
          testing::read_file(fs::path(BOIDLOOP_SOURCE_DIR) / "configs" / "default.toml"));
    write("src/configs/paper/tiny.toml",
          "[sweep]\nname = \"tiny\"\nbase = \"../default.toml\"\n[base.model]\nn_boids = 50\n"
          "[base.run]\nt_max = 2\ngsd_every = 0\n[vary.alpha_bend]\nvalues = [1e-3, 1e-2]\n");
    fs::create_directories(path("src/scripts/paper"));
    PaperContext ctx;
    ctx.tools = find_paper_tools(path("src").string());
    ctx.out = path("out");
    ctx.jobs = 2;
    ctx.quiet = true;
    return ctx;
  }
};

TEST_F(PaperRuns, RunsEveryPointAndReusesFinishedRuns) {
  const PaperContext ctx = context();
  const std::vector<PresetRun> runs = run_preset(ctx, "tiny");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].index, 1);
  EXPECT_EQ(runs[1].varied, (std::vector<std::pair<std::string, double>>{{"alpha_bend", 1e-2}}));
  EXPECT_EQ(runs[1].record.param("alpha_bend"), 1e-2);
  EXPECT_EQ(runs[0].record.dir.parent_path(), ctx.runs_dir() / "tiny");
  const fs::path summary = runs[0].record.dir / "summary.json";
  const auto written = fs::last_write_time(summary);
  const std::vector<PresetRun> again = run_preset(ctx, "tiny");
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(fs::last_write_time(summary), written) << "a finished run was run again";
}

TEST_F(PaperRuns, QuickRunsGoToTheirOwnFolder) {
  PaperContext ctx = context();
  EXPECT_EQ(ctx.runs_dir(), path("out") / "runs");
  ctx.quick = true;
  EXPECT_EQ(ctx.runs_dir(), path("out") / "runs-quick");
  EXPECT_EQ(ctx.preset("tiny"), path("src") / "configs" / "paper" / "quick" / "tiny.toml");
}

TEST_F(PaperRuns, MissingPresetIsNamed) {
  const PaperContext ctx = context();
  try {
    run_preset(ctx, "none");
    FAIL() << "no throw";
  } catch (const PaperError& e) {
    EXPECT_TRUE(contains(e.what(), "preset " + ctx.preset("none").string() + " is missing"))
        << e.what();
  }
}

}  // namespace
}  // namespace boidloop::cli
