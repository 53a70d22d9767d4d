#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "turmell/device/DeviceProfile.h"
#include "turmell/kinematics/Twist.h"

// The pose estimator's cost (PoseEstimator.cpp). Private to the device area.
namespace turmell::device::detail {

// Residual of wire k: the distance from its anchor to the vertex it pulls, minus the measured
// length. A difference of distances (not of squared distances) so that each residual is in mm
// and wires of different length weigh alike, matching a wire noise that does not grow with
// length. Parameters x = (ω, t): the pose is (Exp(ω)·R0, t), R0 the starting rotation, so ω stays
// small and the angle-axis chart is far from its singularity at π.
//
// The Jacobian is analytic (a cost functor as ceres::TinySolver takes it): with p_k = Exp(ω)·q_k
// + t and u_k the unit vector from the anchor to p_k, ∂r_k/∂t = u_kᵀ and ∂r_k/∂ω =
// −u_kᵀ [Exp(ω)·q_k]× J_l(ω), J_l the left Jacobian of SO(3). It replaced Jet<6> autodiff, which
// cost about a fifth of a simulated session (tests/device/PoseEstimatorTest.cpp checks it against
// central differences).
struct WireResiduals {
  using Scalar = double;
  enum { NUM_RESIDUALS = kSensorCount, NUM_PARAMETERS = 6 };

  std::array<Eigen::Vector3d, kSensorCount> q_rotated;  // R0 · q_k
  std::array<Eigen::Vector3d, kSensorCount> anchor;
  WireLengths length{};
  int without = -1;  // a wire left out: residual 0 whatever the pose

  bool operator()(const double* x, double* residual, double* jacobian) const {
    const Eigen::Map<const Eigen::Vector3d> omega(x);
    const Eigen::Map<const Eigen::Vector3d> t(x + 3);
    const double angle = omega.norm();
    const Eigen::Matrix3d W = kinematics::hat(omega);
    Eigen::Matrix3d R;
    Eigen::Matrix3d Jl;
    if (angle > 1e-8) {
      R = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
      const double a2 = angle * angle;
      Jl = Eigen::Matrix3d::Identity() + (1.0 - std::cos(angle)) / a2 * W +
           (angle - std::sin(angle)) / (a2 * angle) * W * W;
    } else {
      R = Eigen::Matrix3d::Identity() + W;
      Jl = Eigen::Matrix3d::Identity() + 0.5 * W;
    }
    Eigen::Map<Eigen::Matrix<double, kSensorCount, 6>> J(jacobian, kSensorCount, 6);
    for (int k = 0; k < kSensorCount; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const Eigen::Vector3d rotated = R * q_rotated[i];
      const Eigen::Vector3d d = rotated + t - anchor[i];
      const double distance = d.norm();
      if (k == without) {
        residual[k] = 0.0;
        if (jacobian) J.row(k).setZero();
        continue;
      }
      residual[k] = distance - length[i];
      if (!jacobian) continue;
      const Eigen::RowVector3d u = distance > 0.0 ? Eigen::RowVector3d(d.transpose() / distance)
                                                  : Eigen::RowVector3d::Zero();
      J.row(k).head<3>() = -u * kinematics::hat(rotated) * Jl;
      J.row(k).tail<3>() = u;
    }
    return true;
  }
};

}  // namespace turmell::device::detail
