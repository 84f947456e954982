#include "io/loop_profile.hpp"

#include <gtest/gtest.h>

#include "io/config.hpp"

namespace boidloop::io {
namespace {

std::string error_of(const Params& p) {
  try {
    loop_profile(p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LoopProfileText, EmptyKeysAreTheUniformLoop) {
  EXPECT_EQ(loop_profile(Params{}), LoopProfile{});
}

TEST(LoopProfileText, AnExpressionIsEvaluatedAtEachNodesArcFraction) {
  Params p;
  p.n_nodes = 8;
  p.alpha_bend_profile = "1 - 0.9*(s < 0.25)";
  p.mass_profile = "1 + s";
  p.k_spring_profile = "2 * s";
  const LoopProfile f = loop_profile(p);
  ASSERT_EQ(f.bend.size(), 8u);
  EXPECT_EQ(f.bend[0], 1 - 0.9);        // s = 0
  EXPECT_EQ(f.bend[1], 1 - 0.9);        // s = 1/8
  EXPECT_EQ(f.bend[2], 1.0);            // s = 1/4
  EXPECT_EQ(f.mass[4], 1.5);            // s = i/N for nodes; the mean is scaled to 1 in core
  EXPECT_EQ(f.spring[0], 2 * 0.5 / 8);  // spring 0 -> 1 sits at s = 1/16
  EXPECT_EQ(f.spring[7], 2 * 7.5 / 8);
}

TEST(LoopProfileText, AListGivesOneFactorPerNodeAndATomlArrayIsOne) {
  Params p;
  p.n_nodes = 5;
  p.mass_profile = "1, 2, 3,4 , 5";
  EXPECT_EQ(loop_profile(p).mass, (std::vector<double>{1, 2, 3, 4, 5}));
  const Params q =
      parse_config("[model]\nn_nodes = 5\nmass_profile = [1, 2, 3, 4, 5.0]\n", "c.toml");
  EXPECT_EQ(q.mass_profile, "1, 2, 3, 4, 5");
  EXPECT_EQ(loop_profile(q).mass, loop_profile(p).mass);
  EXPECT_EQ(profile_list_text({0.1, 2}), "0.1, 2");
}

// The error of a loop of 10 nodes with `key` set to `text` (a fresh Params each time: GCC 12
// sees a false overlap in assigning one short literal after another).
std::string error_with(std::string Params::*key, const char* text) {
  Params p;
  p.n_nodes = 10;
  p.*key = text;
  return error_of(p);
}

TEST(LoopProfileText, ErrorsNameTheKeyTheValueAndTheNode) {
  EXPECT_EQ(
      error_with(&Params::alpha_bend_profile, "1 - 2*s"),
      "alpha_bend_profile = \"1 - 2*s\": the factor at node 6 (s = 0.6) is -0.19999999999999996"
      ": must be finite and >= 0");
  EXPECT_EQ(error_with(&Params::mass_profile, "1 + x"),
            "mass_profile = \"1 + x\": unknown name 'x'; a profile knows s and pi");
  EXPECT_NE(error_with(&Params::mass_profile, "1 +").find("mass_profile = \"1 +\": at column 4"),
            std::string::npos);
  // Zero at node 0: a massless node.
  EXPECT_NE(
      error_with(&Params::mass_profile, "s").find("node 0 (s = 0) is 0: must be finite and > 0"),
      std::string::npos);
  EXPECT_NE(error_with(&Params::mass_profile, "1, 2").find("2 factors for n_nodes = 10"),
            std::string::npos);
  EXPECT_NE(error_with(&Params::mass_profile, "1, x").find("entry 1 'x' is not a number"),
            std::string::npos);
  // Springs sit at s = 0.05, 0.15, ...: below 0.5 the factor is negative.
  EXPECT_NE(error_with(&Params::k_spring_profile, "1/(s - 0.5)")
                .find("k_spring_profile = \"1/(s - 0.5)\": the factor at node 0 (s = 0.05)"),
            std::string::npos);
}

TEST(LoopProfileText, AConfigFileNamesTheLineOfTheProfileAndASetNamesTheSet) {
  try {
    parse_config("[model]\nn_nodes = 20\n\nalpha_bend_profile = \"s - 0.5\"\n", "c.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("c.toml:4: alpha_bend_profile = \"s - 0.5\"", 0), 0u)
        << e.what();
  }
  Params p;
  apply_override(p, "alpha_bend_profile=1 - 0.9*(s < 0.25)");  // a bare expression
  EXPECT_EQ(p.alpha_bend_profile, "1 - 0.9*(s < 0.25)");
  apply_override(p, "mass_profile=\"2\"");  // or a TOML string
  EXPECT_EQ(p.mass_profile, "2");
}

}  // namespace
}  // namespace boidloop::io
