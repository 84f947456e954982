#include "core/force_buffers.hpp"

#include <gtest/gtest.h>

namespace boidloop {
namespace {

void expect_zero(const Forces& f, int n_boids, int n_nodes) {
  ASSERT_EQ(f.bx.size(), static_cast<std::size_t>(n_boids));
  ASSERT_EQ(f.by.size(), static_cast<std::size_t>(n_boids));
  ASSERT_EQ(f.nx.size(), static_cast<std::size_t>(n_nodes));
  ASSERT_EQ(f.ny.size(), static_cast<std::size_t>(n_nodes));
  for (int i = 0; i < n_boids; ++i) EXPECT_TRUE(f.bx[i] == 0.0 && f.by[i] == 0.0) << i;
  for (int k = 0; k < n_nodes; ++k) EXPECT_TRUE(f.nx[k] == 0.0 && f.ny[k] == 0.0) << k;
}

void dirty(Forces& f) {
  for (auto* v : {&f.bx, &f.by, &f.nx, &f.ny})
    for (double& x : *v) x = 1.5;
}

// The forces add into the buffers, so every step must start from zero, whatever the sizes were
// and however many threads clear them.
TEST(Forces, ResetSizesAndZeroesEveryBuffer) {
  for (int threads : {1, 2, 3}) {
    Forces f;
    f.reset(1000, 64, threads);
    expect_zero(f, 1000, 64);
    dirty(f);
    f.reset(1000, 64, threads);
    expect_zero(f, 1000, 64);
    dirty(f);
    f.reset(37, 200, threads);  // shrink the boids, grow the nodes
    expect_zero(f, 37, 200);
    dirty(f);
    f.reset(0, 5, threads);
    expect_zero(f, 0, 5);
  }
}

}  // namespace
}  // namespace boidloop
