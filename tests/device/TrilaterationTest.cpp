#include "turmell/device/Trilateration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "DeviceTestUtil.h"
#include "EigenMatchers.h"
#include "turmell/geometry/Line.h"

namespace turmell::device {
namespace {

using test::IsNear;

const WireLengths kHomeLengths{100.246910, 112.231676, 115.259749, 157.091388,
                               118.956337, 150.955877, 118.682610};

void expectNoNaN(const TrilaterationResult& r) {
  for (const Eigen::Vector3d* v :
       {&r.vertices_base.A, &r.vertices_base.B, &r.vertices_base.C, &r.vertices_base.PM})
    EXPECT_TRUE(v->allFinite());
  EXPECT_TRUE(std::isfinite(r.sideMismatch_mm));
}

TEST(AnalyticTrilateration, SolvesTheHomeTestVector) {
  const DeviceProfile& p = defaultDeviceProfile();
  const AnalyticTrilateration solver(p);
  EXPECT_EQ(solver.apex(), Vertex::A);
  const TrilaterationResult r = solver.solve(kHomeLengths);
  ASSERT_TRUE(r.ok()) << statusWord(r.status);
  // The lengths are printed to 1e-6 mm; C amplifies their rounding the most.
  EXPECT_THAT(r.vertices_base.A, IsNear(Eigen::Vector3d(-122.3034, -0.7977, -100), 1e-4));
  EXPECT_THAT(r.vertices_base.B, IsNear(Eigen::Vector3d(50.2512, -100.3357, -100), 1e-4));
  EXPECT_THAT(r.vertices_base.C, IsNear(Eigen::Vector3d(49.9828, 98.8542, -100), 1e-3));
}

TEST(AnalyticTrilateration, RecoversRandomPosesExactly) {
  const DeviceProfile& p = defaultDeviceProfile();
  const AnalyticTrilateration solver(p);
  std::mt19937 rng(20240611);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Isometry3d T = test::randomPoseNearHome(p, rng);
    const kinematics::PlatformPoints truth = p.verticesAt(T);
    const TrilaterationResult r = solver.solve(p.lengthsFor(truth));
    ASSERT_TRUE(r.ok()) << "pose " << k << ": " << statusWord(r.status);
    EXPECT_THAT(r.vertices_base.A, IsNear(truth.A, 1e-6)) << "pose " << k;
    EXPECT_THAT(r.vertices_base.B, IsNear(truth.B, 1e-6)) << "pose " << k;
    EXPECT_THAT(r.vertices_base.C, IsNear(truth.C, 1e-6)) << "pose " << k;
    EXPECT_THAT(r.vertices_base.PM, IsNear(truth.PM, 1e-6)) << "pose " << k;
    EXPECT_NEAR(r.sideMismatch_mm, 0.0, 1e-6);
  }
}

// Reflection of `x` in the plane through a, b, c.
Eigen::Vector3d mirror(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  return x - 2.0 * n.dot(x - a) * n;
}

TEST(AnalyticTrilateration, PicksTheBranchesWhoseSideMatchesThePlatform) {
  // B's two candidates are mirror images in the plane of its two anchors and A (likewise C's).
  // Where a mirror also lies below the base, "below the base" cannot choose: eq. 37 must. Look
  // for such poses and check that the true vertices come back.
  const DeviceProfile& p = defaultDeviceProfile();
  const AnalyticTrilateration solver(p);
  const double side = p.side_mm(Vertex::B, Vertex::C);
  std::mt19937 rng(99);
  int ambiguous = 0;
  for (int k = 0; k < 3000 && ambiguous < 50; ++k) {
    const kinematics::PlatformPoints truth =
        p.verticesAt(test::randomPoseNearHome(p, rng, 30.0, 40.0));
    const Eigen::Vector3d mirrorB =
        mirror(truth.B, p.sensors[3].anchor_base_mm, p.sensors[4].anchor_base_mm, truth.A);
    const Eigen::Vector3d mirrorC =
        mirror(truth.C, p.sensors[5].anchor_base_mm, p.sensors[6].anchor_base_mm, truth.A);
    if (mirrorB.z() >= 0.0 && mirrorC.z() >= 0.0) continue;
    // Only poses where the wrong pairs visibly break the side B–C test the choice.
    if (std::abs((mirrorB - truth.C).norm() - side) < 1.0 ||
        std::abs((truth.B - mirrorC).norm() - side) < 1.0 ||
        std::abs((mirrorB - mirrorC).norm() - side) < 1.0)
      continue;
    ++ambiguous;
    const TrilaterationResult r = solver.solve(p.lengthsFor(truth));
    ASSERT_TRUE(r.ok()) << statusWord(r.status);
    EXPECT_THAT(r.vertices_base.B, IsNear(truth.B, 1e-6)) << "pose " << k;
    EXPECT_THAT(r.vertices_base.C, IsNear(truth.C, 1e-6)) << "pose " << k;
    // The mirrors satisfy the same wires and sides to A.
    EXPECT_NEAR((mirrorB - truth.A).norm(), (truth.B - truth.A).norm(), 1e-9);
  }
  EXPECT_GE(ambiguous, 10) << "too few poses with a second branch below the base";
}

TEST(AnalyticTrilateration, ApexIsTakenBelowTheBase) {
  // The apex's anchors lie in z = 0: its two candidates are mirror images in the base plane.
  const DeviceProfile& p = defaultDeviceProfile();
  std::mt19937 rng(7);
  for (int k = 0; k < 100; ++k) {
    const TrilaterationResult r =
        AnalyticTrilateration(p).solve(p.lengthsAt(test::randomPoseNearHome(p, rng)));
    ASSERT_TRUE(r.ok());
    EXPECT_LT(r.vertices_base.A.z(), 0.0);
    EXPECT_LT(r.vertices_base.B.z(), 0.0);
    EXPECT_LT(r.vertices_base.C.z(), 0.0);
  }
}

TEST(AnalyticTrilateration, NonFiniteLengthIsAStatusNotANaN) {
  const AnalyticTrilateration solver(defaultDeviceProfile());
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    WireLengths l = kHomeLengths;
    l[4] = bad;
    const TrilaterationResult r = solver.solve(l);
    EXPECT_EQ(r.status, TrilaterationStatus::NonFiniteLength);
    EXPECT_EQ(r.failedSensor, 4);
    EXPECT_EQ(r.failedVertex, Vertex::B);
    expectNoNaN(r);
  }
}

