#include "io/config.hpp"

#include <gtest/gtest.h>

#include "core/params_toml.hpp"
#include "io_test_support.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

// The message of the ConfigError that parsing `text` as "config.toml" throws.
std::string config_error(std::string_view text) {
  try {
    parse_config(text, "config.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

// The message of the ConfigError that applying `assignment` throws; `p` must stay unchanged.
std::string override_error(std::string_view assignment) {
  Params p;
  try {
    apply_override(p, assignment);
  } catch (const ConfigError& e) {
    EXPECT_EQ(p, Params{}) << assignment;
    return e.what();
  }
  ADD_FAILURE() << "no error for --set " << assignment;
  return "";
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("boidloop_config_test_" + std::string(info->name()) + "_" +
                                        std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST(Config, EmptyTextGivesDefaults) {
  EXPECT_EQ(parse_config("", "config.toml"), Params{});
  EXPECT_EQ(parse_config("# nothing but a comment\n\n", "config.toml"), Params{});
  EXPECT_EQ(parse_config("[model]\n[run]\n", "config.toml"), Params{});
}

TEST(Config, ReadsKeysOfEveryType) {
  const Params p = parse_config(R"(
[model]
n_boids = 1000
mass_ratio = 10      # an integer is accepted for a real key
d_align = 0.25

[run]
dt = 1e-3
start = "still"
integrator = "explicit_euler"
seed = 9007199254740991
)",
                                "config.toml");
  Params want;
  want.n_boids = 1000;
  want.mass_ratio = 10.0;
  want.d_align = 0.25;
  want.dt = 1e-3;
  want.start = Start::still;
  want.integrator = Integrator::explicit_euler;
  want.seed = 9007199254740991ULL;
  EXPECT_EQ(p, want);
}

TEST(Config, AcceptsInlineTables) {
  const Params p = parse_config("model = { d_align = 0.3 }\n", "config.toml");
  EXPECT_EQ(p.d_align, 0.3);
}

TEST(Config, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(config_error("[model]\nn_boids = 400\nd_algin = 0.3\n"),
            "config.toml:3: unknown key 'd_algin' in [model]; did you mean 'd_align'?");
}

TEST(Config, UnknownKeySuggestionNamesItsTable) {
  EXPECT_EQ(config_error("[model]\nd_t = 0.1\n"),
            "config.toml:2: unknown key 'd_t' in [model]; did you mean 'dt' (in [run])?");
}

TEST(Config, UnknownKeyWithoutCloseMatch) {
  EXPECT_EQ(config_error("[run]\ncompletely_unrelated = 1\n"),
            "config.toml:2: unknown key 'completely_unrelated' in [run]");
}

TEST(Config, MisspeltTableSuggestsTheClosest) {
  EXPECT_EQ(config_error("# header\n\n[modle]\nd_align = 0.3\n"),
            "config.toml:3: unknown table [modle]; did you mean [model]?");
  EXPECT_EQ(
      config_error("[zzzzzzzz]\n"),
      "config.toml:1: unknown table [zzzzzzzz]; the tables are [model], [run] and [analysis]");
}

TEST(Config, KeyInTheWrongTable) {
  EXPECT_EQ(config_error("[run]\nseed = 2\n[model]\ndt = 0.01\n"),
            "config.toml:4: key 'dt' belongs in [run], not [model]");
}

TEST(Config, KeyAtTopLevelNamesItsTable) {
  EXPECT_EQ(config_error("d_align = 0.3\n"),
            "config.toml:1: key 'd_align' belongs in [model], not at top level");
  EXPECT_EQ(config_error("\nd_algn = 0.3\n"),
            "config.toml:2: unknown key 'd_algn' at top level; did you mean 'd_align'?");
  EXPECT_TRUE(Contains(config_error("model = 3\n"), "config.toml:1: 'model' must be a table"));
}

TEST(Config, WrongType) {
  EXPECT_EQ(config_error("[model]\n\n\nn_boids = \"many\"\n"),
            "config.toml:4: n_boids = \"many\": wrong type, expected an integer in [1, 10000000]");
  EXPECT_EQ(config_error("[model]\nd_align = true\n"),
            "config.toml:2: d_align = true: wrong type, expected a number in [1e-06, 1000]");
  EXPECT_EQ(config_error("[run]\nstart = 1\n"),
            "config.toml:2: start = 1: wrong type, expected a string, one of rotating|still");
  EXPECT_TRUE(Contains(config_error("[model]\nd_align = [1, 2]\n"),
                       "config.toml:2: d_align = [ 1, 2 ]: wrong type"));
}

TEST(Config, IntegerKeysRejectFloats) {
  EXPECT_EQ(config_error("[model]\nn_boids = 400.0\n"),
            "config.toml:2: n_boids = 400.0: wrong type, expected an integer in [1, 10000000]");
  EXPECT_EQ(config_error("[model]\nn_boids = 400.5\n"),
            "config.toml:2: n_boids = 400.5: wrong type, expected an integer in [1, 10000000]");
}

TEST(Config, NegativeSize) {
  EXPECT_EQ(config_error("[model]\nn_boids = 400\n\n\n\n\nd_align = -0.2\n"),
            "config.toml:7: d_align = -0.2: must be in [1e-06, 1000]");
}

TEST(Config, ZeroSize) {
  EXPECT_EQ(config_error("[model]\nd_repel = 0\n"),
            "config.toml:2: d_repel = 0: must be in [1e-06, 10]");
  EXPECT_EQ(config_error("[run]\ndt = 0.0\n"), "config.toml:2: dt = 0.0: must be in (0, 1]");
}

TEST(Config, TooFewNodes) {
  EXPECT_EQ(config_error("[model]\nn_nodes = 4\n"),
            "config.toml:2: n_nodes = 4: must be an integer in [5, 10000000]");
}

TEST(Config, UpperBoundOfARange) {
  EXPECT_EQ(config_error("[run]\ninit_radius = 1.5\n"),
            "config.toml:2: init_radius = 1.5: must be in (0, 1]");
}

TEST(Config, NonFiniteReals) {
  EXPECT_EQ(config_error("[model]\nk_spring = inf\n"),
            "config.toml:2: k_spring = inf: must be finite and in [1e-06, 1e+12]");
  EXPECT_EQ(config_error("[model]\nk_spring = nan\n"),
            "config.toml:2: k_spring = nan: must be finite and in [1e-06, 1e+12]");
}

TEST(Config, ChoiceOutsideItsSet) {
  EXPECT_EQ(config_error("[run]\nstart = \"spinning\"\n"),
            "config.toml:2: start = \"spinning\": must be one of rotating|still");
}

TEST(Config, SeedRange) {
  EXPECT_EQ(config_error("[run]\nseed = -1\n"),
            "config.toml:2: seed = -1: must be an integer in [0, 9007199254740991]");
  EXPECT_EQ(config_error("[run]\nseed = 9007199254740992\n"),
            "config.toml:2: seed = 9007199254740992: must be an integer in [0, 9007199254740991]");
  EXPECT_EQ(config_error("[run]\nseed = 9223372036854775807\n"),
            "config.toml:2: seed = 9223372036854775807: must be an integer in [0, "
            "9007199254740991]");
  EXPECT_EQ(parse_config("[run]\nseed = 0\n", "config.toml").seed, 0U);
}

TEST(Config, CrossKeyRulesNameTheFileAndLine) {
  std::string msg = config_error("[run]\ninit_radius = 0.5\ninner_radius = 0.5\n");
  EXPECT_TRUE(Contains(msg, "config.toml:3: inner_radius = 0.5"));
  EXPECT_TRUE(Contains(msg, "init_radius"));
  // The rule also holds against a default.
  msg = config_error("[run]\n\ninner_radius = 0.95\n");
  EXPECT_TRUE(Contains(msg, "config.toml:3: inner_radius = 0.9"));
  EXPECT_TRUE(Contains(msg, "init_radius"));
}

TEST(Config, ReportsTheFirstProblemInFileOrder) {
  // alpha_align sorts before u_repel, but u_repel comes first in the file.
  EXPECT_EQ(config_error("[model]\nu_repel = -1\nalpha_align = -1\n"),
            "config.toml:2: u_repel = -1: must be in [0, 1e+06]");
  EXPECT_EQ(config_error("[run]\nzzzzz = 1\n[model]\naaaaa = 1\n"),
            "config.toml:2: unknown key 'zzzzz' in [run]");
}

TEST(Config, MalformedToml) {
  const std::string msg = config_error("[model]\nd_align = = 2\n");
  EXPECT_EQ(msg.rfind("config.toml:2:11: malformed TOML: ", 0), 0U) << msg;
  EXPECT_GT(msg.size(), std::string("config.toml:2:11: malformed TOML: ").size());
  EXPECT_TRUE(Contains(config_error("[model]\nd_align = 0.1\nd_align = 0.2\n"), "config.toml:3:"));
  EXPECT_TRUE(Contains(config_error("[run]\nstart = still\n"), "malformed TOML"));
  EXPECT_TRUE(Contains(config_error("[model\n"), "config.toml:1:"));
}

TEST_F(TempDir, LoadsAFile) {
  const fs::path path = dir_ / "config.toml";
  write_file_atomic(path, "[model]\nd_align = 0.35\n[run]\nstart = \"still\"\n");
  const Params p = load_config(path.string());
  EXPECT_EQ(p.d_align, 0.35);
  EXPECT_EQ(p.start, Start::still);
}

TEST_F(TempDir, FileErrorsNameThePath) {
  const fs::path path = dir_ / "bad.toml";
  write_file_atomic(path, "[model]\nd_align = -1\n");
  try {
    load_config(path.string());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":2: d_align = -1: must be in [1e-06, 1000]");
  }
}

TEST_F(TempDir, UnreadableFile) {
  const std::string path = (dir_ / "missing" / "config.toml").string();
  try {
    load_config(path);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '" + path + "': No such file or directory");
  }
}

TEST_F(TempDir, DirectoryInsteadOfAFile) {
  try {
    load_config(dir_.string());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "cannot read '" + dir_.string() + "'"));
    EXPECT_TRUE(Contains(e.what(), "directory"));
  }
}

TEST(Override, SetsKeys) {
  Params p;
  apply_override(p, "d_align=0.3");
  apply_override(p, "model.n_boids=1000");
  apply_override(p, " run.dt = 0.001 ");
  apply_override(p, "mass_ratio=20");
  apply_override(p, "start=still");
  apply_override(p, "integrator=\"explicit_euler\"");
  apply_override(p, "seed=42");
  Params want;
  want.d_align = 0.3;
  want.n_boids = 1000;
  want.dt = 0.001;
  want.mass_ratio = 20;
  want.start = Start::still;
  want.integrator = Integrator::explicit_euler;
  want.seed = 42;
  EXPECT_EQ(p, want);
}

TEST(Override, LeavesCrossKeyRulesToTheCaller) {
  Params p;
  apply_override(p, "inner_radius=0.95");  // above init_radius = 0.9 for now
  apply_override(p, "init_radius=1");
  EXPECT_FALSE(validate(p).has_value());
}

TEST(Override, BadForms) {
  EXPECT_EQ(override_error("d_align"), "--set d_align: expected key=value");
  EXPECT_EQ(override_error("=0.3"), "--set =0.3: expected key=value");
  EXPECT_EQ(override_error("d_align="), "--set d_align=: expected key=value");
  EXPECT_EQ(override_error("model.=1"), "--set model.=1: expected key=value");
  EXPECT_EQ(override_error("d_align=abc"),
            "--set d_align=abc: 'abc' is not a TOML value; expected a number in [1e-06, 1000]");
  EXPECT_EQ(override_error("d_align=-1"), "--set: d_align = -1: must be in [1e-06, 1000]");
  EXPECT_EQ(override_error("n_nodes=4"), "--set: n_nodes = 4: must be an integer in [5, 10000000]");
  EXPECT_EQ(override_error("n_boids=400.5"),
            "--set: n_boids = 400.5: wrong type, expected an integer in [1, 10000000]");
  EXPECT_EQ(override_error("start=spinning"),
            "--set: start = \"spinning\": must be one of rotating|still");
  EXPECT_EQ(override_error("start=1"),
            "--set: start = 1: wrong type, expected a string, one of rotating|still");
  EXPECT_EQ(override_error("d_align=1\nn_boids=3"),
            "--set d_align=1\nn_boids=3: expected a single value after '='");
}

// A 10 MB bad value was once echoed whole; now at most 80 characters of it, with its length.
TEST(Override, ALongBadValueIsQuotedShort) {
  const std::string big(10'000'000, '7');
  for (const std::string& assignment :
       {"d_align=" + big + "x", "start=x" + big, "d_align=\"" + big + "\"", big + "=1"}) {
    const std::string e = override_error(assignment);
    EXPECT_LT(e.size(), 400u) << e.substr(0, 400);
    EXPECT_TRUE(Contains(e, " characters)")) << e.substr(0, 400);
  }
  const std::string file_error = config_error("[model]\nd_align = \"" + big + "\"\n");
  EXPECT_LT(file_error.size(), 400u) << file_error.substr(0, 400);
  EXPECT_TRUE(Contains(file_error, "config.toml:2: d_align = \"7777"));
}

TEST(Override, UnknownKeysAndTables) {
  EXPECT_TRUE(Contains(override_error("foo=1"), "--set foo=1: unknown key 'foo'"));
  EXPECT_EQ(override_error("d_algn=0.3"),
            "--set d_algn=0.3: unknown key 'd_algn'; did you mean 'd_align'?");
  EXPECT_EQ(override_error("completely_unrelated=1"),
            "--set completely_unrelated=1: unknown key 'completely_unrelated'");
  EXPECT_EQ(override_error("modle.d_align=1"),
            "--set modle.d_align=1: unknown table 'modle'; did you mean 'model'?");
  EXPECT_EQ(override_error("run.d_align=1"),
            "--set run.d_align=1: key 'd_align' belongs in [model], not [run]");
}

// Equal as Params and bit for bit in every real (Params == cannot tell -0.0 from 0.0).
void expect_identical(const Params& a, const Params& b) {
  EXPECT_EQ(a, b);
  for (const KeySpec& s : key_specs()) {
    if (s.type != KeyType::real) continue;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(get_number(a, s.name)),
              std::bit_cast<std::uint64_t>(get_number(b, s.name)))
        << s.name << ": " << get_text(a, s.name) << " vs " << get_text(b, s.name);
  }
}

