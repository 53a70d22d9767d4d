#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "EigenMatchers.h"
#include "turmell/analysis/CircleFit.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/Twist.h"

namespace turmell::analysis {
namespace {

using test::IsNear;

// Tables 5 and 6 of the paper: circle centres (mm) and directions per trajectory A, B, C, PM.
const std::vector<Eigen::Vector3d> kTable5Centres{{0.8649, 21.38, -67.12},
                                                  {5.713, 55.31, -78.24},
                                                  {-2.442, -26.69, -53.15},
                                                  {1.552, 16.42, -66.83}};
const Eigen::Vector3d kTable5Direction(-0.089, -0.95, 0.31);
const std::vector<Eigen::Vector3d> kTable6Centres{
    {44.44, 18.25, -90.08}, {17.57, 6.768, -69.25}, {1.578, 1.819, -58.07}, {20.87, 8.882, -72.81}};
const Eigen::Vector3d kTable6Direction(-0.75, -0.28, 0.60);

// Table 7 swaps the labels: its "TC" row is the median of Table 6 (inversion, ST), its "ST" row
// the median of Table 5 (flexion, TC). See ERRATA.md.
TEST(CircleAxis, Table7StRowIsTheMedianOfTable5) {
  const std::vector<Eigen::Vector3d> normals(4, kTable5Direction);
  const MedianAxis m = medianAxis(kTable5Centres, normals, kTable5Direction);
  EXPECT_THAT(m.medianCentre_mm, IsNear(Eigen::Vector3d(1.21, 18.9, -67.0), 0.03));
  // The median normal is normalised here; the printed one is not (its norm is 1.003).
  EXPECT_THAT(m.medianNormal, IsNear(Eigen::Vector3d(-0.0890, -0.950, 0.310), 0.004));
  EXPECT_THAT(m.axis.point_mm, IsNear(Eigen::Vector3d(-0.562, 0.0, -60.8), 0.05));
  EXPECT_TRUE(m.sagittalPointValid);
}

TEST(CircleAxis, Table7TcRowIsTheMedianOfTable6) {
  const std::vector<Eigen::Vector3d> normals(4, kTable6Direction);
  const MedianAxis m = medianAxis(kTable6Centres, normals, kTable6Direction);
  EXPECT_THAT(m.medianCentre_mm, IsNear(Eigen::Vector3d(19.2, 7.83, -71.0), 0.05));
  EXPECT_THAT(m.medianNormal, IsNear(Eigen::Vector3d(-0.750, -0.280, 0.600), 0.001));
  EXPECT_THAT(m.axis.point_mm, IsNear(Eigen::Vector3d(-1.74, 0.0, -54.3), 0.05));
}

TEST(CircleAxis, Table8IsThePluckerFormOfTable7) {
  // Table 8 is m = r × ω with Table 7's unrounded r and its printed, not normalised, ω.
  const geometry::Line tc{
      medianAxis(kTable6Centres, {4, kTable6Direction}, kTable6Direction).axis.point_mm,
      kTable6Direction};
  const geometry::Line st{
      medianAxis(kTable5Centres, {4, kTable5Direction}, kTable5Direction).axis.point_mm,
      kTable5Direction};
  Eigen::Matrix<double, 6, 1> tcExpected, stExpected;
  tcExpected << -0.750, -0.280, 0.600, -15.2, 41.7, 0.487;
  stExpected << -0.0890, -0.950, 0.310, -57.8, 5.59, 0.534;
  EXPECT_THAT(tc.plucker().asVector(), IsNear(tcExpected, 0.05));
  EXPECT_THAT(st.plucker().asVector(), IsNear(stExpected, 0.05));
  EXPECT_NEAR(tc.plucker().moment_mm.z(), 0.487, 0.0005);
  EXPECT_NEAR(st.plucker().moment_mm.z(), 0.534, 0.0005);
  EXPECT_NEAR(st.plucker().moment_mm.y(), 5.59, 0.005);
}

TEST(CircleAxis, NormalsAreTurnedIntoOneHemisphereBeforeTheMedian) {
  const std::vector<Eigen::Vector3d> normals{kTable6Direction, -kTable6Direction, kTable6Direction,
                                             -kTable6Direction};
  const MedianAxis m = medianAxis(kTable6Centres, normals, -kTable6Direction);
  EXPECT_THAT(m.medianNormal, IsNear((-kTable6Direction).normalized().eval(), 1e-12));
}

TEST(PlaneFit, RepresentsVerticalPlanesThatEquation47Cannot) {
  // The sagittal-like plane y = 2 contains the z direction.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(std::cos(i * 0.3) * 40.0, 2.0, std::sin(i) * 30.0);
  const auto plane = fitPlaneTls(pts);
  ASSERT_TRUE(plane);
  EXPECT_NEAR(std::abs(plane->normal.y()), 1.0, 1e-12);
  EXPECT_NEAR(plane->rms_mm, 0.0, 1e-9);
  EXPECT_NEAR(plane->centroid_mm.y(), 2.0, 1e-12);
}

TEST(PlaneFit, RefusesCollinearAndTooFewPoints) {
  EXPECT_FALSE(fitPlaneTls({{0, 0, 0}, {1, 1, 1}}));
  EXPECT_FALSE(fitPlaneTls({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}));
}

std::vector<Eigen::Vector2d> arc(const Eigen::Vector2d& c, double r, double from_deg, double to_deg,
                                 int n, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) {
    const double a = geometry::degToRad(from_deg + (to_deg - from_deg) * i / (n - 1));
    pts.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)) +
                  noise * Eigen::Vector2d(N(rng), N(rng)));
  }
  return pts;
}

