#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "turmell/geometry/Line.h"

// The circle method of paper §2.5.2 done right: a total least-squares plane per trajectory, a
// circle in that plane (Kåsa, eqs. 51–55, or geometric), and the axis as the line through the
// median centre along the median normal, cut with the sagittal plane (eqs. 56–59, 62) and
// packed as Plücker coordinates (eqs. 60–61). Points in any frame, mm.
namespace turmell::analysis {

struct PlaneFit {
  Eigen::Vector3d centroid_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double rms_mm = 0.0;                                // RMS distance of the points to the plane
};

// Total least-squares plane (smallest right singular vector of the centred points). Replaces the
// paper's eq. 47, which solves for z and cannot represent planes containing the z direction. No
// value for fewer than three points or (nearly) collinear points.
std::optional<PlaneFit> fitPlaneTls(const std::vector<Eigen::Vector3d>& points_mm);

struct Circle2 {
  Eigen::Vector2d centre_mm = Eigen::Vector2d::Zero();
  double radius_mm = 0.0;
  double rms_mm = 0.0;  // RMS of |p − c| − r
};

// Kåsa's algebraic fit: least squares of c0·x + c1·y + c2 = x² + y² (eqs. 51–55). It minimises
// an algebraic, not a geometric, distance and is biased towards small radii on short, noisy
// arcs. No value for fewer than three points or collinear points.
std::optional<Circle2> fitCircleKasa(const std::vector<Eigen::Vector2d>& points_mm);

// Orthogonal-distance (geometric) fit minimising Σ(|p − c| − r)² by Levenberg–Marquardt
// (ceres::TinySolver, automatic derivatives) from `start`. No value when it fails to converge to a
// finite circle.
std::optional<Circle2> fitCircleGeometric(const std::vector<Eigen::Vector2d>& points_mm,
                                          const Circle2& start, int maxIterations = 100);

enum class CircleMethod { Kasa, Geometric };

struct Circle3 {
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit normal of the circle's plane
  double radius_mm = 0.0;
  double rms_mm = 0.0;  // RMS 3D distance of the points to the circle
};

// Plane, then circle in plane coordinates (an orthonormal basis of the plane, which is what the
// Rodrigues rotation of eq. 50 amounts to when its axis is normalised), then the centre back to
// 3D. Geometric starts from Kåsa.
std::optional<Circle3> fitCircle3d(const std::vector<Eigen::Vector3d>& points_mm,
                                   CircleMethod method);

// The axis from several circles (trajectories A, B, C, PM): component-wise median of the
// centres and of the normals (normals first turned into the hemisphere of `reference`), the
// median normal normalised, the sagittal point (y = 0) and Plücker coordinates.
struct MedianAxis {
  Eigen::Vector3d medianCentre_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d medianNormal = Eigen::Vector3d::UnitY();  // unit
  geometry::Line axis;  // point: intersection with y = 0 (eq. 62), direction: median normal
  geometry::PluckerLine plucker;
  bool sagittalPointValid = true;  // false: the axis is parallel to y = 0 (point is then the
                                   // median centre)
};

// Precondition: centres and normals non-empty, of equal size.
MedianAxis medianAxis(const std::vector<Eigen::Vector3d>& centres_mm,
                      const std::vector<Eigen::Vector3d>& normals,
                      const Eigen::Vector3d& reference);

// Component-wise median (mean of the middle two for an even count). Precondition: non-empty.
Eigen::Vector3d componentwiseMedian(const std::vector<Eigen::Vector3d>& values);

// Per trajectory A, B, C, PM of one trial, the fitted circle (empty where the fit failed), and
// the median axis of those that succeeded. No axis when fewer than two circles were found.
struct CircleAxisEstimate {
  std::array<std::optional<Circle3>, 4> circles;  // A, B, C, PM
  std::optional<MedianAxis> axis;
};

CircleAxisEstimate estimateAxisFromCircles(const std::array<std::vector<Eigen::Vector3d>, 4>& paths,
                                           CircleMethod method, const Eigen::Vector3d& reference);

}  // namespace turmell::analysis
