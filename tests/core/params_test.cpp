#include "core/params.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "core/model.hpp"

namespace boidloop {
namespace {

TEST(Params, DefaultsAreTableOneWithTheDefaultSeries) {
  const Params p;
  EXPECT_EQ(p.n_boids, 400);
  EXPECT_EQ(p.n_nodes, 150);
  EXPECT_EQ(p.mass_ratio, 10);
  EXPECT_EQ(p.alpha_align, 3);
  EXPECT_EQ(p.d_align, 0.2);
  EXPECT_EQ(p.u_repel, 0.1);
  EXPECT_EQ(p.d_repel, 0.1);
  EXPECT_EQ(p.alpha_bend, 1e-3);
  EXPECT_EQ(p.gamma_damp, 0.1);
  EXPECT_EQ(p.k_spring, 2e4);
  EXPECT_EQ(p.f_interact, 1.5);
  EXPECT_EQ(p.d_interact, 0.02);
  EXPECT_EQ(p.d_self_repel, 0.0);  // self-repulsion off, as in the paper
  EXPECT_EQ(p.f_self_repel, p.f_interact);
  EXPECT_EQ(p.dt, 0.005);
  EXPECT_EQ(p.t_max, 50);
  EXPECT_EQ(p.start, Start::rotating);
  EXPECT_EQ(p.integrator, Integrator::semi_implicit);
  EXPECT_FALSE(validate(p));
}

TEST(Params, EveryKeyHasASpecAndRoundTripsThroughGetAndSet) {
  const Params defaults;
  for (const auto& spec : key_specs()) {
    Params p;
    EXPECT_EQ(find_key(spec.name), &spec);
    if (spec.type == KeyType::choice) continue;
    if (spec.type == KeyType::text) {
      EXPECT_FALSE(set_text(p, spec.name, "2 - s")) << spec.name;
      EXPECT_EQ(get_text(p, spec), "2 - s");
      EXPECT_TRUE(std::isnan(get_number(p, spec.name))) << spec.name;
      EXPECT_TRUE(set_number(p, spec.name, 1.0)) << spec.name;  // a text key takes no number
      EXPECT_FALSE(set_text(p, spec.name, get_text(defaults, spec))) << spec.name;
      EXPECT_EQ(p, defaults) << spec.name;
      continue;
    }
    const double v = get_number(defaults, spec.name);
    EXPECT_FALSE(set_number(p, spec.name, v)) << spec.name;
    EXPECT_EQ(p, defaults) << spec.name;
  }
  EXPECT_EQ(find_key("no_such_key"), nullptr);
}

TEST(Params, ATextKeyTakesPrintableTextUpToItsLimit) {
  Params p;
  EXPECT_FALSE(set_text(p, "mass_profile", std::string(kMaxTextValue, '1')));
  const auto long_text = set_text(p, "mass_profile", std::string(kMaxTextValue + 1, '1'));
  ASSERT_TRUE(long_text);
  EXPECT_NE(long_text->find("(1000003 characters)"), std::string::npos) << *long_text;
  EXPECT_NE(long_text->find("must be a text of at most 1000000 printable ASCII characters"),
            std::string::npos)
      << *long_text;
  EXPECT_TRUE(set_text(p, "mass_profile", "1\n+ s"));
  EXPECT_TRUE(set_text(p, "d_align", "0.3"));  // not a text key
  p.mass_profile = "tab\there";
  ASSERT_TRUE(validate(p));
  EXPECT_EQ(validate(p)->rfind("mass_profile = ", 0), 0u) << *validate(p);
}

TEST(Params, OutOfRangeValuesNameKeyValueAndRange) {
  Params p;
  auto err = set_number(p, "d_align", -0.2);
  ASSERT_TRUE(err);
  EXPECT_EQ(*err, "d_align = -0.2: must be in [1e-06, 1000]");
  err = set_number(p, "n_nodes", 4);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("n_nodes = 4"), std::string::npos);
  EXPECT_NE(err->find("[5, 10000000]"), std::string::npos);
  EXPECT_TRUE(set_number(p, "n_boids", 0));
  EXPECT_TRUE(set_number(p, "n_boids", 10.5));
  EXPECT_TRUE(set_number(p, "dt", 0));
  EXPECT_TRUE(set_number(p, "dt", std::nan("")));
  EXPECT_TRUE(set_number(p, "start", 1));
  EXPECT_EQ(p, Params{});  // rejected values leave p alone
}

TEST(Params, ChoicesAcceptTheirSpellingsOnly) {
  Params p;
  EXPECT_FALSE(set_choice(p, "start", "still"));
  EXPECT_EQ(p.start, Start::still);
  EXPECT_FALSE(set_choice(p, "integrator", "explicit_euler"));
  EXPECT_EQ(p.integrator, Integrator::explicit_euler);
  EXPECT_FALSE(set_choice(p, "pair_precision", "mixed"));
  EXPECT_EQ(p.pair_precision, PairPrecision::mixed);
  EXPECT_EQ(get_text(p, "pair_precision"), "mixed");
  EXPECT_TRUE(set_choice(p, "pair_precision", "single"));
  auto err = set_choice(p, "start", "spinning");
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("rotating|still"), std::string::npos);
  EXPECT_TRUE(set_choice(p, "d_align", "still"));
}

