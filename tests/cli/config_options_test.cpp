// resolve_params and add_config_options: defaults, then the file, then each --set in order, then
// --seed, and validate() once at the end.

#include "cli/config_options.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "io/config.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::contains;

class ConfigOptionsTest : public testing::CliTest {
 protected:
  // Resolves with the config file `text` (written to dir()), the overrides and the seed.
  Params resolve(const std::string& text, std::vector<std::string> sets,
                 std::optional<std::uint64_t> seed = std::nullopt) const {
    ConfigOptions o;
    if (!text.empty()) o.config = write("config.toml", text).string();
    o.sets = std::move(sets);
    if (seed) o.seed = std::to_string(*seed);
    return resolve_params(o);
  }

  // The message of the ConfigError that resolving throws, or "" when it does not throw.
  std::string error_of(const std::string& text, std::vector<std::string> sets,
                       std::optional<std::uint64_t> seed = std::nullopt) const {
    try {
      resolve(text, std::move(sets), seed);
    } catch (const io::ConfigError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ConfigOptionsTest, NothingGivesTheDefaults) {
  EXPECT_EQ(resolve("", {}), Params{});
}

TEST_F(ConfigOptionsTest, FileIsApplied) {
  const Params p = resolve("[model]\nd_align = 0.5\nn_boids = 123\n[run]\nseed = 4\n", {});
  Params want;
  want.d_align = 0.5;
  want.n_boids = 123;
  want.seed = 4;
  EXPECT_EQ(p, want);
}

TEST_F(ConfigOptionsTest, SetOverridesTheFile) {
  const Params p = resolve("[model]\nd_align = 0.5\nu_repel = 0.3\n", {"d_align=0.7"});
  EXPECT_EQ(p.d_align, 0.7);
  EXPECT_EQ(p.u_repel, 0.3);
}

TEST_F(ConfigOptionsTest, SetsApplyInOrder) {
  const Params p = resolve("", {"d_align=0.3", "n_boids=20", "d_align=0.4"});
  EXPECT_EQ(p.d_align, 0.4);
  EXPECT_EQ(p.n_boids, 20);
}

TEST_F(ConfigOptionsTest, SetAcceptsTablePrefixAndBareChoice) {
  const Params p = resolve("", {"model.n_nodes=60", "run.start=still", "integrator=semi_implicit"});
  EXPECT_EQ(p.n_nodes, 60);
  EXPECT_EQ(p.start, Start::still);
  EXPECT_EQ(p.integrator, Integrator::semi_implicit);
}

TEST_F(ConfigOptionsTest, SeedComesAfterFileAndSets) {
  EXPECT_EQ(resolve("[run]\nseed = 5\n", {}).seed, 5u);
  EXPECT_EQ(resolve("[run]\nseed = 5\n", {"seed=6"}).seed, 6u);
  EXPECT_EQ(resolve("[run]\nseed = 5\n", {"seed=6"}, 9).seed, 9u);
  EXPECT_EQ(resolve("", {}, 0).seed, 0u);
}

TEST_F(ConfigOptionsTest, LargestSeedIsAccepted) {
  EXPECT_EQ(resolve("", {}, 9007199254740991u).seed, 9007199254740991u);
  EXPECT_NE(error_of("", {}, 9007199254740992u + 1), "");
}

TEST_F(ConfigOptionsTest, ValidateRunsAtTheEnd) {
  // Alone, inner_radius = 0.95 is >= init_radius = 0.9: an error...
  const std::string err = error_of("", {"inner_radius=0.95"});
  EXPECT_TRUE(contains(err, "inner_radius = 0.95")) << err;
  EXPECT_TRUE(contains(err, "init_radius = 0.9")) << err;
  // ...but a later --set may repair it, since the cross-key rule is checked only once.
  const Params p = resolve("", {"inner_radius=0.95", "init_radius=0.99"});
  EXPECT_EQ(p.inner_radius, 0.95);
  EXPECT_EQ(p.init_radius, 0.99);
  // And a later --set may break a valid combination.
  EXPECT_NE(error_of("", {"init_radius=0.99", "inner_radius=0.95", "init_radius=0.5"}), "");
}

TEST_F(ConfigOptionsTest, ValidateSeesTheFileAndTheSetsTogether) {
  const std::string err = error_of("[run]\ninit_radius = 0.5\n", {"inner_radius=0.6"});
  EXPECT_TRUE(contains(err, "inner_radius = 0.6")) << err;
  EXPECT_TRUE(contains(err, "init_radius = 0.5")) << err;
}

TEST_F(ConfigOptionsTest, FileErrorNamesTheFile) {
  const std::string err = error_of("[model]\nn_boids = 0\n", {});
  EXPECT_TRUE(contains(err, "config.toml:2")) << err;
  EXPECT_TRUE(contains(err, "n_boids = 0")) << err;
}

TEST_F(ConfigOptionsTest, MissingFileIsAConfigError) {
  ConfigOptions o;
  o.config = path("absent.toml").string();
  EXPECT_THROW(resolve_params(o), io::ConfigError);
}

TEST_F(ConfigOptionsTest, BadSetIsAConfigErrorNamingIt) {
  const std::string err = error_of("", {"d_align=0.3", "d_repel=0"});
  EXPECT_TRUE(contains(err, "--set: d_repel = 0")) << err;
  EXPECT_TRUE(contains(err, "d_repel")) << err;
}

TEST_F(ConfigOptionsTest, FirstBadSetStopsResolution) {
  const std::string err = error_of("", {"n_boids=x", "zorblat=1"});
  EXPECT_TRUE(contains(err, "n_boids=x")) << err;
  EXPECT_FALSE(contains(err, "zorblat")) << err;
}

TEST(AddConfigOptions, FillsEveryField) {
  CLI::App app;
  ConfigOptions o;
  add_config_options(app, o);
  const char* argv[] = {"prog",  "my.toml",    "--set",  "d_align=0.5",
                        "--set", "n_boids=10", "--seed", "42"};
  app.parse(static_cast<int>(std::size(argv)), argv);
  EXPECT_EQ(o.config, "my.toml");
  EXPECT_EQ(o.sets, (std::vector<std::string>{"d_align=0.5", "n_boids=10"}));
  ASSERT_TRUE(o.seed.has_value());
  EXPECT_EQ(*o.seed, "42");
}

TEST(AddConfigOptions, NothingGivenLeavesDefaults) {
  CLI::App app;
  ConfigOptions o;
  add_config_options(app, o);
  const char* argv[] = {"prog"};
  app.parse(1, argv);
  EXPECT_EQ(o.config, "");
  EXPECT_TRUE(o.sets.empty());
  EXPECT_FALSE(o.seed.has_value());
  EXPECT_EQ(resolve_params(o), Params{});
}

TEST(AddConfigOptions, NonNumericOrNegativeSeedIsAConfigErrorNamingTheOption) {
  for (const char* bad : {"abc", "-1", "12x"}) {
    CLI::App app;
    ConfigOptions o;
    add_config_options(app, o);
    const char* argv[] = {"prog", "--seed", bad};
    app.parse(3, argv);
    try {
      resolve_params(o);
      ADD_FAILURE() << "--seed " << bad << " was accepted";
    } catch (const io::ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("--seed ") + bad + ": must be", 0), 0u)
          << e.what();
    }
  }
}

TEST(AddConfigOptions, SetOrderIsKeptThroughParsing) {
  CLI::App app;
  ConfigOptions o;
  add_config_options(app, o);
  const char* argv[] = {"prog", "--set", "d_align=0.3", "--set", "d_align=0.6"};
  app.parse(5, argv);
  EXPECT_EQ(resolve_params(o).d_align, 0.6);
}

}  // namespace
}  // namespace boidloop::cli
