#include "analysis/boundary_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

using testing::pi;

// An angle brought into [-pi, pi].
double wrap(double a) {
  return std::remainder(a, 2 * pi);
}

State shape(const std::function<double(double)>& r, double cx = 0, double cy = 0, double turn = 0) {
  State s;
  testing::set_ring(s, 150, r, cx, cy, turn);
  return s;
}

double lumpy(double th) {
  return 1 + 0.03 * std::cos(2 * th + 0.4) + 0.02 * std::cos(5 * th - 1.1) +
         0.015 * std::cos(13 * th + 2.0);
}

TEST(BoundaryModes, SingleModeRing) {
  const double eps = 0.05;
  const BoundaryModes modes =
      boundary_modes(shape([=](double th) { return 1 + eps * std::cos(5 * th); }));
  ASSERT_EQ(modes.m_max(), 40);
  EXPECT_NEAR(modes.amplitude[0], 1.0, 1e-12);
  EXPECT_NEAR(modes.amplitude[5], eps, 1e-3 * eps);
  EXPECT_NEAR(modes.phase[5], 0.0, 1e-9);
  for (int m = 1; m <= modes.m_max(); ++m)
    if (m != 5) {
      EXPECT_LT(modes.amplitude[m], 1e-3 * eps) << "m = " << m;
    }
  const DominantMode d = dominant_mode(modes);
  EXPECT_EQ(d.m, 5);
  EXPECT_NEAR(d.amplitude, eps, 1e-3 * eps);
  EXPECT_NEAR(d.relative, eps, 1e-3 * eps);
  EXPECT_NE(dominant_mode(modes, 6).m, 5);
}

TEST(BoundaryModes, PhaseReconstructsTheShape) {
  const BoundaryModes modes = boundary_modes(shape(lumpy));
  EXPECT_NEAR(modes.amplitude[2], 0.03, 1e-6);
  EXPECT_NEAR(modes.amplitude[5], 0.02, 1e-6);
  EXPECT_NEAR(modes.amplitude[13], 0.015, 1e-6);
  EXPECT_NEAR(modes.phase[2], 0.4, 1e-4);
  EXPECT_NEAR(modes.phase[5], -1.1, 1e-4);
  EXPECT_NEAR(modes.phase[13], 2.0, 1e-4);
  for (double th : {0.0, 0.3, 2.0, 4.5}) {
    double r = 0;
    for (int m = 0; m <= modes.m_max(); ++m)
      r += modes.amplitude[m] * std::cos(m * th + modes.phase[m]);
    EXPECT_NEAR(r, lumpy(th), 1e-3);
  }
}

TEST(BoundaryModes, EllipseIsModeTwo) {
  const double a = 1.1, b = 0.9;
  State s;
  testing::set_ring(s, 150, [](double) { return 1.0; });
  for (int i = 0; i < s.n_nodes(); ++i) s.nx[i] *= a, s.ny[i] *= b;
  for (ModeAverage avg : {ModeAverage::nodes, ModeAverage::angle}) {
    const BoundaryModes modes = boundary_modes(s, 40, avg);
    EXPECT_EQ(dominant_mode(modes).m, 2);
    EXPECT_NEAR(wrap(modes.phase[2]), 0.0, 1e-9);  // long axis along x
    for (int m = 1; m <= modes.m_max(); m += 2) EXPECT_LT(modes.amplitude[m], 1e-12);
  }
  // The Fourier series of r(theta) = ab / sqrt(b^2 cos^2 + a^2 sin^2): A_2 = (a - b)/2 to first
  // order in the eccentricity.
  const BoundaryModes modes = boundary_modes(s, 40, ModeAverage::angle);
  EXPECT_NEAR(modes.amplitude[2], (a - b) / 2, 0.05 * (a - b) / 2);
  EXPECT_LT(modes.amplitude[4], 0.1 * modes.amplitude[2]);
}

