#include "turmell/device/Conditioning.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "turmell/device/PoseEstimator.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/Twist.h"

namespace turmell::device {
namespace {

// Reciprocal condition below which a linearised system counts as singular.
constexpr double kMinReciprocalCondition = 1e-12;

std::array<VertexGain, 3> gains(const Eigen::Matrix<double, 9, kSensorCount>& M) {
  std::array<VertexGain, 3> g;
  for (int v = 0; v < 3; ++v) {
    const Eigen::Matrix<double, 3, kSensorCount> block = M.middleRows<3>(3 * v);
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, kSensorCount>> svd(block);
    g[static_cast<std::size_t>(v)] = {svd.singularValues()(0), block.norm()};
  }
  return g;
}

std::vector<double> gridOf(const kinematics::AngleRange& range, double step_deg) {
  assert(step_deg > 0.0 && range.min_deg <= range.max_deg);
  std::vector<double> values;
  const auto n = static_cast<long>(std::floor((range.max_deg - range.min_deg) / step_deg + 1e-9));
  for (long i = 0; i <= n; ++i) values.push_back(range.min_deg + static_cast<double>(i) * step_deg);
  if (values.back() < range.max_deg - 1e-9) values.push_back(range.max_deg);
  return values;
}

}  // namespace

std::optional<Eigen::Matrix<double, 9, kSensorCount>> analyticJacobian(
    const DeviceProfile& profile, const kinematics::PlatformPoints& x) {
  // Linearise the nine equations of the analytic method:
  //   ‖X_v − a_k‖² = l_k²  (each wire k of vertex v)  →  (X_v − a_k)ᵀ dX_v = l_k dl_k
  //   ‖X_s − X_apex‖² = side²  (the two sides from the apex)  →  (X_s − X_apex)ᵀ(dX_s − dX_apex) =
  //   0
  // F dX = G dl, dX = F⁻¹ G dl.
  std::array<int, 3> count{0, 0, 0};
  for (const Sensor& s : profile.sensors) ++count[static_cast<std::size_t>(s.vertex)];
  int apex = 0;
  for (int v = 0; v < 3; ++v) {
    if (count[static_cast<std::size_t>(v)] == 3) apex = v;
  }
  Eigen::Matrix<double, 9, 9> F = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, kSensorCount> G = Eigen::Matrix<double, 9, kSensorCount>::Zero();
  int row = 0;
  for (int k = 0; k < kSensorCount; ++k) {
    const Sensor& s = profile.sensors[static_cast<std::size_t>(k)];
    const int v = static_cast<int>(s.vertex);
    const Eigen::Vector3d d = vertexOf(x, s.vertex) - s.anchor_base_mm;
    F.block<1, 3>(row, 3 * v) = d.transpose();
    G(row, k) = d.norm();
    ++row;
  }
  const Eigen::Vector3d& X_apex = vertexOf(x, static_cast<Vertex>(apex));
  for (int v = 0; v < 3; ++v) {
    if (v == apex) continue;
    const Eigen::Vector3d side = vertexOf(x, static_cast<Vertex>(v)) - X_apex;
    F.block<1, 3>(row, 3 * v) = side.transpose();
    F.block<1, 3>(row, 3 * apex) = -side.transpose();
    ++row;
  }
  assert(row == 9);
  const Eigen::FullPivLU<Eigen::Matrix<double, 9, 9>> lu(F);
  if (!lu.isInvertible()) return std::nullopt;
  // The exact 1-norm reciprocal condition, 1 / (‖F‖₁ ‖F⁻¹‖₁), rather than lu.rcond()'s estimate
  // of it (never below the exact one): a 9 × 9 inverse is cheap, and GCC 12 warns inside
  // Eigen's estimator (-Wmaybe-uninitialized, a false positive) wherever it is inlined.
  const Eigen::Matrix<double, 9, 9> F_inv = lu.inverse();
  const double rcond =
      1.0 / (F.cwiseAbs().colwise().sum().maxCoeff() * F_inv.cwiseAbs().colwise().sum().maxCoeff());
  if (!(rcond >= kMinReciprocalCondition)) return std::nullopt;
  return Eigen::Matrix<double, 9, kSensorCount>(lu.solve(G));
}

std::optional<Eigen::Matrix<double, 9, kSensorCount>> lsqJacobian(const DeviceProfile& profile,
                                                                  const Eigen::Isometry3d& T,
                                                                  int withoutSensor) {
  assert(withoutSensor < kSensorCount);
  Eigen::Matrix<double, kSensorCount, 6> J = lengthJacobian(profile, T);
  if (withoutSensor >= 0) J.row(withoutSensor).setZero();
  const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(JtJ);
  if (ldlt.info() != Eigen::Success || ldlt.rcond() < kMinReciprocalCondition) return std::nullopt;
  const Eigen::Matrix<double, 6, kSensorCount> dPose = ldlt.solve(J.transpose());
  Eigen::Matrix<double, 9, kSensorCount> M;
  for (int v = 0; v < 3; ++v) {
    // δX_v = ω × (R q_v) + v_translation.
    Eigen::Matrix<double, 3, 6> Gv;
    Gv.leftCols<3>() =
        -kinematics::hat(T.linear() * profile.vertex_platform(static_cast<Vertex>(v)));
    Gv.rightCols<3>() = Eigen::Matrix3d::Identity();
    M.middleRows<3>(3 * v) = Gv * dPose;
  }
  return M;
}

double worstVertexGain(const DeviceProfile& profile, const Eigen::Isometry3d& T,
                       int withoutSensor) {
  const auto M = lsqJacobian(profile, T, withoutSensor);
  if (!M) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (const VertexGain& g : gains(*M)) worst = std::max(worst, g.worst);
  return worst;
}

Conditioning conditioningAt(const DeviceProfile& profile, const Eigen::Isometry3d& T) {
  Conditioning c;
  if (const auto Ma = analyticJacobian(profile, profile.verticesAt(T))) {
    c.analyticValid = true;
    c.analytic = gains(*Ma);
  }
  if (const auto Ml = lsqJacobian(profile, T)) {
    c.lsqValid = true;
    c.lsq = gains(*Ml);
  }
  return c;
}

Eigen::Isometry3d PoseGrid::poseAt(const DeviceProfile& profile, double theta1_deg,
                                   double theta2_deg) const {
  const kinematics::Twist xi1 = kinematics::Twist::revolute(axis1);
  const kinematics::Twist xi2 = kinematics::Twist::revolute(axis2);
  return xi1.exp(geometry::degToRad(theta1_deg)) * xi2.exp(geometry::degToRad(theta2_deg)) *
         profile.T_base_platform_home;
}

std::vector<double> PoseGrid::values1() const { return gridOf(theta1, step_deg); }
std::vector<double> PoseGrid::values2() const { return gridOf(theta2, step_deg); }

std::vector<ConditioningCell> conditioningMap(const DeviceProfile& profile, const PoseGrid& grid) {
  std::vector<ConditioningCell> cells;
  for (double a : grid.values1()) {
    for (double b : grid.values2()) {
      const Eigen::Isometry3d T = grid.poseAt(profile, a, b);
      cells.push_back({a, b, profile.verticesAt(T), conditioningAt(profile, T)});
    }
  }
  return cells;
}

}  // namespace turmell::device
