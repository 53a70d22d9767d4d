#include "turmell/analysis/Manifold.h"

#include <ceres/tiny_solver.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <optional>

#include "analysis/TinySolverOptions.h"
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

namespace {

// A chain of nodes on the manifold from `from` to `to` (chart, degrees): residual k is the chord
// p(node k+1) − p(node k) between the platform centres (mm); the unknowns are the interior nodes,
// two angles each. Σ‖chord‖² is least for evenly spaced nodes along a shortest path: the
// discrete geodesic. The Jacobian is the model's centre Jacobian, in closed form.
struct ChainChords {
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = Eigen::Dynamic };

  const TwoAxisModel& model;
  Eigen::Vector2d from, to;
  int segments = 2;

  int NumResiduals() const { return 3 * segments; }
  int NumParameters() const { return 2 * (segments - 1); }

  Eigen::Vector2d node(const double* interior, int k) const {
    if (k == 0) return from;
    if (k == segments) return to;
    return Eigen::Vector2d(interior[2 * (k - 1)], interior[2 * (k - 1) + 1]);
  }

  bool operator()(const double* interior, double* residuals, double* jacobian) const {
    const int rows = NumResiduals();
    Eigen::Map<Eigen::VectorXd> r(residuals, rows);
    std::optional<Eigen::Map<Eigen::MatrixXd>> J;
    if (jacobian) {
      J.emplace(jacobian, rows, NumParameters());
      J->setZero();
    }
    Eigen::Vector2d a = node(interior, 0);
    Eigen::Vector3d pa = model.platformAt(a.x(), a.y()).PM;
    Eigen::Matrix<double, 3, 2> Ja = model.centreJacobian(a.x(), a.y()) * degToRad(1.0);
    for (int k = 0; k < segments; ++k) {
      const Eigen::Vector2d b = node(interior, k + 1);
      const Eigen::Vector3d pb = model.platformAt(b.x(), b.y()).PM;
      const Eigen::Matrix<double, 3, 2> Jb = model.centreJacobian(b.x(), b.y()) * degToRad(1.0);
      r.segment<3>(3 * k) = pb - pa;
      if (J) {
        if (k > 0) J->block<3, 2>(3 * k, 2 * (k - 1)) = -Ja;      // node k (node 0 fixed)
        if (k + 1 < segments) J->block<3, 2>(3 * k, 2 * k) = Jb;  // node k+1 (the last fixed)
      }
      pa = pb;
      Ja = Jb;
    }
    return r.allFinite();
  }
};

}  // namespace

std::optional<Geodesic> geodesic(const TwoAxisModel& model, const Eigen::Vector2d& from,
                                 const Eigen::Vector2d& to, int segments) {
  assert(segments >= 2);
  const ChainChords chords{model, from, to, segments};
  // Start: evenly spaced on the chart's straight line.
  Eigen::VectorXd x(chords.NumParameters());
  for (int k = 1; k < segments; ++k)
    x.segment<2>(2 * (k - 1)) = from + (to - from) * (static_cast<double>(k) / segments);
  ceres::TinySolver<ChainChords> solver;
  detail::iterateToRounding(solver, 200);
  const auto& summary = solver.Solve(chords, &x);
  if (!std::isfinite(summary.final_cost) || !x.allFinite()) return std::nullopt;
  Geodesic out;
  out.chart_deg.resize(static_cast<std::size_t>(segments) + 1);
  out.points_mm.resize(out.chart_deg.size());
  for (int k = 0; k <= segments; ++k) {
    const Eigen::Vector2d n = chords.node(x.data(), k);
    out.chart_deg[static_cast<std::size_t>(k)] = n;
    out.points_mm[static_cast<std::size_t>(k)] = model.platformAt(n.x(), n.y()).PM;
  }
  for (std::size_t k = 1; k < out.points_mm.size(); ++k)
    out.length_mm += (out.points_mm[k] - out.points_mm[k - 1]).norm();
  out.converged = summary.status != ceres::TinySolver<ChainChords>::HIT_MAX_ITERATIONS;
  return out;
}

namespace {

// The signed area of a closed polygon (counter-clockwise positive).
double signedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % polygon.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

// A node grid over the chart: node (i, j) at (x0 + i h, y0 + j h), index j * nx + i.
struct ChartGrid {
  double x0 = 0.0, y0 = 0.0, h = 1.0;
  int nx = 0, ny = 0;

