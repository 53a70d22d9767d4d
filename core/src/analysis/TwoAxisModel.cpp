#include "turmell/analysis/TwoAxisModel.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>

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

// Points after g(θ) and their derivatives with respect to θ1, θ2 (radians).
struct PointsAndJacobian {
  std::array<Eigen::Vector3d, 3> p;
  std::array<Eigen::Matrix<double, 3, 2>, 3> J;
};

PointsAndJacobian evaluate(const TwoAxisModel& m, const std::array<Eigen::Vector3d, 3>& X0,
                           double t1_rad, double t2_rad) {
  const Eigen::Isometry3d g1 = kinematics::Twist::revolute(m.tc).exp(t1_rad);
  const Eigen::Isometry3d g2 = kinematics::Twist::revolute(m.st).exp(t2_rad);
  PointsAndJacobian out;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u = g2 * X0[i];
    out.p[i] = g1 * u;
    out.J[i].col(0) = m.tc.direction.cross(out.p[i] - m.tc.point_mm);
    out.J[i].col(1) = g1.linear() * m.st.direction.cross(u - m.st.point_mm);
  }
  return out;
}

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
  const std::array<Eigen::Vector3d, 3> X0{model.neutral.A, model.neutral.B, model.neutral.C};
  const std::array<Eigen::Vector3d, 3> obs{observed.A, observed.B, observed.C};
  auto cost = [&](const PointsAndJacobian& e) {
    double s = 0.0;
    for (int i = 0; i < 3; ++i) s += (e.p[i] - obs[i]).squaredNorm();
    return s;
  };
  auto solveFrom = [&](Eigen::Vector2d x) -> std::optional<std::pair<Eigen::Vector2d, double>> {
    PointsAndJacobian e = evaluate(model, X0, x(0), x(1));
    double f = cost(e);
    double lambda = 1e-6;
    for (int it = 0; it < 60; ++it) {
      Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
      Eigen::Vector2d g = Eigen::Vector2d::Zero();
      for (int i = 0; i < 3; ++i) {
        H += e.J[i].transpose() * e.J[i];
        g += e.J[i].transpose() * (e.p[i] - obs[i]);
      }
      bool accepted = false;
      for (int tries = 0; tries < 12 && !accepted; ++tries) {
        Eigen::Matrix2d Hd = H;
        Hd.diagonal() *= 1.0 + lambda;
        const Eigen::Vector2d step = -Hd.ldlt().solve(g);
        const Eigen::Vector2d xc = x + step;
        PointsAndJacobian ec = evaluate(model, X0, xc(0), xc(1));
        const double fc = cost(ec);
        if (std::isfinite(fc) && fc <= f) {
          const bool done = step.norm() < 1e-12 || f - fc < 1e-14 * (1.0 + f);
          x = xc;
          e = ec;
          f = fc;
          lambda = std::max(lambda / 10.0, 1e-12);
          accepted = true;
          if (done) it = 60;
        } else {
          lambda *= 10.0;
        }
      }
      if (!accepted) break;
    }
    if (!std::isfinite(f)) return std::nullopt;
    return std::pair{x, f};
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
  const std::array<Eigen::Vector3d, 3> a{from.A, from.B, from.C};
  const std::array<Eigen::Vector3d, 3> b{to.A, to.B, to.C};
  const Eigen::Vector3d ca = (a[0] + a[1] + a[2]) / 3.0;
  const Eigen::Vector3d cb = (b[0] + b[1] + b[2]) / 3.0;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) H += (a[i] - ca) * (b[i] - cb).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) D(2, 2) = -1.0;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = cb - R * ca;
  return T;
}

}  // namespace turmell::analysis
