#include <gtest/gtest.h>

#include <cmath>

#include "EigenMatchers.h"
#include "turmell/analysis/Manifold.h"
#include "turmell/analysis/Simulator.h"
#include "turmell/geometry/Units.h"

namespace turmell::analysis {
namespace {

using test::IsNear;

TwoAxisModel model() { return simulateTrials(SimulationOptions{}).truth; }

TEST(CentreSurface, SamplesTheForwardKinematicsOnAGrid) {
  const TwoAxisModel m = model();
  const CentreSurface s = sampleCentreSurface(m, ChartRange{-20, 10, -5, 15}, 7, 5);
  ASSERT_EQ(s.theta1_deg.size(), 7u);
  ASSERT_EQ(s.points_mm.size(), 35u);
  EXPECT_DOUBLE_EQ(s.theta1_deg.back(), 10.0);
  EXPECT_DOUBLE_EQ(s.theta2_deg.front(), -5.0);
  EXPECT_THAT(s.at(3, 2), IsNear(m.platformAt(s.theta1_deg[3], s.theta2_deg[2]).PM, 1e-12));
}

TEST(Metric, IsTheFirstFundamentalFormOfTheCentreSurface) {
  const TwoAxisModel m = model();
  const double h = 1e-4;
  for (auto [t1, t2] : {std::pair{0.0, 0.0}, {12.0, -8.0}}) {
    const Eigen::Vector3d d1 =
        (m.platformAt(t1 + h, t2).PM - m.platformAt(t1 - h, t2).PM) / (2 * h);
    const Eigen::Vector3d d2 =
        (m.platformAt(t1, t2 + h).PM - m.platformAt(t1, t2 - h).PM) / (2 * h);
    Eigen::Matrix2d expected;
    expected << d1.dot(d1), d1.dot(d2), d1.dot(d2), d2.dot(d2);
    EXPECT_THAT(metricAt(m, t1, t2), IsNear(expected, 1e-6));
    EXPECT_GT(metricAt(m, t1, t2).determinant(), 0.0);
  }
}

TEST(Geodesic, IsNoLongerThanTheStraightChartLineAndNoShorterThanTheChord) {
  const TwoAxisModel m = model();
  const Eigen::Vector2d a(-20.0, -10.0), b(15.0, 18.0);
  const auto g = geodesic(m, a, b);
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->converged);
  EXPECT_THAT(g->chart_deg.front(), IsNear(a, 1e-12));
  EXPECT_THAT(g->chart_deg.back(), IsNear(b, 1e-12));
  std::vector<Eigen::Vector2d> line;
  for (int k = 0; k <= 64; ++k) line.push_back(a + (b - a) * (k / 64.0));
  EXPECT_LE(g->length_mm, chartPathLength(m, line) + 1e-9);
  EXPECT_GE(g->length_mm, (m.platformAt(b.x(), b.y()).PM - m.platformAt(a.x(), a.y()).PM).norm());
  EXPECT_NEAR(g->length_mm, chartPathLength(m, g->chart_deg), 1e-9);
}

TEST(Geodesic, ConservesTheMomentAboutTheTalocruralAxis) {
  // Rotation about the TC axis maps the surface onto itself (it is a surface of revolution about
  // that axis), so along a geodesic the component of the unit tangent along the Killing field
  // ω1 × (p − q1) is constant (Clairaut's relation).
  const TwoAxisModel m = model();
  const auto g = geodesic(m, {-25.0, -12.0}, {20.0, 15.0}, 128);
  ASSERT_TRUE(g);
  std::vector<double> c;
  for (std::size_t k = 1; k + 1 < g->points_mm.size(); ++k) {
    const Eigen::Vector3d T = (g->points_mm[k + 1] - g->points_mm[k - 1]).normalized();
    const Eigen::Vector3d K = m.tc.direction.cross(g->points_mm[k] - m.tc.point_mm);
    c.push_back(K.dot(T));
  }
  const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
  EXPECT_LT(*hi - *lo, 1e-3 * std::abs(c.front()) + 1e-6) << "range " << *lo << " .. " << *hi;
}

TEST(Geodesic, NodesAreEvenlySpacedInArclength) {
  const auto g = geodesic(model(), {-10.0, 5.0}, {10.0, -5.0}, 32);
  ASSERT_TRUE(g);
  const double step = g->length_mm / 32.0;
  for (std::size_t k = 1; k < g->points_mm.size(); ++k)
    EXPECT_NEAR((g->points_mm[k] - g->points_mm[k - 1]).norm(), step, 1e-3 * step);
}

TEST(RomOutline, IsTheConvexHullOfTheVisitedChartPoints) {
  const std::vector<Eigen::Vector2d> pts{{0, 0}, {10, 0}, {10, 5}, {0, 5}, {5, 2}, {5, 5}, {0, 0}};
  const auto hull = romOutline(pts);
  ASSERT_EQ(hull.size(), 4u);
  double area = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& p = hull[i];
    const Eigen::Vector2d& q = hull[(i + 1) % hull.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  EXPECT_NEAR(area / 2.0, 50.0, 1e-12);  // counter-clockwise: positive
  EXPECT_EQ(romOutline({{1, 1}, {1, 1}}).size(), 1u);
}

}  // namespace
}  // namespace turmell::analysis
