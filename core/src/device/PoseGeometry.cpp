// Pose helpers shared by the least-squares estimator and the conditioning analysis; no Ceres.
#include <Eigen/Geometry>

#include "turmell/device/PoseEstimator.h"
#include "turmell/kinematics/Twist.h"

namespace turmell::device {

Eigen::Matrix3d PoseEstimate::pointCovariance(const Eigen::Vector3d& q_platform) const {
  // δp = ω × (R q) + v = −[R q]× ω + v.
  Eigen::Matrix<double, 3, 6> G;
  G.leftCols<3>() = -kinematics::hat(T_base_platform.linear() * q_platform);
  G.rightCols<3>() = Eigen::Matrix3d::Identity();
  return G * covariance * G.transpose();
}

Eigen::Isometry3d bestRigidPose(const DeviceProfile& profile,
                                const kinematics::PlatformPoints& vertices_base) {
  Eigen::Matrix3d src, dst;
  src << profile.platform_platform.A, profile.platform_platform.B, profile.platform_platform.C;
  dst << vertices_base.A, vertices_base.B, vertices_base.C;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = Eigen::umeyama(src, dst, false);
  return T;
}

Eigen::Matrix<double, kSensorCount, 6> lengthJacobian(const DeviceProfile& profile,
                                                      const Eigen::Isometry3d& T_base_platform) {
  // l_k = ‖p_k − a_k‖ with p_k = Exp(ω) R q_k + t + v: ∂l/∂ω = (R q × u)ᵀ, ∂l/∂v = uᵀ,
  // u the unit vector from the anchor to the vertex.
  Eigen::Matrix<double, kSensorCount, 6> J;
  const Eigen::Matrix3d R = T_base_platform.linear();
  for (int k = 0; k < kSensorCount; ++k) {
    const Sensor& s = profile.sensors[static_cast<std::size_t>(k)];
    const Eigen::Vector3d Rq = R * profile.vertex_platform(s.vertex);
    const Eigen::Vector3d p = Rq + T_base_platform.translation();
    const Eigen::Vector3d u = (p - s.anchor_base_mm).normalized();
    J.block<1, 3>(k, 0) = Rq.cross(u).transpose();
    J.block<1, 3>(k, 3) = u.transpose();
  }
  return J;
}

}  // namespace turmell::device