TEST(AnalyticTrilateration, LengthOutsideTheSensorRangeIsAStatus) {
  const DeviceProfile& p = defaultDeviceProfile();
  const AnalyticTrilateration solver(p);
  WireLengths l = kHomeLengths;
  l[6] = p.sensors[6].maxLength_mm + 1.0;
  TrilaterationResult r = solver.solve(l);
  EXPECT_EQ(r.status, TrilaterationStatus::LengthOutOfRange);
  EXPECT_EQ(r.failedSensor, 6);
  EXPECT_EQ(r.failedVertex, Vertex::C);
  expectNoNaN(r);
  l = kHomeLengths;
  l[0] = -1.0;
  r = solver.solve(l);
  EXPECT_EQ(r.status, TrilaterationStatus::LengthOutOfRange);
  EXPECT_EQ(r.failedSensor, 0);
}

TEST(AnalyticTrilateration, ApexSpheresThatDoNotMeetAreAStatus) {
  // l1M1 short: its sphere cannot reach the circle where the other two meet. The radicand of
  // eq. 34 goes negative.
  const AnalyticTrilateration solver(defaultDeviceProfile());
  WireLengths l = kHomeLengths;
  l[0] = 20.0;
  const TrilaterationResult r = solver.solve(l);
  EXPECT_EQ(r.status, TrilaterationStatus::SpheresDoNotMeet);
  EXPECT_EQ(r.failedVertex, Vertex::A);
  expectNoNaN(r);
  EXPECT_STREQ(statusWord(r.status), "no_intersection");
}

TEST(AnalyticTrilateration, SecondAndThirdVertexInfeasibilityIsNamed) {
  const AnalyticTrilateration solver(defaultDeviceProfile());
  WireLengths l = kHomeLengths;
  l[3] = 60.0;  // B's two wires far too short to reach a point 199 mm from A
  l[4] = 60.0;
  TrilaterationResult r = solver.solve(l);
  EXPECT_EQ(r.status, TrilaterationStatus::SpheresDoNotMeet);
  EXPECT_EQ(r.failedVertex, Vertex::B);
  expectNoNaN(r);
  l = kHomeLengths;
  l[5] = 400.0;  // C's wires disagree by more than the distance of their anchors
  r = solver.solve(l);
  EXPECT_EQ(r.status, TrilaterationStatus::SpheresDoNotMeet);
  EXPECT_EQ(r.failedVertex, Vertex::C);
  expectNoNaN(r);
}

