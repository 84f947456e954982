#include "cli/paper_fig2.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace boidloop::cli {
namespace {

TEST(PaperFig2, ThreePanels) {
  EXPECT_EQ(fig2_panels(), (std::vector<std::string>{"fig2a", "fig2b", "fig2c"}));
}

}  // namespace
}  // namespace boidloop::cli
