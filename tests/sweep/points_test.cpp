// The runs of a sweep: order of the combinations, derived seeds, derived keys, directory names,
// and the errors of a point whose keys do not go together.

#include "sweep/points.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <string_view>

#include "io/config.hpp"

namespace boidloop::sweep {
namespace {

std::vector<RunPoint> runs_of(std::string_view text) {
  return expand(parse_sweep_spec(text, "s.toml"));
}

std::string error_of(std::string_view text) {
  try {
    runs_of(text);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepPoints, ProductFirstKeySlowest) {
  const auto runs =
      runs_of("[vary.n_boids]\nvalues = [10, 20]\n[vary.mass_ratio]\nvalues = [1, 2, 3]\n");
  ASSERT_EQ(runs.size(), 6u);
  const int boids[] = {10, 10, 10, 20, 20, 20};
  const double mass[] = {1, 2, 3, 1, 2, 3};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(runs[i].index, i);
    EXPECT_EQ(runs[i].params.n_boids, boids[i]);
    EXPECT_DOUBLE_EQ(runs[i].params.mass_ratio, mass[i]);
    ASSERT_EQ(runs[i].varied.size(), 2u);
    EXPECT_EQ(runs[i].varied[0].first, "n_boids");
    EXPECT_DOUBLE_EQ(runs[i].varied[1].second, mass[i]);
  }
  EXPECT_EQ(runs[5].dir_name, "p0005-r0");
}

TEST(SweepPoints, ZipPairsTheIthValues) {
  const auto runs = runs_of(
      "[sweep]\ncombine = \"zip\"\n[vary.n_boids]\nvalues = [10, 20]\n"
      "[vary.mass_ratio]\nvalues = [1, 2]\n");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].params.n_boids, 20);
  EXPECT_DOUBLE_EQ(runs[1].params.mass_ratio, 2.0);
  EXPECT_EQ(point_count(parse_sweep_spec("[sweep]\ncombine = \"zip\"\n[vary.n_boids]\n"
                                         "values = [10, 20]\n",
                                         "s.toml")),
            2);
}

TEST(SweepPoints, ReplicasPointMajorWithDerivedSeeds) {
  const auto runs = runs_of("[sweep]\nreplicas = 3\nseed = 7\n[vary.n_boids]\nvalues = [10, 20]\n");
  ASSERT_EQ(runs.size(), 6u);
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(runs[i].index, i / 3);
    EXPECT_EQ(runs[i].replica, i % 3);
    EXPECT_EQ(runs[i].params.seed, derived_seed(7, i / 3, i % 3));
    seeds.insert(runs[i].params.seed);
  }
  EXPECT_EQ(seeds.size(), 6u);  // every run its own seed
  EXPECT_EQ(runs[4].dir_name, "p0001-r1");
}

TEST(SweepPoints, StartsRunEveryPointFromEachStartWithItsOwnSeeds) {
  const auto spec = parse_sweep_spec(
      "[sweep]\nreplicas = 2\nstarts = [\"rotating\", \"still\"]\n[vary.n_boids]\n"
      "values = [10, 20]\n",
      "s.toml");
  EXPECT_EQ(runs_per_point(spec), 4);
  const auto runs = expand(spec);
  ASSERT_EQ(runs.size(), 8u);
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(runs[i].index, i / 4);
    EXPECT_EQ(runs[i].replica, i % 4);
    EXPECT_EQ(runs[i].params.start, i % 4 < 2 ? Start::rotating : Start::still) << i;
    EXPECT_EQ(runs[i].params.seed, derived_seed(1, i / 4, i % 4));
    seeds.insert(runs[i].params.seed);
  }
  EXPECT_EQ(seeds.size(), 8u);
  EXPECT_EQ(runs[7].dir_name, "p0001-r3");
  EXPECT_EQ(runs_per_point(parse_sweep_spec("[sweep]\nreplicas = 3\n", "s.toml")), 3);
}

TEST(SweepPoints, DerivedSeedsDependOnBasePointAndReplicaOnly) {
  EXPECT_EQ(derived_seed(1, 2, 3), derived_seed(1, 2, 3));
  EXPECT_NE(derived_seed(1, 2, 3), derived_seed(2, 2, 3));
  EXPECT_NE(derived_seed(1, 2, 3), derived_seed(1, 3, 2));
  EXPECT_NE(derived_seed(1, 0, 1), derived_seed(1, 1, 0));
  // Seeds are exact in a double (summary.json and the tables store them as numbers).
  for (int p = 0; p < 50; ++p) EXPECT_LT(derived_seed(99, p, 0), std::uint64_t{1} << 53);
}