TEST(ToToml, RoundTripsTheDefaults) {
  const Params p;
  expect_identical(parse_config(params_toml(p), "written.toml"), p);
}

TEST(ToToml, RoundTripsOddValues) {
  Params p;
  p.d_align = 0.1 + 0.2;
  p.seed = (std::uint64_t{1} << 53) - 1;
  p.start = Start::still;
  p.integrator = Integrator::explicit_euler;
  p.k_spring = 12345.0;  // integral, must still read back as a real
  p.mass_ratio = std::nextafter(1e6, 0.0);
  p.alpha_bend = std::numeric_limits<double>::denorm_min();
  p.gamma_damp = -0.0;
  p.u_repel = 0.0;
  p.t_max = 1e9;
  p.dt = 1.0 / 3.0;
  p.init_radius = 1.0;
  p.inner_radius = std::nextafter(1.0, 0.0);
  p.n_boids = 10000000;
  p.n_nodes = 5;
  p.sample_every = 1;
  ASSERT_FALSE(validate(p).has_value()) << *validate(p);
  expect_identical(parse_config(params_toml(p), "written.toml"), p);
}

TEST(ToToml, RoundTripsRandomReals) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-60, 60);
  // Log-uniform over the key's range (from 1e-300 where it starts at 0).
  const auto draw = [&](const KeySpec& s) {
    const double lo = std::max(s.min, 1e-300), hi = s.max;
    return std::clamp(lo * std::pow(hi / lo, unit(rng)), lo, hi);
  };
  for (int trial = 0; trial < 500; ++trial) {
    Params p;
    for (const KeySpec& s : key_specs()) {
      if (s.type != KeyType::real || s.table != "model") continue;
      ASSERT_FALSE(set_number(p, s.name, draw(s)).has_value());
    }
    const int e = std::abs(exponent(rng)) / 4;
    p.dt = std::ldexp(mantissa(rng), -1 - e);  // <= 1, and t_max/dt far below 1e12 steps
    p.t_max = std::ldexp(mantissa(rng), e);
    p.init_radius = std::ldexp(mantissa(rng), -1 - trial % 20);
    p.inner_radius = p.init_radius * std::ldexp(mantissa(rng), -2);
    p.seed = rng() >> 11;
    ASSERT_FALSE(validate(p).has_value()) << *validate(p);
    const std::string text = params_toml(p);
    expect_identical(parse_config(text, "written.toml"), p);
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << text;
      break;
    }
  }
}

