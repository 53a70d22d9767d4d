#include "turmell/analysis/CircleFit.h"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "analysis/TinySolverOptions.h"
#include "turmell/geometry/TangentBasis.h"

namespace turmell::analysis {
namespace {

double circleRms(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& c, double r) {
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) sum += std::pow((p - c).norm() - r, 2);
  return std::sqrt(sum / static_cast<double>(points.size()));
}

// Each point's distance from the circle (centre x, y and radius, mm), the residual of the
// geometric fit. A point on the centre has no radial direction; its residual is −r there.
struct RadialDistances {
  const std::vector<Eigen::Vector2d>& points;

  int NumResiduals() const { return static_cast<int>(points.size()); }

  template <typename T>
  bool operator()(const T* circle, T* residual) const {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const T dx = T(points[i].x()) - circle[0];
      const T dy = T(points[i].y()) - circle[1];
      const T squared = dx * dx + dy * dy;
      residual[i] = (squared > T(1e-24) ? sqrt(squared) : T(0)) - circle[2];
    }
    return true;
  }
};

using RadialDistancesFunction =
    ceres::TinySolverAutoDiffFunction<RadialDistances, Eigen::Dynamic, 3>;

}  // namespace

std::optional<PlaneFit> fitPlaneTls(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return std::nullopt;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::MatrixXd X(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    X.row(static_cast<Eigen::Index>(i)) = (points[i] - centroid).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinV);
  const Eigen::Vector3d s = svd.singularValues();
  // Collinear points leave two small singular values: the plane is not defined.
  if (s(0) <= 0.0 || s(1) < 1e-9 * s(0)) return std::nullopt;
  PlaneFit fit;
  fit.centroid_mm = centroid;
  fit.normal = svd.matrixV().col(2).normalized();
  fit.rms_mm = s(2) / std::sqrt(static_cast<double>(points.size()));
  return fit;
}

std::optional<Circle2> fitCircleKasa(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return std::nullopt;
  // Centre the data first: the normal equations of eq. 52 are badly conditioned far from the
  // origin. The fit is translation-equivariant, so this changes nothing but rounding.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d p = points[static_cast<std::size_t>(i)] - mean;
    A.row(i) << p.x(), p.y(), 1.0;  // eq. 52
    b(i) = p.squaredNorm();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < 3) return std::nullopt;
  const Eigen::Vector3d c = qr.solve(b);  // eq. 54
  Circle2 circle;
  circle.centre_mm = Eigen::Vector2d(c(0) / 2.0, c(1) / 2.0);  // eq. 55
  const double r2 = c(2) + circle.centre_mm.squaredNorm();
  if (!(r2 > 0.0) || !std::isfinite(r2)) return std::nullopt;
  circle.radius_mm = std::sqrt(r2);
  circle.centre_mm += mean;
  circle.rms_mm = circleRms(points, circle.centre_mm, circle.radius_mm);
  return circle;
}

std::optional<Circle2> fitCircleGeometric(const std::vector<Eigen::Vector2d>& points,
                                          const Circle2& start, int maxIterations) {
  if (points.size() < 3) return std::nullopt;
  const RadialDistances distances{points};
  const RadialDistancesFunction function(distances);
  ceres::TinySolver<RadialDistancesFunction> solver;
  detail::iterateToRounding(solver, maxIterations);
  Eigen::Vector3d x(start.centre_mm.x(), start.centre_mm.y(), start.radius_mm);
  const auto& summary = solver.Solve(function, &x);
  if (!std::isfinite(summary.final_cost) || !x.allFinite() || !(x(2) > 0.0)) return std::nullopt;
  Circle2 circle;
  circle.centre_mm = x.head<2>();
  circle.radius_mm = x(2);
  circle.rms_mm = circleRms(points, circle.centre_mm, circle.radius_mm);
  return circle;
}

std::optional<Circle3> fitCircle3d(const std::vector<Eigen::Vector3d>& points,
                                   CircleMethod method) {
  const std::optional<PlaneFit> plane = fitPlaneTls(points);
  if (!plane) return std::nullopt;
  const auto [u, v] = geometry::tangentBasis(plane->normal);  // u × v = n
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - plane->centroid_mm;
    flat.emplace_back(d.dot(u), d.dot(v));
  }
  std::optional<Circle2> circle = fitCircleKasa(flat);
  if (circle && method == CircleMethod::Geometric) circle = fitCircleGeometric(flat, *circle);
  if (!circle) return std::nullopt;
  Circle3 out;
  out.normal = plane->normal;
  out.centre_mm = plane->centroid_mm + u * circle->centre_mm.x() + v * circle->centre_mm.y();
  out.radius_mm = circle->radius_mm;
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - out.centre_mm;
    const double axial = d.dot(out.normal);
    const double radial = (d - axial * out.normal).norm();
    sum += axial * axial + std::pow(radial - out.radius_mm, 2);
  }
  out.rms_mm = std::sqrt(sum / static_cast<double>(points.size()));
  return out;
}

Eigen::Vector3d componentwiseMedian(const std::vector<Eigen::Vector3d>& values) {
  Eigen::Vector3d m;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c;
    c.reserve(values.size());
    for (const Eigen::Vector3d& v : values) c.push_back(v[k]);
    std::sort(c.begin(), c.end());
    const std::size_t n = c.size();
    m[k] = n % 2 == 1 ? c[n / 2] : 0.5 * (c[n / 2 - 1] + c[n / 2]);
  }
  return m;
}

MedianAxis medianAxis(const std::vector<Eigen::Vector3d>& centres,
                      const std::vector<Eigen::Vector3d>& normals,
                      const Eigen::Vector3d& reference) {
  assert(!centres.empty() && centres.size() == normals.size());
  std::vector<Eigen::Vector3d> oriented;
  oriented.reserve(normals.size());
  for (const Eigen::Vector3d& n : normals) oriented.push_back(n.dot(reference) < 0.0 ? -n : n);
  MedianAxis out;
  out.medianCentre_mm = componentwiseMedian(centres);
  out.medianNormal = componentwiseMedian(oriented).normalized();
  const geometry::Line line{out.medianCentre_mm, out.medianNormal};
  if (auto p = line.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-6)) {  // eqs. 56–59, 62
    out.axis = geometry::Line{*p, out.medianNormal};
  } else {
    out.axis = line;
    out.sagittalPointValid = false;
  }
  out.plucker = out.axis.plucker();  // eqs. 60–61
  return out;
}

CircleAxisEstimate estimateAxisFromCircles(const std::array<std::vector<Eigen::Vector3d>, 4>& paths,
                                           CircleMethod method, const Eigen::Vector3d& reference) {
  CircleAxisEstimate out;
  std::vector<Eigen::Vector3d> centres, normals;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    out.circles[i] = fitCircle3d(paths[i], method);
    if (!out.circles[i]) continue;
    centres.push_back(out.circles[i]->centre_mm);
    normals.push_back(out.circles[i]->normal);
  }
  if (centres.size() >= 2) out.axis = medianAxis(centres, normals, reference);
  return out;
}

}  // namespace turmell::analysis
