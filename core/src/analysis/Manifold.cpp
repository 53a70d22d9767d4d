#include "turmell/analysis/Manifold.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "turmell/geometry/Units.h"

namespace turmell::analysis {

using geometry::degToRad;

CentreSurface sampleCentreSurface(const TwoAxisModel& model, const ChartRange& r, int n1, int n2) {
  assert(n1 >= 2 && n2 >= 2);
  CentreSurface s;
  for (int i = 0; i < n1; ++i)
    s.theta1_deg.push_back(r.theta1Min_deg + (r.theta1Max_deg - r.theta1Min_deg) * i / (n1 - 1));
  for (int j = 0; j < n2; ++j)
    s.theta2_deg.push_back(r.theta2Min_deg + (r.theta2Max_deg - r.theta2Min_deg) * j / (n2 - 1));
  s.points_mm.reserve(static_cast<std::size_t>(n1) * static_cast<std::size_t>(n2));
  for (double t1 : s.theta1_deg)
    for (double t2 : s.theta2_deg) s.points_mm.push_back(model.platformAt(t1, t2).PM);
  return s;
}

Eigen::Matrix2d metricAt(const TwoAxisModel& model, double theta1_deg, double theta2_deg) {
  const Eigen::Matrix<double, 3, 2> J =
      model.centreJacobian(theta1_deg, theta2_deg) * degToRad(1.0);  // mm per degree
  return J.transpose() * J;
}

double chartPathLength(const TwoAxisModel& model, const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k)
    length += (model.platformAt(path[k].x(), path[k].y()).PM -
               model.platformAt(path[k - 1].x(), path[k - 1].y()).PM)
                  .norm();
  return length;
}

std::optional<Geodesic> geodesic(const TwoAxisModel& model, const Eigen::Vector2d& from,
                                 const Eigen::Vector2d& to, int segments) {
  assert(segments >= 2);
  const int n = segments - 1;  // interior nodes, the unknowns
  std::vector<Eigen::Vector2d> x(static_cast<std::size_t>(segments) + 1);
  for (int k = 0; k <= segments; ++k)
    x[static_cast<std::size_t>(k)] = from + (to - from) * (static_cast<double>(k) / segments);

  auto evaluate = [&](const std::vector<Eigen::Vector2d>& nodes, std::vector<Eigen::Vector3d>& p,
                      std::vector<Eigen::Matrix<double, 3, 2>>* J) {
    p.resize(nodes.size());
    if (J) J->resize(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      p[k] = model.platformAt(nodes[k].x(), nodes[k].y()).PM;
      if (J) (*J)[k] = model.centreJacobian(nodes[k].x(), nodes[k].y()) * degToRad(1.0);
    }
    double energy = 0.0;
    for (std::size_t k = 1; k < nodes.size(); ++k) energy += (p[k] - p[k - 1]).squaredNorm();
    return energy;
  };

  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Matrix<double, 3, 2>> J;
  double energy = evaluate(x, p, &J);
  double lambda = 1e-4;
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    // Residual k = p[k+1] − p[k]; unknowns are nodes 1..n (2 each).
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n);
    for (int k = 0; k < segments; ++k) {
      const Eigen::Vector3d r = p[static_cast<std::size_t>(k) + 1] - p[static_cast<std::size_t>(k)];
      const int a = k - 1;  // unknown index of node k (node 0 is fixed)
      const int b = k;      // unknown index of node k+1 (node `segments` is fixed)
      const Eigen::Matrix<double, 3, 2> Ja = -J[static_cast<std::size_t>(k)];
      const Eigen::Matrix<double, 3, 2> Jb = J[static_cast<std::size_t>(k) + 1];
      if (a >= 0) {
        H.block<2, 2>(2 * a, 2 * a) += Ja.transpose() * Ja;
        g.segment<2>(2 * a) += Ja.transpose() * r;
      }
      if (b < n) {
        H.block<2, 2>(2 * b, 2 * b) += Jb.transpose() * Jb;
        g.segment<2>(2 * b) += Jb.transpose() * r;
      }
      if (a >= 0 && b < n) {
        H.block<2, 2>(2 * a, 2 * b) += Ja.transpose() * Jb;
        H.block<2, 2>(2 * b, 2 * a) += Jb.transpose() * Ja;
      }
    }
    bool accepted = false;
    for (int tries = 0; tries < 15 && !accepted; ++tries) {
      Eigen::MatrixXd Hd = H;
      Hd.diagonal() *= 1.0 + lambda;
      const Eigen::VectorXd step = -Hd.ldlt().solve(g);
      if (!step.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      std::vector<Eigen::Vector2d> xc = x;
      for (int i = 0; i < n; ++i) xc[static_cast<std::size_t>(i) + 1] += step.segment<2>(2 * i);
      std::vector<Eigen::Vector3d> pc;
      std::vector<Eigen::Matrix<double, 3, 2>> Jc;
      const double ec = evaluate(xc, pc, &Jc);
      if (std::isfinite(ec) && ec <= energy) {
        converged = step.lpNorm<Eigen::Infinity>() < 1e-10 || energy - ec <= 1e-15 * energy;
        x = std::move(xc);
        p = std::move(pc);
        J = std::move(Jc);
        energy = ec;
        lambda = std::max(lambda / 10.0, 1e-12);
        accepted = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted) converged = true;  // no descent left at working precision
  }
  if (!std::isfinite(energy)) return std::nullopt;
  Geodesic out;
  out.chart_deg = x;
  out.points_mm = p;
  for (std::size_t k = 1; k < p.size(); ++k) out.length_mm += (p[k] - p[k - 1]).norm();
  out.converged = converged;
  return out;
}

std::vector<Eigen::Vector2d> romOutline(const std::vector<Eigen::Vector2d>& angles) {
  std::vector<Eigen::Vector2d> pts = angles;
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  // Andrew's monotone chain.
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0.0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace turmell::analysis