TEST(SweepPoints, DerivedKeyOfFig2c) {
  const auto runs = runs_of(
      "[vary.n_boids]\nvalues = [100, 400, 1600]\n[derived]\n"
      "d_repel = \"0.1 * sqrt(n_boids / 400)\"\n");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_DOUBLE_EQ(runs[0].params.d_repel, 0.05);
  EXPECT_DOUBLE_EQ(runs[1].params.d_repel, 0.1);
  EXPECT_DOUBLE_EQ(runs[2].params.d_repel, 0.2);
  ASSERT_EQ(runs[2].derived.size(), 1u);
  EXPECT_EQ(runs[2].derived[0].first, "d_repel");
  EXPECT_DOUBLE_EQ(runs[2].derived[0].second, 0.2);
}

TEST(SweepPoints, ChoiceKeysAndTrajectories) {
  const auto runs = runs_of("[vary.start]\nvalues = [\"still\", \"rotating\"]\n");
  EXPECT_EQ(runs[0].params.start, Start::still);
  EXPECT_EQ(runs[1].params.start, Start::rotating);
  EXPECT_EQ(runs[0].params.gsd_every, 0);  // trajectories off unless asked
  const auto with = runs_of("[sweep]\ntrajectories = true\n[base.run]\ngsd_every = 7\n");
  EXPECT_EQ(with[0].params.gsd_every, 7);
  const auto with_default = runs_of("[sweep]\ntrajectories = true\n[base.run]\ngsd_every = 0\n");
  EXPECT_EQ(with_default[0].params.gsd_every, Params{}.gsd_every);
}

TEST(SweepPoints, AVariedProfileIsEachPointsTextAndIsEvaluatedOnItsLoop) {
  const auto runs = runs_of(
      "[vary.alpha_bend_profile]\nvalues = [\"1\", \"1 - 0.9*(s < 0.25)\"]\n"
      "[vary.n_boids]\nvalues = [10, 20]\n");
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].params.alpha_bend_profile, "1");
  EXPECT_EQ(runs[3].params.alpha_bend_profile, "1 - 0.9*(s < 0.25)");
  EXPECT_EQ(runs[3].varied[0].first, "alpha_bend_profile");
  EXPECT_EQ(runs[3].varied[0].second, 1.0);  // the text's index
  // A list of per-node factors that does not fit a point's loop: the file, the line, the point.
  const std::string err = error_of(
      "[vary.n_nodes]\nvalues = [5, 6]\n[vary.mass_profile]\nvalues = [[1, 2, 2, 1, 1]]\n");
  EXPECT_NE(err.find("s.toml:3"), std::string::npos) << err;
  EXPECT_NE(err.find("point 1"), std::string::npos) << err;
  EXPECT_NE(err.find("mass_profile"), std::string::npos) << err;
}

TEST(SweepPoints, NoVariedKeyIsOnePoint) {
  const auto runs = runs_of("[sweep]\nreplicas = 2\n");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].dir_name, "p0000-r0");
  EXPECT_EQ(runs[1].dir_name, "p0000-r1");
}

TEST(SweepPoints, PointBreakingACrossKeyRule) {
  const std::string e =
      error_of("[base.run]\ninit_radius = 0.9\n[vary.inner_radius]\nvalues = [0.5, 0.95]\n");
  EXPECT_NE(e.find("s.toml:3: at point 1 (inner_radius = 0.95)"), std::string::npos) << e;
  EXPECT_NE(e.find("must be < init_radius"), std::string::npos) << e;
}

TEST(SweepPoints, PointBreakingTheStabilityLimit) {
  const std::string e = error_of("[vary.dt]\nvalues = [0.005, 0.2]\n");
  EXPECT_NE(e.find("s.toml:1: at point 1 (dt = 0.2)"), std::string::npos) << e;
  EXPECT_NE(e.find("stability limit"), std::string::npos) << e;
  EXPECT_NE(e.find("allow_unstable = true"), std::string::npos) << e;
}

TEST(SweepPoints, AllowUnstableRunsPointsBeyondTheLimit) {
  const auto runs = runs_of("[sweep]\nallow_unstable = true\n[vary.dt]\nvalues = [0.005, 0.2]\n");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].params.dt, 0.2);
  EXPECT_NE(error_of("[sweep]\nallow_unstable = 1\n").find("true or false"), std::string::npos);
}

TEST(SweepPoints, DerivedValueOutOfRange) {
  const std::string e = error_of("[vary.n_boids]\nvalues = [100]\n[derived]\nd_repel = \"-1\"\n");
  EXPECT_NE(e.find("s.toml:4: [derived] d_repel = \"-1\" at point 0 (n_boids = 100)"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace boidloop::sweep
