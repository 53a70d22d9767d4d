#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "turmell/geometry/Units.h"

namespace turmell::geometry {

// An orthographic view of the base frame with z up: the viewer looks from azimuth_deg (from the
// +x axis towards −y) and elevation_deg above the xy plane (|elevation| < 90°, so the view is
// never along z). `right` and `up` span the picture plane; `toViewer` points out of it, for depth
// order and lighting. The report's device snapshot and the manifold view both draw through it.
struct OrthographicView {
  Eigen::Vector3d toViewer, right, up;

  static OrthographicView at(double azimuth_deg, double elevation_deg) {
    const double az = degToRad(azimuth_deg), el = degToRad(elevation_deg);
    OrthographicView v;
    v.toViewer =
        Eigen::Vector3d(std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), std::sin(el));
    v.right = Eigen::Vector3d::UnitZ().cross(v.toViewer).normalized();
    v.up = v.toViewer.cross(v.right).normalized();
    return v;
  }

  // Picture-plane coordinates (right, up) of a base-frame point, mm.
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {p.dot(right), p.dot(up)}; }
};

}  // namespace turmell::geometry