TEST(SuggestKey, FindsTheClosestKey) {
  EXPECT_EQ(suggest_key("d_algin"), "d_align");
  EXPECT_EQ(suggest_key("nboids"), "n_boids");
  EXPECT_EQ(suggest_key("n_boid"), "n_boids");
  EXPECT_EQ(suggest_key("DT"), "dt");
  EXPECT_EQ(suggest_key("seed"), "seed");
  EXPECT_EQ(suggest_key("integrater"), "integrator");
}

TEST(SuggestKey, NothingBeyondDistanceThree) {
  EXPECT_EQ(suggest_key("completely_unrelated"), "");
  EXPECT_EQ(suggest_key("alpha_xxxxx"), "");
  EXPECT_EQ(suggest_key("d_alignxxx"), "d_align");
  EXPECT_EQ(suggest_key("d_alignxxxx"), "");
}

}  // namespace
}  // namespace boidloop::io

namespace boidloop::io {
namespace {

// The shipped default config is the defaults, key for key: it cannot drift from Params.
TEST(DefaultConfig, IsTheDefaults) {
  EXPECT_EQ(load_config(BOIDLOOP_SOURCE_DIR "/configs/default.toml"), Params{});
}

TEST(DefaultConfig, IsTheWritersTextOfTheDefaults) {
  std::ifstream in(BOIDLOOP_SOURCE_DIR "/configs/default.toml");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  // Its own two comment lines, then what params_toml writes after its first line.
  const std::string written = params_toml(Params{});
  const auto body = text.find('\n', text.find('\n') + 1) + 1;
  EXPECT_EQ(text.substr(body), written.substr(written.find('\n') + 1))
      << "regenerate configs/default.toml from a run's config.toml";
}

}  // namespace
}  // namespace boidloop::io