TEST(Params, ValidateChecksCrossKeyRules) {
  Params p;
  p.inner_radius = 0.95;
  auto err = validate(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("inner_radius"), std::string::npos);
  p = Params{};
  p.k_spring = -1;
  err = validate(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("k_spring = -1"), std::string::npos);
}

// border_band = 1e308 once passed validation and then asked for a vector larger than max_size(),
// and mass_ratio = 5e-324 gave the advice "use dt < 0". Every key's range keeps the derived
// quantities finite and positive: at every corner of the ranges of the model's keys (each at its
// bottom or top, 2000 random corners), the masses, spring constant and stability limits are
// normal numbers, and the only refusal is a stability limit (which names dt and the cause).
TEST(Params, NoValueInRangeMakesADerivedQuantityOverflowOrVanish) {
  EXPECT_TRUE(set_number(*std::make_unique<Params>(), "border_band", 1e308));
  EXPECT_TRUE(set_number(*std::make_unique<Params>(), "mass_ratio", 5e-324));
  std::mt19937_64 rng(5);
  for (int corner = 0; corner < 2000; ++corner) {
    Params p;
    std::string where;
    for (const KeySpec& s : key_specs()) {
      if (s.table != "model" || s.type != KeyType::real) continue;
      const bool top = (rng() & 1) != 0;
      const double v = top ? s.max : (s.min_inclusive ? s.min : std::nextafter(s.min, s.max));
      ASSERT_FALSE(set_number(p, s.name, v)) << s.name;
      where += std::string(s.name) + "=" + get_text(p, s) + " ";
    }
    p.n_nodes = (rng() & 1) != 0 ? 5 : 10000000;
    p.n_boids = (rng() & 1) != 0 ? 1 : 10000000;
    ASSERT_FALSE(validate(p)) << where;
    const Model m = derive(p);
    for (const double v : {m.m_boid, m.m_node, m.delta_s, m.k_s})
      EXPECT_TRUE(std::isnormal(v)) << v << " at " << where;
    for (const Constraint& c : check(p)) {
      EXPECT_FALSE(std::isnan(c.value)) << c.id << " at " << where;
      EXPECT_FALSE(std::isnan(c.limit)) << c.id << " at " << where;
      EXPECT_GE(c.limit, 0) << c.id << " at " << where;
    }
    EXPECT_TRUE(max_stable_dt(p) > 0) << where;
    if (HasFailure()) break;
  }
}