TEST(AnalyticTrilateration, TangentToleranceAcceptsNearTangentSpheres) {
  // A in the base plane (the plane of its anchors): its spheres just touch. Shortening the three
  // wires by 0.05 mm makes them miss by about that much.
  // Tilt the platform about its side B–C until A reaches z = 0.
  const DeviceProfile& p = defaultDeviceProfile();
  const kinematics::PlatformPoints home = p.homeVertices_base();
  const geometry::Line bc = geometry::Line::throughPoints(home.B, home.C);
  const double rho = bc.distanceTo(home.A);
  kinematics::PlatformPoints flat;
  for (double sign : {-1.0, 1.0}) {
    Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
    tilt.translate(home.B);
    tilt.rotate(Eigen::AngleAxisd(sign * std::asin(100.0 / rho), bc.direction));
    tilt.translate(-home.B);
    const kinematics::PlatformPoints candidate = p.verticesAt(tilt * p.T_base_platform_home);
    if (std::abs(candidate.A.z()) < 1e-9) flat = candidate;
  }
  ASSERT_NEAR(flat.A.z(), 0.0, 1e-9);
  // Changing the three wires by 0.05 mm one way or the other makes the spheres miss by about that
  // much (which way depends on where A's foot lies relative to its anchor triangle).
  WireLengths l;
  bool missing = false;
  for (double delta : {-0.05, 0.05}) {
    l = p.lengthsFor(flat);
    for (int k : {0, 1, 2}) l[static_cast<std::size_t>(k)] += delta;
    if (AnalyticTrilateration(p).solve(l).status == TrilaterationStatus::SpheresDoNotMeet) {
      missing = true;
      break;
    }
  }
  ASSERT_TRUE(missing);
  TrilaterationOptions loose;
  loose.tangentTolerance_mm = 0.1;
  const TrilaterationResult r = AnalyticTrilateration(p, loose).solve(l);
  ASSERT_EQ(r.status, TrilaterationStatus::Ok) << statusWord(r.status);
  expectNoNaN(r);
  // Taken as tangent: in the plane of the anchors, and within the tolerance of each sphere.
  EXPECT_NEAR(r.vertices_base.A.z(), 0.0, 1e-9);
  double miss = 0.0;
  for (int k : {0, 1, 2}) {
    const auto i = static_cast<std::size_t>(k);
    miss = std::max(miss, (r.vertices_base.A - p.sensors[i].anchor_base_mm).norm() - l[i]);
  }
  EXPECT_GT(miss, 0.0);
  EXPECT_LE(miss, 0.1 + 1e-12);
  // A tolerance below that miss refuses the same lengths.
  TrilaterationOptions tight;
  tight.tangentTolerance_mm = 0.9 * miss;
  EXPECT_EQ(AnalyticTrilateration(p, tight).solve(l).status, TrilaterationStatus::SpheresDoNotMeet);
  EXPECT_LT((r.vertices_base.A - flat.A).norm(), 1.0);
}

TEST(AnalyticTrilateration, ApexOnTheLineOfBsAnchorsIsDegenerate) {
  // A degenerate case: A on the line of B's two anchors (so the frame of B's three spheres is
  // undefined). Build a profile whose B anchors are collinear with the home A.
  DeviceProfile p = defaultDeviceProfile();
  const kinematics::PlatformPoints home = p.homeVertices_base();
  // Put l1M2's and l2M2's anchors on the vertical line through the home A, at z = 0 and z = 50.
  p.sensors[3].anchor_base_mm = Eigen::Vector3d(home.A.x(), home.A.y(), 0.0);
  p.sensors[4].anchor_base_mm = Eigen::Vector3d(home.A.x(), home.A.y(), 50.0);
  ASSERT_TRUE(p.validate().isEmpty()) << p.validate().toStdString();
  const TrilaterationResult r = AnalyticTrilateration(p).solve(p.lengthsFor(home));
  EXPECT_EQ(r.status, TrilaterationStatus::Degenerate);
  EXPECT_EQ(r.failedVertex, Vertex::B);
  expectNoNaN(r);
}

TEST(AnalyticTrilateration, VertexAboveTheBaseIsAStatus) {
  // B's two anchors on a line through A's foot point: the plane of B's sphere centres (its two
  // anchors and A) is vertical, so B's two candidates are mirror images across a vertical plane
  // and share their height. Lengths of a B above the base then leave no branch below it.
  DeviceProfile p = defaultDeviceProfile();
  const kinematics::PlatformPoints home = p.homeVertices_base();
  p.sensors[3].anchor_base_mm = Eigen::Vector3d(home.A.x() + 50.0, home.A.y(), 0.0);
  p.sensors[4].anchor_base_mm = Eigen::Vector3d(home.A.x() + 100.0, home.A.y(), 0.0);
  ASSERT_TRUE(p.validate().isEmpty()) << p.validate().toStdString();
  const double side = p.side_mm(Vertex::A, Vertex::B);
  const Eigen::Vector3d B_above = home.A + side * Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  ASSERT_GT(B_above.z(), 0.0);
  WireLengths l = p.lengthsFor(home);
  l[3] = (B_above - p.sensors[3].anchor_base_mm).norm();
  l[4] = (B_above - p.sensors[4].anchor_base_mm).norm();
  const TrilaterationResult r = AnalyticTrilateration(p).solve(l);
  EXPECT_EQ(r.status, TrilaterationStatus::AboveBase) << statusWord(r.status);
  EXPECT_EQ(r.failedVertex, Vertex::B);
  expectNoNaN(r);
}

TEST(AnalyticTrilateration, StatusWordsAreDistinct) {
  const TrilaterationStatus all[] = {TrilaterationStatus::Ok,
                                     TrilaterationStatus::NonFiniteLength,
                                     TrilaterationStatus::LengthOutOfRange,
                                     TrilaterationStatus::SpheresDoNotMeet,
                                     TrilaterationStatus::Degenerate,
                                     TrilaterationStatus::AboveBase};
  for (auto a : all) {
    for (auto b : all) {
      if (a != b) {
        EXPECT_STRNE(statusWord(a), statusWord(b));
      }
    }
  }
  EXPECT_STREQ(statusWord(TrilaterationStatus::Ok), "ok");
}

}  // namespace
}  // namespace turmell::device