TEST(CircleFit, KasaRecoversAnExactCircle) {
  const auto c = fitCircleKasa(arc({300.0, -120.0}, 65.0, -20.0, 35.0, 30, 0.0, 1));
  ASSERT_TRUE(c);
  EXPECT_THAT(c->centre_mm, IsNear(Eigen::Vector2d(300.0, -120.0), 1e-8));
  EXPECT_NEAR(c->radius_mm, 65.0, 1e-8);
}

TEST(CircleFit, GeometricFitBeatsKasaOnShortNoisyArcs) {
  // Kåsa's algebraic distance shrinks the radius on short arcs; averaged over many arcs the
  // geometric fit's radius error is smaller.
  double kasa = 0.0, geometric = 0.0;
  for (std::uint64_t s = 1; s <= 40; ++s) {
    const auto pts = arc({10.0, 5.0}, 70.0, 0.0, 40.0, 60, 0.5, s);
    const auto k = fitCircleKasa(pts);
    ASSERT_TRUE(k);
    const auto g = fitCircleGeometric(pts, *k);
    ASSERT_TRUE(g);
    EXPECT_LE(g->rms_mm, k->rms_mm + 1e-12);
    kasa += k->radius_mm - 70.0;
    geometric += g->radius_mm - 70.0;
  }
  EXPECT_LT(std::abs(geometric), std::abs(kasa));
}

TEST(CircleFit3d, RecoversCentreAndNormalOfARotatedTrajectory) {
  // Points of a rigid body rotating about a known axis trace circles centred on it.
  const geometry::Line axis{{3.0, 0.0, -50.0}, Eigen::Vector3d(0.1, 0.98, -0.17).normalized()};
  const kinematics::Twist xi = kinematics::Twist::revolute(axis);
  const Eigen::Vector3d p0(60.0, 10.0, -120.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 25; ++i)
    pts.push_back(xi.exp(geometry::degToRad(-25.0 + 40.0 * i / 24)) * p0);
  for (CircleMethod m : {CircleMethod::Kasa, CircleMethod::Geometric}) {
    const auto c = fitCircle3d(pts, m);
    ASSERT_TRUE(c);
    EXPECT_NEAR(std::abs(c->normal.dot(axis.direction)), 1.0, 1e-10);
    EXPECT_NEAR(axis.distanceTo(c->centre_mm), 0.0, 1e-8);
    EXPECT_NEAR(c->radius_mm, axis.distanceTo(p0), 1e-8);
    EXPECT_NEAR(c->rms_mm, 0.0, 1e-8);
  }
}

}  // namespace
}  // namespace turmell::analysis
