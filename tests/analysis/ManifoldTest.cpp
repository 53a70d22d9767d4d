#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "EigenMatchers.h"
#include "FiniteDifference.h"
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
  for (auto [t1, t2] : {std::pair{0.0, 0.0}, {12.0, -8.0}}) {
    const Eigen::MatrixXd J = test::centralDifferenceJacobian(  // mm per degree
        [&](const Eigen::VectorXd& theta_deg) {
          return Eigen::VectorXd(m.platformAt(theta_deg[0], theta_deg[1]).PM);
        },
        Eigen::Vector2d(t1, t2), 1e-4);
    const Eigen::Matrix2d expected = J.transpose() * J;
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

double polygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % polygon.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

bool contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& x) {
  bool in = false;  // even–odd ray casting
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) &&
        x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

// Samples every `step` degrees along the segment from a to b.
void addSegment(std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d a, Eigen::Vector2d b,
                double step = 0.25) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  for (int k = 0; k <= n; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / n));
}

double distanceToSegment(const Eigen::Vector2d& x, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (x - (a + t * (b - a))).norm();
}

// The area of the set within r of any of the segments, by counting a fine grid: an independent
// computation of what the outline of their samples should enclose.
double tubeArea(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& segments,
                double r) {
  const double h = 0.05;
  int count = 0;
  for (double x = -40.0; x <= 40.0; x += h) {
    for (double y = -40.0; y <= 40.0; y += h) {
      for (const auto& [a, b] : segments) {
        if (distanceToSegment({x, y}, a, b) <= r) {
          ++count;
          break;
        }
      }
    }
  }
  return count * h * h;
}

TEST(RomOutline, OfACrossOfTwoTrialsIsTheCrossNotTheSquare) {
  // Flexion along θ1 from −25° to 15°, inversion along θ2 from −10° to 20°.
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments{
      {{-25.0, 0.0}, {15.0, 0.0}}, {{0.0, -10.0}, {0.0, 20.0}}};
  std::vector<Eigen::Vector2d> pts;
  for (const auto& [a, b] : segments) addSegment(pts, a, b);
  const double r = kRomOutlineRadius_deg;
  const auto outline = romOutline(pts);
  ASSERT_GE(outline.size(), 20u);
  EXPECT_NEAR(polygonArea(outline), tubeArea(segments, r), 0.02 * tubeArea(segments, r));
  // The convex hull would hold the unvisited quadrants; the outline does not.
  EXPECT_FALSE(contains(outline, {8.0, 8.0}));
  EXPECT_FALSE(contains(outline, {-10.0, -5.0}));
  EXPECT_TRUE(contains(outline, {-24.0, 0.0}));
  EXPECT_TRUE(contains(outline, {0.0, 19.0}));
  EXPECT_TRUE(contains(outline, {14.0, 0.5 * r}));
  EXPECT_FALSE(contains(outline, {14.0, 1.5 * r}));
  EXPECT_LT(polygonArea(outline), 0.5 * 0.5 * 40.0 * 30.0);  // half the hull's area
}

TEST(RomOutline, OfAnLShapeLeavesTheInsideCornerOut) {
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments{
      {{0.0, 0.0}, {30.0, 0.0}}, {{0.0, 0.0}, {0.0, 20.0}}};
  std::vector<Eigen::Vector2d> pts;
  for (const auto& [a, b] : segments) addSegment(pts, a, b);
  const double r = 3.0;
  const auto outline = romOutline(pts, r);
  EXPECT_NEAR(polygonArea(outline), tubeArea(segments, r), 0.02 * tubeArea(segments, r));
  EXPECT_FALSE(contains(outline, {15.0, 10.0}));
  EXPECT_TRUE(contains(outline, {29.0, 2.0}));
  EXPECT_TRUE(contains(outline, {-2.0, -2.0}));  // round outer corner, within r of (0, 0)
  EXPECT_FALSE(contains(outline, {-2.5, -2.5}));
}

TEST(RomOutline, OfAFilledDiscIsTheDiscGrownByTheRadius) {
  const double R = 20.0;
  std::vector<Eigen::Vector2d> pts;
  // Rings 0.5° apart out to R, samples 0.5° apart along each.
  for (double rho = 0.0; rho <= R + 1e-9; rho += 0.5) {
    const int n = std::max(1, static_cast<int>(std::ceil(2.0 * geometry::kPi * rho / 0.5)));
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * geometry::kPi * k / n;
      pts.emplace_back(5.0 + rho * std::cos(a), -3.0 + rho * std::sin(a));
    }
  }
  const double r = kRomOutlineRadius_deg;
  const auto outline = romOutline(pts);
  EXPECT_NEAR(polygonArea(outline), geometry::kPi * (R + r) * (R + r),
              0.01 * geometry::kPi * (R + r) * (R + r));
  for (const Eigen::Vector2d& p : outline) {
    EXPECT_NEAR((p - Eigen::Vector2d(5.0, -3.0)).norm(), R + r, 0.1);
  }
}

TEST(RomOutline, FillsTheRegionAClosedTrajectoryEncloses) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < 720; ++k) {
    const double a = 2.0 * geometry::kPi * k / 720.0;
    pts.emplace_back(15.0 * std::cos(a), 10.0 * std::sin(a));
  }
  const auto outline = romOutline(pts, 1.0);
  EXPECT_TRUE(contains(outline, {0.0, 0.0}));
  // An ellipse with semi-axes grown by about the radius.
  EXPECT_NEAR(polygonArea(outline), geometry::kPi * 16.0 * 11.0, 0.02 * geometry::kPi * 16 * 11);
}

TEST(RomOutline, IsClosedCounterClockwiseAndOfTheLargestIsland) {
  std::vector<Eigen::Vector2d> pts;
  addSegment(pts, {0.0, 0.0}, {20.0, 0.0});
  addSegment(pts, {0.0, 30.0}, {5.0, 30.0});  // a small island far away
  const auto outline = romOutline(pts);
  ASSERT_GE(outline.size(), 3u);
  EXPECT_GT(polygonArea(outline), 0.0);
  EXPECT_NE(outline.front(), outline.back());
  EXPECT_TRUE(contains(outline, {10.0, 0.0}));
  EXPECT_FALSE(contains(outline, {2.5, 30.0}));
}

TEST(RomOutline, OfOnePointIsACircleAndOfNothingIsEmpty) {
  const auto one = romOutline({{3.0, 4.0}}, 2.0);
  ASSERT_GE(one.size(), 8u);
  for (const Eigen::Vector2d& p : one)
    EXPECT_NEAR((p - Eigen::Vector2d(3.0, 4.0)).norm(), 2.0, 0.05);
  EXPECT_TRUE(romOutline({}).empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(romOutline({{nan, 1.0}}).empty());
}

}  // namespace
}  // namespace turmell::analysis
