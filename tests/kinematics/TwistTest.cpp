#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "EigenMatchers.h"
#include "FiniteDifference.h"
#include "turmell/kinematics/Twist.h"

namespace turmell::kinematics {
namespace {

using test::IsNear;
using test::IsRotation;

geometry::Line randomLine(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-300.0, 300.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d d(n(rng), n(rng), n(rng));
  return geometry::Line{Eigen::Vector3d(u(rng), u(rng), u(rng)), d.normalized()};
}

TEST(Twist, HatIsTheCrossProduct) {
  const Eigen::Vector3d w(0.3, -1.2, 2.5);
  const Eigen::Vector3d x(-4.0, 0.5, 1.5);
  EXPECT_THAT(hat(w) * x, IsNear(w.cross(x), 1e-12));
  EXPECT_THAT(Eigen::Matrix3d(hat(w) + hat(w).transpose()), IsNear(Eigen::Matrix3d::Zero(), 0.0));
}

TEST(Twist, RotationAboutAxisMatchesEigenAngleAxis) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const double angle = 3.0 * n(rng);
    EXPECT_THAT(rotationAboutAxis(u, angle),
                IsNear(Eigen::AngleAxisd(angle, u).toRotationMatrix(), 1e-12));
  }
}

TEST(Twist, ExpIsARigidMotionAtRandomStates) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  for (int i = 0; i < 200; ++i) {
    const Twist xi = Twist::revolute(randomLine(rng));
    const Eigen::Isometry3d T = xi.exp(angle(rng));
    EXPECT_THAT(T.linear(), IsRotation(1e-12));
    // Distances between any two points are preserved.
    const Eigen::Vector3d p(10.0, -20.0, 30.0), q(-5.0, 40.0, 2.0);
    EXPECT_NEAR((T * p - T * q).norm(), (p - q).norm(), 1e-9);
  }
}

TEST(Twist, ExpOfZeroAngleIsIdentity) {
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Twist xi = Twist::revolute(randomLine(rng));
    EXPECT_THAT(xi.exp(0.0).matrix(), IsNear(Eigen::Matrix4d::Identity(), 0.0));
  }
}

TEST(Twist, PointsOnTheAxisDoNotMove) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> s(-500.0, 500.0);
  for (int i = 0; i < 100; ++i) {
    const geometry::Line line = randomLine(rng);
    const Twist xi = Twist::revolute(line);
    const Eigen::Vector3d onAxis = line.point_mm + s(rng) * line.direction;
    EXPECT_THAT(xi.exp(0.7) * onAxis, IsNear(onAxis, 1e-9));
  }
}

TEST(Twist, ExpAddsAnglesAboutTheSameAxis) {
  std::mt19937 rng(9);
  const Twist xi = Twist::revolute(randomLine(rng));
  EXPECT_THAT((xi.exp(0.3) * xi.exp(0.45)).matrix(), IsNear(xi.exp(0.75).matrix(), 1e-9));
  EXPECT_THAT((xi.exp(0.3) * xi.exp(-0.3)).matrix(), IsNear(Eigen::Matrix4d::Identity(), 1e-9));
}

TEST(Twist, ExpDerivativeAtZeroIsTheTwist) {
  // d/dθ e^{ξθ} p at θ = 0 equals ω × p + v (the spatial velocity of p), checked against a
  // central finite difference near zero.
  std::mt19937 rng(13);
  const Twist xi = Twist::revolute(randomLine(rng));
  const Eigen::Vector3d p(12.0, -7.0, 30.0);
  const Eigen::Vector3d fd = test::centralDifferenceJacobianAtZero(
      [&](const Eigen::VectorXd& theta) { return Eigen::VectorXd(xi.exp(theta[0]) * p); }, 1, 1e-6);
  EXPECT_THAT(fd, IsNear(Eigen::Vector3d(xi.omega.cross(p) + xi.v_mm), 1e-6));
}

TEST(Twist, AxisRecoversTheRevoluteLine) {
  std::mt19937 rng(17);
  for (int i = 0; i < 50; ++i) {
    const geometry::Line line = randomLine(rng);
    const geometry::Line back = Twist::revolute(line).axis();
    EXPECT_THAT(back.direction, IsNear(line.direction, 1e-12));
    EXPECT_NEAR(back.distanceTo(line.point_mm), 0.0, 1e-9);
  }
}

TEST(Twist, TransformedTwistRotatesAboutTheMovedAxis) {
  std::mt19937 rng(19);
  const geometry::Line line = randomLine(rng);
  const Twist xi = Twist::revolute(line);
  const Eigen::Isometry3d T = Twist::revolute(randomLine(rng)).exp(0.8);
  const Twist moved = transformed(T, xi);
  // Ad_T: e^{(Ad_T ξ)θ} = T e^{ξθ} T⁻¹.
  EXPECT_THAT(moved.exp(0.5).matrix(), IsNear((T * xi.exp(0.5) * T.inverse()).matrix(), 1e-9));
  EXPECT_NEAR(moved.axis().distanceTo(T * line.point_mm), 0.0, 1e-9);
}

}  // namespace
}  // namespace turmell::kinematics
