#include <gtest/gtest.h>

#include "EigenMatchers.h"
#include "turmell/geometry/Line.h"

namespace turmell::geometry {
namespace {

using test::IsNear;

TEST(Line, IntersectsTheSagittalPlane) {
  const Line l = Line::throughPoints({1.0, -2.0, 3.0}, {2.0, 2.0, 3.0});
  const auto p = l.intersectPlane(Eigen::Vector3d::UnitY(), 0.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_THAT(*p, IsNear(Eigen::Vector3d(1.5, 0.0, 3.0), 1e-12));
}

TEST(Line, ParallelToThePlaneHasNoIntersection) {
  const Line l{{0.0, 5.0, 0.0}, Eigen::Vector3d::UnitX()};
  EXPECT_FALSE(l.intersectPlane(Eigen::Vector3d::UnitY(), 0.0).has_value());
}

TEST(Line, PluckerMomentIsPointCrossDirection) {
  const Line l{{0.0, 0.0, -10.0}, Eigen::Vector3d::UnitX()};
  const PluckerLine p = l.plucker();
  EXPECT_THAT(p.moment_mm, IsNear(Eigen::Vector3d(0.0, -10.0, 0.0), 1e-12));
  EXPECT_EQ(p.asVector().size(), 6);
}

TEST(Line, DistanceAndClosestPoint) {
  const Line l{{0.0, 0.0, 0.0}, Eigen::Vector3d::UnitZ()};
  EXPECT_THAT(l.closestPointTo({3.0, 4.0, 7.0}), IsNear(Eigen::Vector3d(0.0, 0.0, 7.0), 1e-12));
  EXPECT_NEAR(l.distanceTo({3.0, 4.0, 7.0}), 5.0, 1e-12);
}

}  // namespace
}  // namespace turmell::geometry
