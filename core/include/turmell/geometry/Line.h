#pragma once

#include <Eigen/Core>
#include <optional>

namespace turmell::geometry {

// Plücker coordinates (ω : m) of a directed line, m = p × ω for any point p on it (eqs. 60–61).
// In mm for the moment, unitless for the unit direction.
struct PluckerLine {
  Eigen::Vector3d direction;  // unit
  Eigen::Vector3d moment_mm;

  Eigen::Matrix<double, 6, 1> asVector() const;
};

// A directed line in 3D, frame given by the caller: a point on it (mm) and a unit direction.
struct Line {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();

  // Builds a line through two distinct points, directed from `from` to `to`. Precondition: the
  // points differ.
  static Line throughPoints(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

  PluckerLine plucker() const;

  // Point of the line closest to `p`.
  Eigen::Vector3d closestPointTo(const Eigen::Vector3d& p) const;

  // Shortest distance from `p` to the line, mm.
  double distanceTo(const Eigen::Vector3d& p) const;

  // Intersection with the plane {x : n·x = offset} (eqs. 56–59). No value when the line is
  // parallel to the plane (|direction·n| below `parallelTolerance`).
  std::optional<Eigen::Vector3d> intersectPlane(const Eigen::Vector3d& normal, double offset,
                                                double parallelTolerance = 1e-9) const;
};

}  // namespace turmell::geometry
