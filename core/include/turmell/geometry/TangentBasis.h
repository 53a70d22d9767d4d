#pragma once

#include <Eigen/Core>
#include <cmath>
#include <utility>

namespace turmell::geometry {

// An orthonormal pair (t1, t2) perpendicular to the unit vector w, with t1 × t2 = w: the tangent
// plane of a direction, or the plane of a normal. t1 is the x axis (the y axis when w is within
// about 26° of x) with its w component removed, so the same w always gives the same basis.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> tangentBasis(const Eigen::Vector3d& w) {
  const Eigen::Vector3d seed =
      std::abs(w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = (seed - w * w.dot(seed)).normalized();
  return {t1, w.cross(t1)};
}

}  // namespace turmell::geometry