// Nodes at equal arc length along r = 1 + eps cos(m theta), as stiff springs would hold them.
State equal_arc_ring(int n, int m, double eps) {
  const int fine = 200000;
  std::vector<double> arc(fine + 1, 0.0);
  auto point = [&](double th, double& x, double& y) {
    const double r = 1 + eps * std::cos(m * th);
    x = r * std::cos(th), y = r * std::sin(th);
  };
  double px, py;
  point(0, px, py);
  for (int k = 1; k <= fine; ++k) {
    double x, y;
    point(2 * pi * k / fine, x, y);
    arc[k] = arc[k - 1] + std::hypot(x - px, y - py);
    px = x, py = y;
  }
  State s = testing::circle(n);
  for (int i = 0, k = 0; i < n; ++i) {
    const double target = arc[fine] * i / n;
    while (arc[k + 1] < target) ++k;
    const double f = (target - arc[k]) / (arc[k + 1] - arc[k]);
    point(2 * pi * (k + f) / fine, s.nx[i], s.ny[i]);
  }
  return s;
}

TEST(BoundaryModes, NodeAverageDoublesTheAmplitudeOfEquallySpacedNodes) {
  const double eps = 0.02;
  const State s = equal_arc_ring(150, 2, eps);
  EXPECT_NEAR(boundary_modes(s, 40, ModeAverage::angle).amplitude[2], eps, 0.01 * eps);
  EXPECT_NEAR(boundary_modes(s).amplitude[2], 2 * eps, 0.05 * eps);
}

TEST(BoundaryModes, TranslationChangesNothing) {
  const BoundaryModes a = boundary_modes(shape(lumpy));
  const BoundaryModes b = boundary_modes(shape(lumpy, 4.0, -2.5));
  EXPECT_NEAR(b.cx - a.cx, 4.0, 1e-12);
  EXPECT_NEAR(b.cy - a.cy, -2.5, 1e-12);
  for (int m = 0; m <= a.m_max(); ++m) {
    EXPECT_NEAR(a.amplitude[m], b.amplitude[m], 1e-12) << "m = " << m;
    if (a.amplitude[m] > 1e-3) {
      EXPECT_NEAR(wrap(a.phase[m] - b.phase[m]), 0.0, 1e-9);
    }
  }
}

TEST(BoundaryModes, RotationChangesPhaseOnly) {
  const double turn = 0.37;
  const BoundaryModes a = boundary_modes(shape(lumpy));
  const BoundaryModes b = boundary_modes(shape(lumpy, 0, 0, turn));
  for (int m = 0; m <= a.m_max(); ++m) {
    EXPECT_NEAR(a.amplitude[m], b.amplitude[m], 1e-12) << "m = " << m;
    if (a.amplitude[m] > 1e-3) {
      EXPECT_NEAR(wrap(b.phase[m] - (a.phase[m] - m * turn)), 0.0, 1e-9);
    }
  }
}

TEST(BoundaryModes, BandSumsOfFig4) {
  const BoundaryModes modes = boundary_modes(shape(lumpy));
  EXPECT_NEAR(band_sum(modes, 3, 7), 0.02, 1e-5);
  EXPECT_NEAR(band_sum(modes, 10, 20), 0.015, 1e-5);
  EXPECT_NEAR(band_sum(modes, 30, 100), band_sum(modes, 30, 40), 0.0);
  EXPECT_EQ(band_sum(modes, 7, 3), 0.0);
}

TEST(BoundaryModes, CircleHasNoDominantMode) {
  const BoundaryModes modes = boundary_modes(testing::circle(150));
  EXPECT_LT(dominant_mode(modes).relative, 1e-12);
  EXPECT_EQ(boundary_modes(testing::circle(150), 0).m_max(), 0);
  EXPECT_EQ(dominant_mode(boundary_modes(testing::circle(150), 1)).m, 0);
}

}  // namespace
}  // namespace boidloop
