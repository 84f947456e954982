#include "io/suggest.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string_view>

namespace boidloop::io {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("dt", "dt"), 0u);
  EXPECT_EQ(edit_distance("", "seed"), 4u);
  EXPECT_EQ(edit_distance("nboids", "n_boids"), 1u);    // insertion
  EXPECT_EQ(edit_distance("n_boidss", "n_boids"), 1u);  // deletion
  EXPECT_EQ(edit_distance("d_alpgn", "d_align"), 1u);   // substitution
  EXPECT_EQ(edit_distance("d_algin", "d_align"), 1u);   // swap of neighbours
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);
  EXPECT_EQ(edit_distance("abc", "ca"), 3u);  // optimal string alignment: no edit of a swap
}

TEST(EditDistance, IgnoresCaseAndIsSymmetric) {
  EXPECT_EQ(edit_distance("DT", "dt"), 0u);
  EXPECT_EQ(edit_distance("Alpha_Bend", "alpha_bend"), 0u);
  for (const auto& [a, b] : {std::pair{"gamma_damp", "gama_dmp"}, std::pair{"seed", "steps"},
                             std::pair{"k_spring", "kspring_"}})
    EXPECT_EQ(edit_distance(a, b), edit_distance(b, a)) << a << " " << b;
}

TEST(ClosestName, TakesTheNearestAndTiesToTheEarlier) {
  constexpr std::array<std::string_view, 3> names{"d_align", "d_repel", "d_interact"};
  EXPECT_EQ(closest_name("d_algn", names), "d_align");
  EXPECT_EQ(closest_name("d_repl", names), "d_repel");
  constexpr std::array<std::string_view, 2> twins{"ab", "ac"};
  EXPECT_EQ(closest_name("a", twins), "ab");
}

TEST(ClosestName, NothingFurtherThanTheLimit) {
  constexpr std::array<std::string_view, 1> names{"alpha_align"};
  EXPECT_EQ(closest_name("alpha_alignxxx", names), "alpha_align");  // 3 edits
  EXPECT_EQ(closest_name("alpha_alignxxxx", names), "");            // 4
  EXPECT_EQ(closest_name("anything", std::array<std::string_view, 0>{}), "");
}

TEST(ClosestName, MapsCandidatesToTheirNames) {
  struct Option {
    std::string_view flag;
    int id;
  };
  const std::array<Option, 2> options{{{"--t-max", 1}, {"--out", 2}}};
  EXPECT_EQ(closest_name("--tmax", options, [](const Option& o) { return o.flag; }), "--t-max");
}

}  // namespace
}  // namespace boidloop::io
