#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "turmell/device/DeviceProfile.h"
#include "turmell/device/Trilateration.h"
#include "turmell/kinematics/AnkleModel.h"

// The least-squares 6-DoF pose of the rigid platform from all seven wire lengths: it minimises
// Σ_k (‖T_base_platform·q_k − a_k‖ − l_k)², q_k the platform-frame vertex wire k pulls, a_k its
// anchor. Seven wires for six unknowns: it uses the redundancy the analytic method throws away.
//
// Pose perturbations and covariances are in the tangent space δ = (ω, v): ω (rad) a rotation
// vector about the platform origin, with base-frame axes, v (mm) a base-frame translation:
//   T(δ) = (Exp(ω)·R, t + v)   for T = (R, t).
namespace turmell::device {

enum class PoseStatus : std::uint8_t {
  Ok,
  NonFiniteLength,   // a length is NaN or infinite
  LengthOutOfRange,  // a length is outside its sensor's range
  NoConvergence,     // the solver hit its iteration limit
  AboveBase,         // the solution has a vertex above the base plane (a mirror solution)
};

// ok, non_finite, out_of_range, no_convergence, above_base.
const char* statusWord(PoseStatus status);

struct PoseOptions {
  // Standard deviation of one wire length (mm), for the covariance (σ² (JᵀJ)⁻¹).
  double wireSigma_mm = 0.5;
  int maxIterations = 50;
  // Start here instead of at the analytic solution (e.g. the previous sample's pose). When
  // neither is available the solver starts at the profile's home pose.
  std::optional<Eigen::Isometry3d> initialGuess;
  // Check each length against its sensor's range.
  bool checkRange = true;
  // The pose from the six other wires: wire `withoutSensor` (profile order) gets weight 0 in the
  // cost, its length is neither range-checked nor used for the start (the solver starts at
  // initialGuess, else at the home pose: the analytic start needs all seven), and its residual
  // (model − measured) is then the wire's error; the covariance is that of the six wires. For a
  // wire known to read wrong (a named slack or snag). −1: all seven wires.
  int withoutSensor = -1;
};

struct PoseEstimate {
  PoseStatus status = PoseStatus::Ok;
  int failedSensor = -1;  // for length errors
  Eigen::Isometry3d T_base_platform = Eigen::Isometry3d::Identity();
  kinematics::PlatformPoints vertices_base;  // at T_base_platform, mm
  WireLengths residuals_mm{};                // model − measured, per wire
  double rms_mm = 0.0;  // RMS of residuals_mm (of the six used wires with withoutSensor)
  // Covariance of δ = (ω rad, v mm), σ² (JᵀJ)⁻¹ at the solution. Zero unless covarianceValid.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  bool covarianceValid = false;
  bool startedFromAnalytic = false;
  int iterations = 0;

  bool ok() const { return status == PoseStatus::Ok; }
  // Covariance (mm²) of a base-frame point fixed to the platform, at platform-frame q.
  Eigen::Matrix3d pointCovariance(const Eigen::Vector3d& q_platform) const;
};

class PoseEstimator {
 public:
  explicit PoseEstimator(const DeviceProfile& profile);

  const DeviceProfile& profile() const { return m_profile; }

  PoseEstimate estimate(const WireLengths& lengths_mm, const PoseOptions& options = {}) const;

 private:
  DeviceProfile m_profile;
  AnalyticTrilateration m_analyticStart;  // starting values; accepts near-tangent spheres
};

// The rigid pose that best maps the profile's platform vertices onto `vertices_base` (least
// squares over the three vertices, no scaling).
Eigen::Isometry3d bestRigidPose(const DeviceProfile& profile,
                                const kinematics::PlatformPoints& vertices_base);

// The 7×6 Jacobian of the wire lengths with respect to δ at pose T (rows: wires in profile order).
Eigen::Matrix<double, kSensorCount, 6> lengthJacobian(const DeviceProfile& profile,
                                                      const Eigen::Isometry3d& T_base_platform);

}  // namespace turmell::device
