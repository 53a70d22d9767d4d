#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "turmell/analysis/TwoAxisModel.h"

// The ankle's movements as a manifold (paper §2.5.3, §3.5): the surface traced by the platform
// centre PM over the chart (θ1, θ2), its induced metric, geodesics between chart points, and
// the region of the chart the trials visited. Chart coordinates in degrees, points in the base
// frame in mm; the metric is in mm² per degree², so lengths come out in mm.
namespace turmell::analysis {

struct ChartRange {
  double theta1Min_deg = -30.0;
  double theta1Max_deg = 30.0;
  double theta2Min_deg = -30.0;
  double theta2Max_deg = 30.0;
};

// PM(θ1, θ2) on a regular grid, n1 × n2 nodes including the ends; points[i1 * n2 + i2].
struct CentreSurface {
  std::vector<double> theta1_deg;
  std::vector<double> theta2_deg;
  std::vector<Eigen::Vector3d> points_mm;

  const Eigen::Vector3d& at(int i1, int i2) const {
    return points_mm[static_cast<std::size_t>(i1) * theta2_deg.size() +
                     static_cast<std::size_t>(i2)];
  }
};

// Preconditions: n1, n2 ≥ 2, min < max.
CentreSurface sampleCentreSurface(const TwoAxisModel& model, const ChartRange& range, int n1,
                                  int n2);

// First fundamental form g = JᵀJ of PM at (θ1, θ2), J = ∂PM/∂θ, mm²/deg²: [[E, F], [F, G]].
Eigen::Matrix2d metricAt(const TwoAxisModel& model, double theta1_deg, double theta2_deg);

struct Geodesic {
  std::vector<Eigen::Vector2d> chart_deg;  // nodes from `from` to `to`, evenly spaced in arc
  std::vector<Eigen::Vector3d> points_mm;  // PM at the nodes
  double length_mm = 0.0;                  // arclength on the surface
  bool converged = false;
};

// The shortest path on the centre surface between two chart points: the discrete path of
// `segments` chords whose energy Σ|PM(x_{k+1}) − PM(x_k)|² is minimal (its stationary points
// are geodesics traversed at constant speed), by ceres::TinySolver (Levenberg–Marquardt) from
// the straight chart line.
// No value when the solve fails. Precondition: segments ≥ 2.
std::optional<Geodesic> geodesic(const TwoAxisModel& model, const Eigen::Vector2d& from_deg,
                                 const Eigen::Vector2d& to_deg, int segments = 64);

// Length of a chart path on the surface, as the sum of chords between its nodes, mm.
double chartPathLength(const TwoAxisModel& model, const std::vector<Eigen::Vector2d>& path_deg);

// The default radius of romOutline, degrees: about the spread of θ within a trial (the other
// joint's wobble and the noise of the inverse kinematics), and above the step between 200 Hz
// samples of a normal movement (< 0.5°).
inline constexpr double kRomOutlineRadius_deg = 2.0;

// The outline of the chart region the samples visited: the boundary of the set of chart points
// within `radius_deg` of a sample (a tube around each trajectory), traced on a grid of spacing
// radius/5 by marching squares, with the holes filled (a closed trajectory visits what it
// encloses). Unlike the convex hull it does not fill the unvisited quadrants between the
// flexion and inversion trials. When the samples form separate islands (consecutive samples
// more than 2·radius apart), the largest island's outline. A closed polygon, counter-clockwise,
// without repeating the first point; empty for no (finite) samples. Degrees; radius > 0.
std::vector<Eigen::Vector2d> romOutline(const std::vector<Eigen::Vector2d>& angles_deg,
                                        double radius_deg = kRomOutlineRadius_deg);

}  // namespace turmell::analysis
