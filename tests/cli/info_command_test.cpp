// `boidloop info`: every key, the derived values, the constraints and the linear theory, as text
// and as JSON.

#include "cli/info_command.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "core/params.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;

const std::vector<std::string> kConstraintIds{"A3", "A5", "A6", "A8", "A9", "A10"};

using InfoCommand = CliTest;

TEST_F(InfoCommand, PrintsEveryKeyConstraintAndKCrit) {
  const auto r = run({"info"});
  ASSERT_TRUE(r.exited) << r;
  ASSERT_EQ(r.exit_code, 0) << r;
  for (const auto& spec : key_specs())
    EXPECT_TRUE(contains(r.out, spec.name)) << "missing key " << spec.name;
  for (const auto& id : kConstraintIds)
    EXPECT_TRUE(contains(r.out, " " + id + " ")) << "missing constraint " << id;
  EXPECT_TRUE(contains(r.out, "k_crit")) << r;
  EXPECT_TRUE(contains(r.out, "max stable dt")) << r;
  EXPECT_EQ(r.err, "");
}

TEST_F(InfoCommand, ShowsDefaultValues) {
  const auto r = run({"info"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "n_boids       = 400")) << r;
  EXPECT_TRUE(contains(r.out, "integrator    = semi_implicit")) << r;
}

TEST_F(InfoCommand, ShowsSetAndFileValues) {
  write("c.toml", "[model]\nn_boids = 321\n");
  const auto r = run({"info", "c.toml", "--set", "d_align=0.75", "--seed", "17"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "n_boids       = 321 ")) << r;
  EXPECT_TRUE(contains(r.out, "d_align       = 0.75 ")) << r;
  EXPECT_TRUE(contains(r.out, "seed          = 17 ")) << r;
}

TEST_F(InfoCommand, JsonParsesWithEveryKeyAndConstraint) {
  const auto r = run({"info", "--json"});
  ASSERT_TRUE(r.exited) << r;
  ASSERT_EQ(r.exit_code, 0) << r;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r;
  ASSERT_TRUE(j.contains("params"));
  ASSERT_TRUE(j.contains("derived"));
  ASSERT_TRUE(j.contains("constraints"));
  for (const auto& spec : key_specs())
    EXPECT_TRUE(j["params"].contains(std::string(spec.name))) << spec.name;
  EXPECT_EQ(j["params"]["n_boids"], 400);
  EXPECT_EQ(j["params"]["start"], "rotating");
  std::set<std::string> ids;
  for (const auto& c : j["constraints"]) {
    ids.insert(c.at("id").get<std::string>());
    EXPECT_TRUE(c.at("verdict") == "ok" || c.at("verdict") == "warn" || c.at("verdict") == "fail");
  }
  for (const auto& id : kConstraintIds) EXPECT_EQ(ids.count(id), 1u) << id;
  EXPECT_TRUE(j["derived"].contains("k_crit_R_eq25"));
  EXPECT_TRUE(j["derived"].contains("max_stable_dt"));
  EXPECT_EQ(j["derived"]["steps"], 10000);
}

TEST_F(InfoCommand, JsonReflectsOverrides) {
  const auto r = run({"info", "--json", "--set", "d_align=0.5", "--set", "start=still"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["params"]["d_align"].get<double>(), 0.5);
  EXPECT_EQ(j["params"]["start"], "still");
}

TEST_F(InfoCommand, ReportsButDoesNotRefuseAnUnstableDt) {
  const auto text = run({"info", "--set", "dt=0.01"});
  ASSERT_EQ(text.exit_code, 0) << text;
  EXPECT_TRUE(contains(text.out, "FAIL")) << text;

  const auto json = run({"info", "--json", "--set", "dt=0.01"});
  ASSERT_EQ(json.exit_code, 0) << json;
  const auto j = nlohmann::json::parse(json.out);
  bool failed = false;
  for (const auto& c : j.at("constraints")) failed = failed || c.at("verdict") == "fail";
  EXPECT_TRUE(failed);
}

TEST_F(InfoCommand, BadInputExitsTwo) {
  write("bad.toml", "[model]\nn_boids = -5\n");
  const auto r = run({"info", "bad.toml"});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "bad.toml:2")) << r;
  EXPECT_TRUE(contains(r.err, "n_boids = -5")) << r;
  EXPECT_EQ(r.out, "");
}

TEST_F(InfoCommand, BadSetExitsTwo) {
  const auto r = run({"info", "--json", "--set", "d_alig=0.5"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "did you mean 'd_align'")) << r;
  EXPECT_EQ(r.out, "");
}

TEST_F(InfoCommand, MissingConfigExitsTwo) {
  const auto r = run({"info", "nowhere.toml"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "nowhere.toml")) << r;
}

TEST_F(InfoCommand, HelpMentionsJsonAndSet) {
  const auto r = run({"info", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "--json")) << r;
  EXPECT_TRUE(contains(r.out, "--set")) << r;
}

TEST(InfoText, HasEverySectionAndKey) {
  const std::string text = info_text(Params{});
  for (const char* section : {"Parameters", "Derived", "Constraints", "Linear theory, Sec. III C"})
    EXPECT_TRUE(contains(text, section)) << section;
  for (const auto& spec : key_specs()) EXPECT_TRUE(contains(text, spec.name)) << spec.name;
  for (const auto& id : kConstraintIds) EXPECT_TRUE(contains(text, " " + id + " ")) << id;
  EXPECT_TRUE(contains(text, "k_crit R"));
}

TEST(InfoText, FollowsTheParams) {
  Params p;
  p.n_boids = 77;
  p.start = Start::still;
  const std::string text = info_text(p);
  EXPECT_TRUE(contains(text, "n_boids       = 77 "));
  EXPECT_TRUE(contains(text, "start         = still "));
  EXPECT_NE(text, info_text(Params{}));
}

TEST(InfoText, StepsRowIsRoundOfTmaxOverDt) {
  Params p;
  p.t_max = 1.0;
  p.dt = 0.004;
  EXPECT_TRUE(contains(info_text(p), "steps                      250 "));
}

TEST(InfoOptionsParsing, ParsesJsonAndConfigOptions) {
  CLI::App app;
  InfoOptions o;
  add_info_command(app, o);
  const char* argv[] = {"boidloop", "info", "c.toml", "--json", "--set", "dt=0.001"};
  app.parse(static_cast<int>(std::size(argv)), argv);
  EXPECT_TRUE(o.json);
  EXPECT_EQ(o.config.config, "c.toml");
  EXPECT_EQ(o.config.sets, std::vector<std::string>{"dt=0.001"});
}

}  // namespace
}  // namespace boidloop::cli

namespace boidloop::cli {
namespace {

// README's table of keys is `info --markdown`, so that it follows the key table.
TEST(InfoMarkdown, IsTheReadmesTableOfKeys) {
  std::ifstream in(std::string(BOIDLOOP_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(in);
  const std::string readme{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string begin = "<!-- keys: the output of `boidloop info --markdown`";
  const auto a = readme.find(begin);
  ASSERT_NE(a, std::string::npos);
  const auto first_row = readme.find('\n', a) + 1;
  const auto b = readme.find("<!-- end of keys -->", first_row);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(readme.substr(first_row, b - first_row), keys_markdown())
      << "regenerate README's table with `boidloop info --markdown`";
  for (const KeySpec& spec : key_specs())
    EXPECT_TRUE(contains(keys_markdown(), "| `" + std::string(spec.name) + "` |")) << spec.name;
}

}  // namespace
}  // namespace boidloop::cli
