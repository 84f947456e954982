// Sweep files: each form of [vary], replicas and seeds, [derived], a base config file, and an
// error for each kind of mistake that names the file, the line and the key.

#include "sweep/spec.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "io/config.hpp"

namespace boidloop::sweep {
namespace {

namespace fs = std::filesystem;

SweepSpec parse(std::string_view text) {
  return parse_sweep_spec(text, "s.toml");
}

// The message of the io::ConfigError that parsing `text` throws.
std::string error_of(std::string_view text) {
  try {
    parse(text);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

::testing::AssertionResult Mentions(const std::string& message,
                                    std::initializer_list<std::string_view> parts) {
  for (const auto part : parts)
    if (message.find(part) == std::string::npos)
      return ::testing::AssertionFailure() << "'" << message << "' lacks '" << part << "'";
  return ::testing::AssertionSuccess();
}

TEST(SweepSpec, DefaultsWithoutAnyTable) {
  const SweepSpec s = parse("");
  EXPECT_EQ(s.name, "s");  // the file's stem
  EXPECT_EQ(s.replicas, 1);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_FALSE(s.trajectories);
  EXPECT_EQ(s.combine, Combine::product);
  EXPECT_TRUE(s.vary.empty());
  EXPECT_EQ(s.base.n_boids, Params{}.n_boids);
}

TEST(SweepSpec, SweepTableAndBase) {
  const SweepSpec s = parse(
      "[sweep]\nname = \"fig\"\nreplicas = 3\nseed = 42\ntrajectories = true\n"
      "[base.model]\nn_boids = 50\nmass_ratio = 2\n[base.run]\nt_max = 1.5\nstart = \"still\"\n"
      "[base.analysis]\nwindow = 0.5\n");
  EXPECT_EQ(s.name, "fig");
  EXPECT_EQ(s.replicas, 3);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_TRUE(s.trajectories);
  EXPECT_EQ(s.base.n_boids, 50);
  EXPECT_DOUBLE_EQ(s.base.mass_ratio, 2.0);
  EXPECT_DOUBLE_EQ(s.base.t_max, 1.5);
  EXPECT_EQ(s.base.start, Start::still);
  EXPECT_DOUBLE_EQ(s.base.window, 0.5);
  EXPECT_EQ(s.base_lines.at("n_boids"), 7u);
}

TEST(SweepSpec, GeometricSeriesOfTableII) {
  const SweepSpec s = parse("[vary.alpha_bend]\nfirst = 1e-4\nfactor = 1.7\ncount = 11\n");
  ASSERT_EQ(s.vary.size(), 1u);
  EXPECT_EQ(s.vary[0].key, "alpha_bend");
  EXPECT_EQ(s.vary[0].line, 1u);
  ASSERT_EQ(s.vary[0].values.size(), 11u);
  EXPECT_DOUBLE_EQ(s.vary[0].values[0], 1e-4);
  EXPECT_DOUBLE_EQ(s.vary[0].values[1], 1.7e-4);
  EXPECT_NEAR(s.vary[0].values[10], 1e-4 * std::pow(1.7, 10), 1e-15);
}

TEST(SweepSpec, LogAndLinearGridsHitBothEnds) {
  const SweepSpec s = parse(
      "[vary.d_align]\nlog = { min = 0.01, max = 1.0, count = 3 }\n"
      "[vary.mass_ratio]\nlinear = { min = 1, max = 2, count = 5 }\n");
  ASSERT_EQ(s.vary.size(), 2u);
  EXPECT_EQ(s.vary[0].key, "d_align");  // file order, not alphabetical
  EXPECT_EQ(s.vary[0].values, (std::vector<double>{0.01, 0.1, 1.0}));
  EXPECT_EQ(s.vary[1].values, (std::vector<double>{1, 1.25, 1.5, 1.75, 2}));
}

TEST(SweepSpec, IntegerKeysAreRoundedAndChoicesAreIndices) {
  const SweepSpec s = parse(
      "[vary.n_boids]\nlog = { min = 100, max = 1000, count = 3 }\n"
      "[vary.start]\nvalues = [\"rotating\", \"still\"]\n");
  EXPECT_EQ(s.vary[0].values, (std::vector<double>{100, 316, 1000}));
  ASSERT_EQ(s.vary[1].values.size(), 2u);
  EXPECT_EQ(choice_text(*find_key("start"), static_cast<int>(s.vary[1].values[0])), "rotating");
  EXPECT_EQ(choice_text(*find_key("start"), s.vary[1].values[1]), "still");
}

TEST(SweepSpec, DerivedKeys) {
  const SweepSpec s = parse(
      "[vary.n_boids]\nvalues = [100, 400]\n[derived]\nd_repel = \"0.1 * sqrt(n_boids / 400)\"\n");
  ASSERT_EQ(s.derived.size(), 1u);
  EXPECT_EQ(s.derived[0].key, "d_repel");
  EXPECT_EQ(s.derived[0].line, 4u);
  EXPECT_EQ(s.derived[0].expression.names(), std::vector<std::string>{"n_boids"});
}

TEST(SweepSpec, ZipNeedsEqualCounts) {
  EXPECT_EQ(parse("[sweep]\ncombine = \"zip\"\n[vary.n_boids]\nvalues = [10, 20]\n"
                  "[vary.mass_ratio]\nvalues = [1, 2]\n")
                .combine,
            Combine::zip);
  EXPECT_TRUE(Mentions(error_of("[sweep]\ncombine = \"zip\"\n[vary.n_boids]\nvalues = [10, 20]\n"
                                "[vary.mass_ratio]\nvalues = [1, 2, 3]\n"),
                       {"s.toml:5", "[vary.mass_ratio] has 3 values", "same count"}));
}

TEST(SweepSpec, BaseConfigFileRelativeToTheSweepFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("boidloop_spec_test_" + std::to_string(::getpid()) + "_" +
                                   std::to_string(std::random_device{}()));
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "base.toml") << "[model]\nn_boids = 77\n[run]\nt_max = 3\n";
  std::ofstream(dir / "sub" / "s.toml")
      << "[sweep]\nbase = \"../base.toml\"\n[base.run]\nt_max = 2\n";
  const SweepSpec s = read_sweep_spec((dir / "sub" / "s.toml").string());
  EXPECT_EQ(s.base.n_boids, 77);        // from the base file
  EXPECT_DOUBLE_EQ(s.base.t_max, 2.0);  // [base.run] over the base file
  fs::remove_all(dir);
}

// ---- Errors: each names file:line and the key ----

TEST(SweepSpec, UnknownKeysWithSuggestions) {
  EXPECT_TRUE(Mentions(error_of("[base.model]\nd_alig = 0.3\n"),
                       {"s.toml:2", "unknown key 'd_alig'", "did you mean 'd_align'"}));
  EXPECT_TRUE(Mentions(error_of("[vary.alpha_bnd]\nvalues = [1]\n"),
                       {"s.toml:1", "unknown key 'alpha_bnd' in [vary]", "'alpha_bend'"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nreplica = 2\n"),
                       {"s.toml:2", "unknown key 'replica' in [sweep]", "'replicas'"}));
  EXPECT_TRUE(Mentions(error_of("[swep]\nreplicas = 2\n"),
                       {"s.toml:1", "unknown table [swep]", "'sweep'"}));
  EXPECT_TRUE(Mentions(error_of("[base.modle]\nn_boids = 2\n"),
                       {"s.toml:1", "unknown table [base.modle]", "'model'"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_align]\nfirst = 0.1\nfactr = 2\ncount = 3\n"),
                       {"s.toml:3", "unknown key 'factr'", "'factor'"}));
}

TEST(SweepSpec, WrongTypesAndRanges) {
  EXPECT_TRUE(Mentions(error_of("[sweep]\nreplicas = \"two\"\n"),
                       {"s.toml:2", "[sweep] replicas = \"two\"", "integer"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nreplicas = 0\n"),
                       {"s.toml:2", "[sweep] replicas = 0", "[1, 1000000]"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\ncombine = \"cross\"\n"),
                       {"s.toml:2", "combine = \"cross\"", "\"product\" or \"zip\""}));
  EXPECT_TRUE(
      Mentions(error_of("[base.model]\nn_boids = 0\n"), {"s.toml:2", "[base.model] n_boids = 0"}));
  EXPECT_TRUE(Mentions(error_of("[base.run]\nn_boids = 10\n"),
                       {"s.toml:2", "'n_boids' belongs in [base.model]"}));
  EXPECT_TRUE(
      Mentions(error_of("[vary.d_align]\nvalues = [0.1, -0.2]\n"),
               {"s.toml:2", "[vary.d_align] value: d_align = -0.2", "must be in [1e-06, 1000]"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_align]\nvalues = []\n"),
                       {"s.toml:2", "[vary.d_align] values = []", "empty"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_align]\nlog = { min = 0, max = 1, count = 3 }\n"),
                       {"s.toml:2", "[vary.d_align] log.min = 0", "min > 0"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_align]\nlinear = { min = 2, max = 1, count = 3 }\n"),
                       {"s.toml:2", "[vary.d_align] linear", "min must be <= max"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_align]\nlinear = { min = 0.1, max = 1 }\n"),
                       {"s.toml:2", "'count' is missing"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_align]\nfirst = 0.1\nfactor = 2\n"),
                       {"s.toml:1", "[vary.d_align]", "'count' is missing"}));
  EXPECT_TRUE(Mentions(error_of("[vary.start]\nfirst = 1\nfactor = 2\ncount = 2\n"),
                       {"s.toml:1", "start is a choice", "as a list"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_align]\nvalues = [0.1]\nfirst = 0.1\n"),
                       {"s.toml:1", "exactly one of", "found values and first"}));
}

TEST(SweepSpec, SeedsAreTheSweepsToSet) {
  EXPECT_TRUE(Mentions(error_of("[base.run]\nseed = 3\n"), {"s.toml:2", "[base.run] seed"}));
  EXPECT_TRUE(Mentions(error_of("[vary.seed]\nvalues = [1, 2]\n"),
                       {"s.toml:1", "[vary.seed]", "replicas"}));
}

TEST(SweepSpec, StartsAreDistinctSpellingsOfStart) {
  const SweepSpec s = parse("[sweep]\nreplicas = 4\nstarts = [\"rotating\", \"still\"]\n");
  EXPECT_EQ(s.replicas, 4);
  ASSERT_EQ(s.starts.size(), 2u);
  EXPECT_EQ(s.starts[0], static_cast<int>(Start::rotating));
  EXPECT_EQ(s.starts[1], static_cast<int>(Start::still));
  EXPECT_TRUE(parse("").starts.empty());
  EXPECT_TRUE(Mentions(error_of("[sweep]\nstarts = [\"spinning\"]\n"),
                       {"s.toml:2", "[sweep] starts", "\"spinning\"", "rotating|still"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nstarts = [\"still\", \"still\"]\n"), {"twice"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nstarts = []\n"), {"non-empty list"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nstarts = \"still\"\n"), {"non-empty list"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nstarts = [\"still\"]\n[vary.start]\nvalues = "
                                "[\"rotating\"]\n"),
                       {"s.toml:3", "[vary.start]", "[sweep] starts"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nstarts = [\"still\"]\n[base.run]\nstart = \"still\"\n"),
                       {"s.toml:4", "[base.run] start", "[sweep] starts"}));
}

TEST(SweepSpec, RefineNamesAPositiveVariedKey) {
  const SweepSpec s = parse(
      "[sweep]\nrefine = { key = \"d_align\", until_factor = 1.5 }\n[vary.d_align]\n"
      "values = [0.01, 1]\n");
  EXPECT_EQ(s.refine.key, "d_align");
  EXPECT_EQ(s.refine.until_factor, 1.5);
  EXPECT_FALSE(parse("").refine.on());
  EXPECT_EQ(parse("[sweep]\nrefine = { key = \"d_align\" }\n[vary.d_align]\nvalues = [1, 2]\n")
                .refine.until_factor,
            1.25);
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = { key = \"d_align\" }\n"),
                       {"s.toml:2", "refine.key = \"d_align\"", "not a [vary] key"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = { key = \"inner_radius\" }\n"
                                "[vary.inner_radius]\nvalues = [0, 0.5]\n"),
                       {"s.toml:3", "[vary.inner_radius]", "values > 0"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = { key = \"d_align\", until_factor = 1 }\n"),
                       {"s.toml:2", "until_factor = 1", "(1, 1000000]"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = { key = \"start\" }\n[vary.start]\n"
                                "values = [\"still\"]\n"),
                       {"choice key"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = { until_factor = 2 }\n"), {"has no key"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = { key = \"d_align\", by = 2 }\n"),
                       {"unknown key 'by'"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = \"d_align\"\n"), {"must be a table"}));
  EXPECT_TRUE(Mentions(
      error_of("[sweep]\ncombine = \"zip\"\nrefine = { key = \"d_align\" }\n[vary.d_align]\n"
               "values = [1, 2]\n[vary.d_repel]\nvalues = [0.1, 0.2]\n"),
      {"combine = \"product\""}));
}

TEST(SweepSpec, DerivedKeyErrors) {
  EXPECT_TRUE(Mentions(error_of("[derived]\nd_repel = \"0.1 * sqrt(n_boid / 400)\"\n"),
                       {"s.toml:2", "[derived] d_repel", "unknown key 'n_boid'", "'n_boids'"}));
  EXPECT_TRUE(Mentions(error_of("[derived]\nd_repel = \"0.1 * (n_boids\"\n"),
                       {"s.toml:2", "[derived] d_repel", "column", "expected ')'"}));
  EXPECT_TRUE(Mentions(error_of("[derived]\nd_repel = 0.1\n"),
                       {"s.toml:2", "[derived] d_repel = 0.1", "expression in quotes"}));
  EXPECT_TRUE(Mentions(error_of("[vary.d_repel]\nvalues = [0.1]\n[derived]\nd_repel = \"1\"\n"),
                       {"s.toml:4", "d_repel is also varied", "line 1"}));
  EXPECT_TRUE(Mentions(error_of("[derived]\nd_repel = \"d_align\"\nd_align = \"0.2\"\n"),
                       {"s.toml:2", "uses d_align, which is derived after it"}));
  EXPECT_TRUE(Mentions(error_of("[derived]\nstart = \"1\"\n"), {"s.toml:2", "cannot be derived"}));
  EXPECT_TRUE(
      Mentions(error_of("[derived]\nmass_profile = \"1\"\n"), {"s.toml:2", "cannot be derived"}));
  EXPECT_TRUE(Mentions(error_of("[derived]\nd_repel = \"mass_profile\"\n"),
                       {"s.toml:2", "'mass_profile' is a text, not a number"}));
}

TEST(SweepSpec, AProfileIsSetInTheBaseOrVariedAsAListOfTexts) {
  const SweepSpec spec =
      parse_sweep_spec("[base.model]\nalpha_bend_profile = \"1 - 0.9*(s < 0.25)\"\n", "s.toml");
  EXPECT_EQ(spec.base.alpha_bend_profile, "1 - 0.9*(s < 0.25)");
  const SweepSpec varied = parse(
      "[base.model]\nn_nodes = 5\n[vary.mass_profile]\nvalues = [\"1\", \"1 + s\", [1, 2, 2, "
      "1, 1]]\n");
  ASSERT_EQ(varied.vary.size(), 1u);
  EXPECT_EQ(varied.vary[0].texts, (std::vector<std::string>{"1", "1 + s", "1, 2, 2, 1, 1"}));
  EXPECT_EQ(varied.vary[0].values, (std::vector<double>{0, 1, 2}));  // indices of the texts
  EXPECT_TRUE(Mentions(error_of("[vary.mass_profile]\nlog = { min = 1, max = 2, count = 2 }\n"),
                       {"s.toml:1", "mass_profile is a text", "give its values as a list"}));
  EXPECT_TRUE(Mentions(error_of("[vary.mass_profile]\nvalues = [2]\n"),
                       {"s.toml:2", "[vary.mass_profile] value"}));
  EXPECT_TRUE(Mentions(error_of("[vary.mass_profile]\nvalues = []\n"),
                       {"s.toml:2", "non-empty list of texts"}));
  EXPECT_TRUE(Mentions(error_of("[sweep]\nrefine = { key = \"mass_profile\", until_factor = 2 }\n"
                                "[vary.mass_profile]\nvalues = [\"1\", \"s\"]\n"),
                       {"refine.key", "a text key has nothing between"}));
}

TEST(SweepSpec, MalformedTomlAndMissingFile) {
  EXPECT_TRUE(Mentions(error_of("[sweep]\nreplicas = = 2\n"), {"s.toml:2", "malformed TOML"}));
  try {
    read_sweep_spec("/nonexistent/sweep.toml");
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_TRUE(Mentions(e.what(), {"cannot read '/nonexistent/sweep.toml'"}));
  }
}

TEST(SweepSpec, TooManyRuns) {
  EXPECT_TRUE(Mentions(error_of("[sweep]\nreplicas = 1000\n[vary.d_align]\n"
                                "log = { min = 0.01, max = 1, count = 100000 }\n"),
                       {"runs; at most 10000000"}));
}

}  // namespace
}  // namespace boidloop::sweep