  int index(int i, int j) const { return j * nx + i; }
  Eigen::Vector2d node(int i, int j) const { return {x0 + i * h, y0 + j * h}; }
};

}  // namespace

std::vector<Eigen::Vector2d> romOutline(const std::vector<Eigen::Vector2d>& angles,
                                        double radius_deg) {
  assert(radius_deg > 0.0);
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(angles.size());
  for (const Eigen::Vector2d& p : angles)
    if (p.allFinite()) pts.push_back(p);
  if (pts.empty()) return {};

  // The grid: fine against the radius, with a margin so that its border lies outside the
  // region; coarser only when the chart is huge against the radius.
  Eigen::Vector2d lo = pts.front(), hi = pts.front();
  for (const Eigen::Vector2d& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  ChartGrid g;
  g.h = radius_deg / 5.0;
  constexpr double kMaxNodes = 4.0e6;
  const Eigen::Vector2d span = hi - lo + Eigen::Vector2d::Constant(2.0 * radius_deg);
  g.h = std::max(g.h, std::sqrt(span.x() * span.y() / kMaxNodes));
  const double margin = radius_deg + 2.0 * g.h;
  g.x0 = lo.x() - margin;
  g.y0 = lo.y() - margin;
  g.nx = static_cast<int>(std::ceil((hi.x() - lo.x() + 2.0 * margin) / g.h)) + 1;
  g.ny = static_cast<int>(std::ceil((hi.y() - lo.y() + 2.0 * margin) / g.h)) + 1;
  const std::size_t nodes = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);

  // Signed distance to the dilated point set, f = min |x − p| − r, exact wherever an edge of the
  // grid crosses f = 0 (every node within r + 1.5 h of a sample is visited); r elsewhere.
  std::vector<double> f(nodes, radius_deg);
  const double reach = radius_deg + 1.5 * g.h;
  for (const Eigen::Vector2d& p : pts) {
    const int i0 = std::max(0, static_cast<int>(std::floor((p.x() - reach - g.x0) / g.h)));
    const int i1 = std::min(g.nx - 1, static_cast<int>(std::ceil((p.x() + reach - g.x0) / g.h)));
    const int j0 = std::max(0, static_cast<int>(std::floor((p.y() - reach - g.y0) / g.h)));
    const int j1 = std::min(g.ny - 1, static_cast<int>(std::ceil((p.y() + reach - g.y0) / g.h)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        double& v = f[static_cast<std::size_t>(g.index(i, j))];
        v = std::min(v, (g.node(i, j) - p).norm() - radius_deg);
      }
    }
  }

  // Keep the largest 4-connected inside component, with its holes filled: a closed trajectory
  // (a circumduction) visits the region it encloses.
  std::vector<int> label(nodes, -1);
  std::vector<int> stack;
  int best = -1;
  std::size_t bestSize = 0;
  for (std::size_t start = 0; start < nodes; ++start) {
    if (f[start] >= 0.0 || label[start] >= 0) continue;
    const int id = static_cast<int>(start);
    std::size_t size = 0;
    stack.assign(1, id);
    label[start] = id;
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      ++size;
      const int i = n % g.nx, j = n / g.nx;
      for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
        const auto m = static_cast<std::size_t>(g.index(a, b));
        if (f[m] >= 0.0 || label[m] >= 0) continue;
        label[m] = id;
        stack.push_back(static_cast<int>(m));
      }
    }
    if (size > bestSize) {
      bestSize = size;
      best = id;
    }
  }
  // Outside: reachable from the border (always outside) without crossing the component.
  std::vector<char> outside(nodes, 0);
  stack.clear();
  for (int i = 0; i < g.nx; ++i) {
    for (int j : {0, g.ny - 1}) {
      outside[static_cast<std::size_t>(g.index(i, j))] = 1;
      stack.push_back(g.index(i, j));
    }
  }
  for (int j = 0; j < g.ny; ++j) {
    for (int i : {0, g.nx - 1}) {
      outside[static_cast<std::size_t>(g.index(i, j))] = 1;
      stack.push_back(g.index(i, j));
    }
  }
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    const int i = n % g.nx, j = n / g.nx;
    for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di, b = j + dj;
      if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
      const auto m = static_cast<std::size_t>(g.index(a, b));
      if (outside[m] || label[m] == best) continue;
      outside[m] = 1;
      stack.push_back(static_cast<int>(m));
    }
  }
  // The field whose zero set is traced: f where the node's side is unchanged, else a value of
  // the new side just off zero (so the contour hugs filled holes and dropped components).
  const double nudge = 1e-3 * g.h;
  std::vector<double> v(nodes);
  for (std::size_t n = 0; n < nodes; ++n) {
    const bool inside = !outside[n];
    v[n] = (f[n] < 0.0) == inside ? f[n] : (inside ? -nudge : nudge);
  }

  // Marching squares, each segment oriented with the inside on its left, so that the outer
  // boundary runs counter-clockwise. Crossings are keyed by grid edge: 2 n for the edge from
  // node n to its right neighbour, 2 n + 1 for the edge to the node above.
  auto crossing = [&](int edge) -> Eigen::Vector2d {
    const int n = edge / 2;
    const int i = n % g.nx, j = n / g.nx;
    const int a = g.index(i, j);
    const int b = edge % 2 == 0 ? g.index(i + 1, j) : g.index(i, j + 1);
    const double va = v[static_cast<std::size_t>(a)], vb = v[static_cast<std::size_t>(b)];
    const double t = std::clamp(va / (va - vb), 0.0, 1.0);
    const Eigen::Vector2d pa = g.node(i, j);
    const Eigen::Vector2d pb = edge % 2 == 0 ? g.node(i + 1, j) : g.node(i, j + 1);
    return pa + t * (pb - pa);
  };
  std::vector<int> next(2 * nodes, -1);
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) {
      // Corners counter-clockwise from the bottom left, and the edge from corner k to k + 1.
      const std::array<int, 4> c{g.index(i, j), g.index(i + 1, j), g.index(i + 1, j + 1),
                                 g.index(i, j + 1)};
      const std::array<int, 4> e{2 * c[0], 2 * c[1] + 1, 2 * c[3], 2 * c[0] + 1};
      std::array<bool, 4> in{};
      for (int k = 0; k < 4; ++k) in[std::size_t(k)] = v[std::size_t(c[std::size_t(k)])] < 0.0;
      std::vector<int> exits, entries;  // edges crossed inside→outside / outside→inside
      for (int k = 0; k < 4; ++k) {
        const bool a = in[std::size_t(k)], b = in[std::size_t((k + 1) % 4)];
        if (a && !b) exits.push_back(k);
        if (!a && b) entries.push_back(k);
      }
      if (exits.size() == 1) {
        next[std::size_t(e[std::size_t(exits[0])])] = e[std::size_t(entries[0])];
      } else if (exits.size() == 2) {
        // A saddle: the mean of the corners decides whether the two inside corners connect.
        double mean = 0.0;
        for (int k = 0; k < 4; ++k) mean += v[std::size_t(c[std::size_t(k)])];
        const bool centreInside = mean < 0.0;
        for (int x : exits) {
          // Connected inside: the contour turns around the outside corner that follows (exit k
          // to entry k + 1); separated: around the inside corner that precedes (to entry k − 1).
          const int to = centreInside ? (x + 1) % 4 : (x + 3) % 4;
          next[std::size_t(e[std::size_t(x)])] = e[std::size_t(to)];
        }
      }
    }
  }

  // Trace the loops; the outline is the one of largest counter-clockwise area.
  std::vector<Eigen::Vector2d> outline;
  double outlineArea = 0.0;
  std::vector<char> seen(next.size(), 0);
  for (std::size_t start = 0; start < next.size(); ++start) {
    if (next[start] < 0 || seen[start]) continue;
    std::vector<Eigen::Vector2d> loop;
    int edge = static_cast<int>(start);
    while (edge >= 0 && !seen[std::size_t(edge)]) {
      seen[std::size_t(edge)] = 1;
      loop.push_back(crossing(edge));
      edge = next[std::size_t(edge)];
    }
    if (edge != static_cast<int>(start) || loop.size() < 3) continue;  // not closed
    const double area = signedArea(loop);
    if (area > outlineArea) {
      outlineArea = area;
      outline = std::move(loop);
    }
  }
  return outline;
}

}  // namespace turmell::analysis
