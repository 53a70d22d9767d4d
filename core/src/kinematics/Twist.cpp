#include "turmell/kinematics/Twist.h"

#include <cassert>
#include <cmath>

namespace turmell::kinematics {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return m;
}

Eigen::Matrix3d rotationAboutAxis(const Eigen::Vector3d& u, double angle_rad) {
  assert(std::abs(u.norm() - 1.0) < 1e-9 && "rotationAboutAxis needs a unit axis");
  const Eigen::Matrix3d W = hat(u);
  return Eigen::Matrix3d::Identity() + W * std::sin(angle_rad) +
         W * W * (1.0 - std::cos(angle_rad));
}

Twist Twist::revolute(const geometry::Line& axis) {
  return Twist{-axis.direction.cross(axis.point_mm), axis.direction};
}

Eigen::Isometry3d Twist::exp(double angle_rad) const {
  const Eigen::Matrix3d R = rotationAboutAxis(omega, angle_rad);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() =
      (Eigen::Matrix3d::Identity() - R) * omega.cross(v_mm) + omega * omega.dot(v_mm) * angle_rad;
  return T;
}

geometry::Line Twist::axis() const { return geometry::Line{omega.cross(v_mm), omega}; }

Eigen::Matrix<double, 6, 1> Twist::asVector() const {
  Eigen::Matrix<double, 6, 1> x;
  x << v_mm, omega;
  return x;
}

Twist transformed(const Eigen::Isometry3d& T, const Twist& xi) {
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d p = T.translation();
  const Eigen::Vector3d omega = R * xi.omega;
  return Twist{R * xi.v_mm + p.cross(omega), omega};
}

}  // namespace turmell::kinematics
