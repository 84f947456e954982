#include "analysis/pressure_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/complex_modes.hpp"
#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

using cd = std::complex<double>;

constexpr double kT = 0.159, kK = 12.0, kBeta = 0.6, kDelta = 0.1;

// A growing wave w and a pressure T k^2 (beta + i h) w, each with 5% independent noise.
void signals(double omega, double h, std::vector<cd>& p, std::vector<cd>& w) {
  for (int j = 0; j < 2000; ++j) {
    const double t = 0.02 * j;
    const cd wj = 1e-3 * std::exp(cd(0.1, -omega) * t);
    const cd noise_w = cd(testing::gaussian(5, 1, j), testing::gaussian(5, 2, j));
    const cd noise_p = cd(testing::gaussian(5, 3, j), testing::gaussian(5, 4, j));
    w.push_back(wj + 0.05 * std::abs(wj) * noise_w);
    p.push_back(kT * kK * kK * (kBeta + cd(0, h)) * wj * (1.0 + 0.05 * noise_p));
  }
}

TEST(PressureResponse, RecoversBetaAndDeltaOfACounterClockwiseWave) {
  std::vector<cd> p, w;
  signals(2.0, -kDelta, p, w);
  const PressureResponse r = pressure_response(p, w, kT, kK, 2.0);
  EXPECT_NEAR(r.beta, kBeta, 0.02 * kBeta);
  EXPECT_NEAR(r.delta, kDelta, 0.02 * kDelta);
}

TEST(PressureResponse, TheLagsSignFollowsTheWave) {
  // A clockwise wave is fed by the opposite phase.
  std::vector<cd> p, w;
  signals(-2.0, kDelta, p, w);
  const PressureResponse r = pressure_response(p, w, kT, kK, -2.0);
  EXPECT_NEAR(r.beta, kBeta, 0.02 * kBeta);
  EXPECT_NEAR(r.delta, kDelta, 0.02 * kDelta);
  EXPECT_NEAR(pressure_response(p, w, kT, kK, 2.0).delta, -kDelta, 0.02 * kDelta);
}

TEST(PressureResponse, FromFieldsAlongTheLoop) {
  // r = 1 + eps cos(m theta - omega t) and p = T k^2 eps |beta + i h| cos(m theta - omega t +
  // arg(beta + i h)), sampled node by node.
  const int m = 7;
  const double eps = 0.01, omega = 1.5, k = m;
  const cd g = kT * k * k * cd(kBeta, -kDelta);
  std::vector<cd> p, w;
  for (int j = 0; j < 50; ++j) {
    const double t = 0.1 * j;
    State s;
    testing::set_ring(s, 150, [=](double th) { return 1 + eps * std::cos(m * th - omega * t); });
    double cx = 0, cy = 0;
    node_centroid(s, cx, cy);
    const std::vector<double> theta = node_angles(s, cx, cy);
    std::vector<double> field(theta.size());
    for (std::size_t i = 0; i < theta.size(); ++i)
      field[i] = eps * std::abs(g) * std::cos(m * theta[i] - omega * t + std::arg(g));
    w.push_back(displacement_modes(s, 10)[m]);
    p.push_back(field_modes(theta, field, 10)[m]);
  }
  const PressureResponse r = pressure_response(p, w, kT, k, omega);
  EXPECT_NEAR(r.beta, kBeta, 0.02 * kBeta);
  EXPECT_NEAR(r.delta, kDelta, 0.02 * kDelta);
}

TEST(PressureResponse, NoDisplacementIsNoResponse) {
  const std::vector<cd> p = {1.0, 2.0}, w = {0.0, 0.0};
  EXPECT_EQ(transfer_function(p, w), cd(0.0));
  EXPECT_EQ(pressure_response(p, w, 0.0, 3.0, 1.0).beta, 0.0);
}

}  // namespace
}  // namespace boidloop
