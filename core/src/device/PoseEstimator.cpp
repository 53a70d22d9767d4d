// The one Ceres translation unit of the device area.
#include "turmell/device/PoseEstimator.h"

#include <ceres/tiny_solver.h>

#include <cassert>
#include <cmath>

#include "device/WireResiduals.h"

namespace turmell::device {
namespace {

constexpr double kStartTangentTolerance_mm = 5.0;

using WireFunction = detail::WireResiduals;

}  // namespace

const char* statusWord(PoseStatus status) {
  switch (status) {
    case PoseStatus::Ok:
      return "ok";
    case PoseStatus::NonFiniteLength:
      return "non_finite";
    case PoseStatus::LengthOutOfRange:
      return "out_of_range";
    case PoseStatus::NoConvergence:
      return "no_convergence";
    case PoseStatus::AboveBase:
      return "above_base";
  }
  return "unknown";
}

PoseEstimator::PoseEstimator(const DeviceProfile& profile)
    : m_profile(profile),
      // Starting values need not be exact: near-tangent spheres (noise) still give a start.
      m_analyticStart(profile, TrilaterationOptions{kStartTangentTolerance_mm, false}) {}

PoseEstimate PoseEstimator::estimate(const WireLengths& l, const PoseOptions& options) const {
  assert(options.withoutSensor < kSensorCount);
  const int without = options.withoutSensor;
  PoseEstimate e;
  for (int k = 0; k < kSensorCount; ++k) {
    if (k == without) continue;
    const auto i = static_cast<std::size_t>(k);
    const Sensor& s = m_profile.sensors[i];
    if (!std::isfinite(l[i])) {
      e.status = PoseStatus::NonFiniteLength;
      e.failedSensor = k;
      return e;
    }
    if (options.checkRange && (l[i] < s.minLength_mm || l[i] > s.maxLength_mm)) {
      e.status = PoseStatus::LengthOutOfRange;
      e.failedSensor = k;
      return e;
    }
  }

  Eigen::Isometry3d start = m_profile.T_base_platform_home;
  if (options.initialGuess) {
    start = *options.initialGuess;
  } else if (without < 0) {
    const TrilaterationResult a = m_analyticStart.solve(l);
    if (a.ok()) {
      start = bestRigidPose(m_profile, a.vertices_base);
      e.startedFromAnalytic = true;
    }
  }

  detail::WireResiduals residuals;
  const Eigen::Matrix3d R0 = start.linear();
  for (int k = 0; k < kSensorCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const Sensor& s = m_profile.sensors[i];
    residuals.q_rotated[i] = R0 * m_profile.vertex_platform(s.vertex);
    residuals.anchor[i] = s.anchor_base_mm;
    residuals.length[i] = k == without ? 0.0 : l[i];
  }
  residuals.without = without;
  const WireFunction& function = residuals;
  ceres::TinySolver<WireFunction> solver;
  solver.options.max_num_iterations = options.maxIterations;
  solver.options.gradient_tolerance = 1e-12;
  solver.options.parameter_tolerance = 1e-12;
  solver.options.function_tolerance = 1e-14;
  Eigen::Matrix<double, 6, 1> x;
  x.head<3>().setZero();
  x.tail<3>() = start.translation();
  const auto& summary = solver.Solve(function, &x);
  e.iterations = summary.iterations;

  e.T_base_platform = Eigen::Isometry3d::Identity();
  const double angle = x.head<3>().norm();
  const Eigen::Matrix3d dR = angle > 0.0 ? Eigen::AngleAxisd(angle, x.head<3>() / angle).matrix()
                                         : Eigen::Matrix3d::Identity();
  e.T_base_platform.linear() = dR * R0;
  e.T_base_platform.translation() = x.tail<3>();
  e.vertices_base = m_profile.verticesAt(e.T_base_platform);

  const WireLengths model = m_profile.lengthsFor(e.vertices_base);
  double sum = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    e.residuals_mm[i] = model[i] - l[i];
    if (static_cast<int>(i) != without) sum += e.residuals_mm[i] * e.residuals_mm[i];
  }
  e.rms_mm = std::sqrt(sum / (without >= 0 ? kSensorCount - 1 : kSensorCount));

  Eigen::Matrix<double, kSensorCount, 6> J = lengthJacobian(m_profile, e.T_base_platform);
  if (without >= 0) J.row(without).setZero();
  const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(JtJ);
  // A rank-deficient JᵀJ (a pose the wires do not fix) has no covariance.
  if (eig.info() == Eigen::Success && eig.eigenvalues()(0) > 1e-12 * eig.eigenvalues()(5)) {
    e.covariance = options.wireSigma_mm * options.wireSigma_mm * JtJ.inverse();
    e.covarianceValid = true;
  }

  if (summary.status == ceres::TinySolver<WireFunction>::HIT_MAX_ITERATIONS) {
    e.status = PoseStatus::NoConvergence;
  } else if (e.vertices_base.A.z() > 0.0 || e.vertices_base.B.z() > 0.0 ||
             e.vertices_base.C.z() > 0.0) {
    e.status = PoseStatus::AboveBase;
  }
  if (!e.T_base_platform.matrix().allFinite()) {
    // Never hand out NaN: report the start instead.
    e.status = PoseStatus::NoConvergence;
    e.T_base_platform = start;
    e.vertices_base = m_profile.verticesAt(start);
    e.covariance.setZero();
    e.covarianceValid = false;
    e.residuals_mm.fill(0.0);
    e.rms_mm = 0.0;
  }
  return e;
}

}  // namespace turmell::device
