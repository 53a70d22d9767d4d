#include "turmell/geometry/Line.h"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>

namespace turmell::geometry {

Eigen::Matrix<double, 6, 1> PluckerLine::asVector() const {
  Eigen::Matrix<double, 6, 1> v;
  v << direction, moment_mm;
  return v;
}

Line Line::throughPoints(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  assert(d.norm() > 0.0 && "Line::throughPoints needs two distinct points");
  return Line{from, d.normalized()};
}

PluckerLine Line::plucker() const { return PluckerLine{direction, point_mm.cross(direction)}; }

Eigen::Vector3d Line::closestPointTo(const Eigen::Vector3d& p) const {
  return point_mm + direction * direction.dot(p - point_mm);
}

double Line::distanceTo(const Eigen::Vector3d& p) const { return (p - closestPointTo(p)).norm(); }

std::optional<Eigen::Vector3d> Line::intersectPlane(const Eigen::Vector3d& normal, double offset,
                                                    double parallelTolerance) const {
  const double denom = direction.dot(normal);
  if (std::abs(denom) < parallelTolerance * normal.norm()) return std::nullopt;
  const double d = (offset - normal.dot(point_mm)) / denom;  // eq. 58
  return point_mm + direction * d;                           // eq. 59
}

}  // namespace turmell::geometry