TEST(Params, ClipTextKeepsShortTextAndCutsLongText) {
  EXPECT_EQ(clip_text("abc"), "abc");
  EXPECT_EQ(clip_text(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(clip_text(std::string(81, 'a')), std::string(80, 'a') + "... (81 characters)");
  EXPECT_EQ(clip_text("abcdef", 2), "ab... (6 characters)");
  const std::string e = *set_choice(*std::make_unique<Params>(), "start", std::string(5000, 'x'));
  EXPECT_LT(e.size(), 200u) << e;
}

TEST(Params, StepCountMustFitComfortablyInSixtyFourBits) {
  Params p;
  p.dt = 1e-300;
  auto err = validate(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("t_max/dt"), std::string::npos) << *err;
  p.dt = 50.0 / 1e12;
  EXPECT_FALSE(validate(p));
}

TEST(Params, FixedDensityScalingIsTheIdentityAtTheReferenceSize) {
  const Params p;
  EXPECT_EQ(similar_at_fixed_density(p, 400), p);
  // At 4x the boids the loop is twice as large, so every length in units of R halves.
  const Params q = similar_at_fixed_density(p, 1600);
  EXPECT_EQ(q.n_nodes, 300);
  EXPECT_DOUBLE_EQ(q.d_repel, 0.05);
  EXPECT_DOUBLE_EQ(q.d_interact, 0.01);
  EXPECT_DOUBLE_EQ(q.dt, 0.0025);
  EXPECT_DOUBLE_EQ(q.mass_ratio, 5);
  EXPECT_DOUBLE_EQ(q.f_self_repel, 0.75);  // a force, as f_interact
  Params on = p;
  on.d_self_repel = 0.03;
  EXPECT_DOUBLE_EQ(similar_at_fixed_density(on, 1600).d_self_repel, 0.015);
  // The spring rest length in the reference units stays 2 pi / 150.
  EXPECT_DOUBLE_EQ(2.0 / q.n_nodes, 1.0 / p.n_nodes);
}

// A new key is one member of Params and one entry of the table: every surface that reads keys
// iterates key_specs() and names none of them. Each of these files may spell only the keys listed
// with it, for the reason given; a key named anywhere else in them is a list kept by hand.
TEST(Params, TheSurfacesOfTheTableNameNoKey) {
  const std::map<std::string, std::set<std::string>> surfaces{
      {"src/core/params_toml.cpp", {}},
      {"src/io/config.cpp", {}},
      {"src/io/config_value.hpp", {}},
      {"src/io/params_json.cpp", {}},
      {"src/cli/info_command.cpp", {}},
      // A sweep sets each run's seed from [sweep] seed, and its start from [sweep] starts.
      {"src/sweep/spec.cpp", {"seed", "start"}},
      {"python/src/params_bindings.cpp", {}},
      {"web/src/bindings.cpp", {"seed"}},           // reset(seed): the Run panel's seed
      {"web/page/controls.js", {"seed", "start"}},  // the Run panel sets these two
      {"web/page/toml.js", {}},
  };
  for (const auto& [file, allowed] : surfaces) {
    std::ifstream in(std::filesystem::path(BOIDLOOP_SOURCE_DIR) / file);
    ASSERT_TRUE(in) << file;
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    for (const KeySpec& spec : key_specs()) {
      const std::string name(spec.name);
      if (allowed.contains(name)) continue;
      for (const char quote : {'"', '\''}) {
        const std::string literal = quote + name + quote;
        EXPECT_EQ(text.find(literal), std::string::npos) << file << " names " << literal;
      }
    }
  }
}

TEST(Params, ChoicesAreSpelledInTheOrderOfTheirEnums) {
  EXPECT_EQ(to_string(Start::rotating), "rotating");
  EXPECT_EQ(to_string(Start::still), "still");
  EXPECT_EQ(to_string(Integrator::semi_implicit), "semi_implicit");
  EXPECT_EQ(to_string(Integrator::explicit_euler), "explicit_euler");
  EXPECT_EQ(to_string(PairPrecision::double_precision), "double");
  EXPECT_EQ(to_string(PairPrecision::mixed), "mixed");
  const KeySpec& start = *find_key("start");
  EXPECT_EQ(start.max, 1);  // two spellings
  EXPECT_EQ(choice_text(start, 2), "");
}

TEST(Params, TheTableDescribesEachKeyOnce) {
  std::set<std::string_view> names;
  for (const KeySpec& spec : key_specs()) {
    EXPECT_TRUE(names.insert(spec.name).second) << spec.name;
    EXPECT_NE(std::find(kParamTables.begin(), kParamTables.end(), spec.table), kParamTables.end())
        << spec.name;
    EXPECT_FALSE(spec.meaning.empty()) << spec.name;
    ASSERT_NE(spec.get, nullptr) << spec.name;
    ASSERT_NE(spec.set, nullptr) << spec.name;
    // The accessor reaches its own member: setting the default through it changes nothing, and
    // a value in range reads back.
    Params p;
    spec.set(p, spec.get(p));
    EXPECT_EQ(p, Params{}) << spec.name;
    if (spec.slider.lo != spec.slider.hi) {
      EXPECT_LT(spec.slider.lo, spec.slider.hi) << spec.name;
      EXPECT_FALSE(set_number(p, spec.name, spec.slider.hi)) << spec.name;
    }
  }
}

}  // namespace
}  // namespace boidloop
