#include "turmell/analysis/TwoAxisModel.h"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "analysis/PoeResidual.h"
#include "analysis/TinySolverOptions.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/Twist.h"

namespace turmell::analysis {

using geometry::degToRad;
using geometry::radToDeg;

TwoAxisModel TwoAxisModel::fromAnkleModel(const kinematics::AnkleModel& model,
                                          const Eigen::Isometry3d& T) {
  auto moveLine = [&](const geometry::Line& l) {
    return geometry::Line{T * l.point_mm, (T.linear() * l.direction).normalized()};
  };
  TwoAxisModel out;
  out.tc = moveLine(model.tcTwist().axis());
  out.st = moveLine(model.stTwist().axis());
  const kinematics::PlatformPoints& p = model.neutralPlatform();
  out.neutral = kinematics::PlatformPoints{T * p.A, T * p.B, T * p.C, T * p.PM};
  return out;
}

Eigen::Isometry3d TwoAxisModel::motion(double theta1_deg, double theta2_deg) const {
  return kinematics::Twist::revolute(tc).exp(degToRad(theta1_deg)) *
         kinematics::Twist::revolute(st).exp(degToRad(theta2_deg));
}

kinematics::PlatformPoints TwoAxisModel::platformAt(double theta1_deg, double theta2_deg) const {
  const Eigen::Isometry3d g = motion(theta1_deg, theta2_deg);
  return kinematics::PlatformPoints{g * neutral.A, g * neutral.B, g * neutral.C, g * neutral.PM};
}

geometry::Line TwoAxisModel::stAxisAt(double theta1_deg) const {
  const Eigen::Isometry3d g1 = kinematics::Twist::revolute(tc).exp(degToRad(theta1_deg));
  return geometry::Line{g1 * st.point_mm, g1.linear() * st.direction};
}

namespace {

// Where the model puts the three platform vertices at (θ1, θ2) (radians), minus where they were
// observed: nine coordinates in mm, the residual of inverse kinematics. The two rotations are the
// PoE fit's own (rotateAbout, eq. 29), differentiated by Ceres.
struct VertexMismatch {
  std::array<double, 3> w1, q1, w2, q2;
  std::array<double, 9> neutral, observed;

  VertexMismatch(const TwoAxisModel& m, const kinematics::PlatformPoints& seen) {
    const auto put = [](const Eigen::Vector3d& v, double* out) {
      for (int k = 0; k < 3; ++k) out[k] = v[k];
    };
    put(m.tc.direction.normalized(), w1.data());
    put(m.tc.point_mm, q1.data());
    put(m.st.direction.normalized(), w2.data());
    put(m.st.point_mm, q2.data());
    const std::array<const Eigen::Vector3d*, 3> x0{&m.neutral.A, &m.neutral.B, &m.neutral.C};
    const std::array<const Eigen::Vector3d*, 3> x{&seen.A, &seen.B, &seen.C};
    for (int v = 0; v < 3; ++v) {
      put(*x0[static_cast<std::size_t>(v)], neutral.data() + 3 * v);
      put(*x[static_cast<std::size_t>(v)], observed.data() + 3 * v);
    }
  }

  template <typename T>
  bool operator()(const T* theta, T* residual) const {
    const auto cast = [](const std::array<double, 3>& a) {
      return std::array<T, 3>{T(a[0]), T(a[1]), T(a[2])};
    };
    const auto W1 = cast(w1), Q1 = cast(q1), W2 = cast(w2), Q2 = cast(q2);
    for (int v = 0; v < 3; ++v) {
      const T X0[3] = {T(neutral[3 * v]), T(neutral[3 * v + 1]), T(neutral[3 * v + 2])};
      T u[3], p[3];
      detail::rotateAbout(W2.data(), Q2.data(), theta[1], X0, u);
      detail::rotateAbout(W1.data(), Q1.data(), theta[0], u, p);
      for (int k = 0; k < 3; ++k) residual[3 * v + k] = p[k] - T(observed[3 * v + k]);
    }
    return true;
  }
};

using InverseKinematicsFunction = ceres::TinySolverAutoDiffFunction<VertexMismatch, 9, 2>;

}  // namespace

Eigen::Matrix<double, 3, 2> TwoAxisModel::centreJacobian(double theta1_deg,
                                                         double theta2_deg) const {
  const Eigen::Isometry3d g1 = kinematics::Twist::revolute(tc).exp(degToRad(theta1_deg));
  const Eigen::Isometry3d g2 = kinematics::Twist::revolute(st).exp(degToRad(theta2_deg));
  const Eigen::Vector3d u = g2 * neutral.PM;
  const Eigen::Vector3d p = g1 * u;
  Eigen::Matrix<double, 3, 2> J;
  J.col(0) = tc.direction.cross(p - tc.point_mm);
  J.col(1) = g1.linear() * st.direction.cross(u - st.point_mm);
  return J;
}

std::optional<JointAngles> inverseKinematics(const TwoAxisModel& model,
                                             const kinematics::PlatformPoints& observed,
                                             const Eigen::Vector2d& start_deg) {
  const VertexMismatch mismatch(model, observed);
  const InverseKinematicsFunction function(mismatch);
  ceres::TinySolver<InverseKinematicsFunction> solver;
  detail::iterateToRounding(solver, 60);
  auto solveFrom = [&](Eigen::Vector2d x) -> std::optional<std::pair<Eigen::Vector2d, double>> {
    const auto& summary = solver.Solve(function, &x);
    const double sumSquares = 2.0 * summary.final_cost;
    if (!std::isfinite(sumSquares) || !x.allFinite()) return std::nullopt;
    return std::pair{x, sumSquares};
  };
  std::optional<std::pair<Eigen::Vector2d, double>> best;
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(degToRad(start_deg(0)), degToRad(start_deg(1))),
                                   Eigen::Vector2d::Zero().eval()}) {
    auto r = solveFrom(s);
    if (r && (!best || r->second < best->second)) best = r;
    if (start_deg.isZero()) break;
  }
  if (!best) return std::nullopt;
  // Angles are reported in (−180°, 180°].
  auto wrap = [](double a_rad) { return std::remainder(a_rad, 2.0 * geometry::kPi); };
  return JointAngles{radToDeg(wrap(best->first(0))), radToDeg(wrap(best->first(1))),
                     std::sqrt(best->second / 3.0)};
}

Eigen::Isometry3d registerPoints(const kinematics::PlatformPoints& from,
                                 const kinematics::PlatformPoints& to) {
  Eigen::Matrix3d src, dst;
  src << from.A, from.B, from.C;
  dst << to.A, to.B, to.C;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = Eigen::umeyama(src, dst, false);  // Kabsch: rotation and translation, no scale
  return T;
}

}  // namespace turmell::analysis
