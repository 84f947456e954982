#include "cli/paper_locomotion.hpp"

#include <gtest/gtest.h>

namespace boidloop::cli {
namespace {

TEST(PaperLocomotion, ARowCarriesTheFitOrSaysWhyThereIsNone) {
  const nlohmann::json fitted = {
      {"mean_centroid_speed", 0.02},
      {"net_displacement", 1.5},
      {"rotation_rate", 0.1},
      {"msd_fit", {{"ok", true}, {"tau_p", 4.0}, {"v_p", 0.05}, {"d_eff", 0.005}}}};
  const auto row = locomotion_row("circulating", 1, "circulating", fitted);
  ASSERT_EQ(row.size(), 11u);
  EXPECT_EQ(row[0], "circulating");
  EXPECT_EQ(std::stod(row[6]), 4.0);
  EXPECT_EQ(std::stod(row[8]), 0.005);
  EXPECT_EQ(row[9], "true");
  const nlohmann::json ballistic = {
      {"mean_centroid_speed", 0.02},
      {"msd_fit", {{"ok", false}, {"tau_p", nullptr}, {"reason", "ballistic at every lag"}}}};
  const auto none = locomotion_row("bullet", 0, "bullet", ballistic);
  EXPECT_EQ(none[4], "");  // no net displacement given
  EXPECT_EQ(none[6], "");  // no tau_p
  EXPECT_EQ(none[9], "false");
  EXPECT_EQ(none[10], "ballistic at every lag");
}

}  // namespace
}  // namespace boidloop::cli
