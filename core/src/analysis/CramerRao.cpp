#include "turmell/analysis/CramerRao.h"

#include <Eigen/Dense>
#include <cmath>
#include <tuple>

#include "turmell/geometry/TangentBasis.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/Twist.h"

namespace turmell::analysis {
namespace {

// Unknowns shared by all samples, as a perturbation of the truth (17 values): direction tangent
// of TC (2), TC point shift in the plane normal to it (2), the same for ST (4), neutral vertices
// (9). Directions move by ω(δ) = normalise(ω + δ1 e1 + δ2 e2), which is the exponential map to
// first order, so δ is an angle in radians.
constexpr int kGlobals = 17;

struct Basis {
  Eigen::Vector3d e1, e2;
  explicit Basis(const Eigen::Vector3d& w) { std::tie(e1, e2) = geometry::tangentBasis(w); }
};

struct Perturbed {
  const TwoAxisModel& truth;
  Basis b1, b2;

  geometry::Line line(const geometry::Line& l, const Basis& b, const double* d) const {
    return geometry::Line{l.point_mm + d[2] * b.e1 + d[3] * b.e2,
                          (l.direction + d[0] * b.e1 + d[1] * b.e2).normalized()};
  }
  TwoAxisModel model(const Eigen::Matrix<double, kGlobals, 1>& g) const {
    TwoAxisModel m = truth;
    m.tc = line(truth.tc, b1, g.data());
    m.st = line(truth.st, b2, g.data() + 4);
    m.neutral.A += g.segment<3>(8);
    m.neutral.B += g.segment<3>(11);
    m.neutral.C += g.segment<3>(14);
    return m;
  }
};

Eigen::Matrix<double, 9, 1> predict(const TwoAxisModel& m, double t1_rad, double t2_rad) {
  const Eigen::Isometry3d g =
      kinematics::Twist::revolute(m.tc).exp(t1_rad) * kinematics::Twist::revolute(m.st).exp(t2_rad);
  Eigen::Matrix<double, 9, 1> v;
  v << g * m.neutral.A, g * m.neutral.B, g * m.neutral.C;
  return v;
}

std::optional<Eigen::Vector2d> sagittal(const geometry::Line& l) {
  auto p = l.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-6);
  if (!p) return std::nullopt;
  return Eigen::Vector2d(p->x(), p->z());
}

}  // namespace

std::optional<CramerRaoBound> cramerRaoBound(const TwoAxisModel& truth,
                                             const std::vector<Trial>& trials,
                                             const std::vector<Eigen::Vector2d>& angles_deg,
                                             double sigma_mm) {
  const Perturbed P{truth, Basis(truth.tc.direction), Basis(truth.st.direction)};
  Eigen::Matrix<double, kGlobals, kGlobals> S = Eigen::Matrix<double, kGlobals, kGlobals>::Zero();
  const double h = 1e-6;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const double t1 = geometry::degToRad(angles_deg[k].x());
    const double t2 = geometry::degToRad(angles_deg[k].y());
    Eigen::Matrix<double, 9, kGlobals> Jg;
    for (int j = 0; j < kGlobals; ++j) {
      Eigen::Matrix<double, kGlobals, 1> g = Eigen::Matrix<double, kGlobals, 1>::Zero();
      g(j) = h;
      const Eigen::Matrix<double, 9, 1> plus = predict(P.model(g), t1, t2);
      g(j) = -h;
      const Eigen::Matrix<double, 9, 1> minus = predict(P.model(g), t1, t2);
      Jg.col(j) = (plus - minus) / (2.0 * h);
    }
    if (trials[k] == Trial::Neutral) {
      S += Jg.transpose() * Jg;
      continue;
    }
    Eigen::Matrix<double, 9, 2> Jt;
    Jt.col(0) = (predict(truth, t1 + h, t2) - predict(truth, t1 - h, t2)) / (2.0 * h);
    Jt.col(1) = (predict(truth, t1, t2 + h) - predict(truth, t1, t2 - h)) / (2.0 * h);
    const Eigen::Matrix2d U = Jt.transpose() * Jt;
    const Eigen::Matrix<double, kGlobals, 2> W = Jg.transpose() * Jt;
    S += Jg.transpose() * Jg - W * U.inverse() * W.transpose();
  }
  const Eigen::LDLT<Eigen::Matrix<double, kGlobals, kGlobals>> ldlt(S);
  if (ldlt.info() != Eigen::Success ||
      !(ldlt.vectorD().minCoeff() > 1e-12 * ldlt.vectorD().maxCoeff()))
    return std::nullopt;
  const Eigen::Matrix<double, kGlobals, kGlobals> C =
      sigma_mm * sigma_mm * ldlt.solve(Eigen::Matrix<double, kGlobals, kGlobals>::Identity());

  CramerRaoBound bound;
  for (int axis = 0; axis < 2; ++axis) {
    AxisBound& b = axis == 0 ? bound.tc : bound.st;
    const int o = 4 * axis;
    const Eigen::Matrix4d Ca = C.block<4, 4>(o, o);
    b.directionCov_rad2 = Ca.topLeftCorner<2, 2>();
    const geometry::Line& l = axis == 0 ? truth.tc : truth.st;
    const Basis& basis = axis == 0 ? P.b1 : P.b2;
    Eigen::Matrix<double, 2, 4> J;
    for (int j = 0; j < 4; ++j) {
      double d[4] = {0.0, 0.0, 0.0, 0.0};
      d[j] = h;
      const auto plus = sagittal(P.line(l, basis, d));
      d[j] = -h;
      const auto minus = sagittal(P.line(l, basis, d));
      if (!plus || !minus) return std::nullopt;
      J.col(j) = (*plus - *minus) / (2.0 * h);
    }
    b.pointCov_mm2 = J * Ca * J.transpose();
    b.directionRms_deg = geometry::radToDeg(std::sqrt(b.directionCov_rad2.trace()));
    b.pointRms_mm = std::sqrt(b.pointCov_mm2.trace());
  }
  return bound;
}

}  // namespace turmell::analysis
