#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "turmell/device/DeviceProfile.h"
#include "turmell/geometry/Line.h"
#include "turmell/kinematics/Workspace.h"

// How much wire-length errors grow into vertex errors: the device's error amplification, from
// the Jacobians of the two pose methods (first order, base frame, mm per mm).
namespace turmell::device {

// Amplification of one vertex: `worst` is the largest singular value of ∂vertex/∂lengths (the
// vertex error, mm, for the worst wire-error vector of norm 1 mm); `perWire` is its Frobenius
// norm (the RMS vertex error, mm, when every wire has an independent 1 mm RMS error).
struct VertexGain {
  double worst = 0.0;
  double perWire = 0.0;
};

struct Conditioning {
  // The analytic method (§2.2–2.3) has a Jacobian unless its equations are degenerate here.
  bool analyticValid = false;
  std::array<VertexGain, 3> analytic{};  // A, B, C
  // The least-squares pose (always defined for a pose the seven wires fix).
  bool lsqValid = false;
  std::array<VertexGain, 3> lsq{};
};

// ∂(A, B, C)/∂l (9×7; rows A_x..C_z, columns the wires in profile order) of the analytic method
// at the exact vertices `vertices_base`: it solves the nine equations "each wire's length, the two
// sides from the apex" for nine coordinates. No value when that system is singular.
std::optional<Eigen::Matrix<double, 9, kSensorCount>> analyticJacobian(
    const DeviceProfile& profile, const kinematics::PlatformPoints& vertices_base);

// ∂(A, B, C)/∂l (9×7) of the least-squares pose at T: (∂vertices/∂δ)(JᵀJ)⁻¹Jᵀ. With
// `withoutSensor` ≥ 0 that wire's row of J is left out (the pose from the six other wires,
// PoseOptions::withoutSensor) and its column is zero. No value where the wires used do not fix
// the pose.
std::optional<Eigen::Matrix<double, 9, kSensorCount>> lsqJacobian(
    const DeviceProfile& profile, const Eigen::Isometry3d& T_base_platform, int withoutSensor = -1);

// The worst vertex amplification of the least-squares pose at T (the largest `worst` of A, B
// and C; mm of vertex error per mm of wire error), with wire `withoutSensor` left out (−1: all
// seven). Infinite where the wires used do not fix the pose.
double worstVertexGain(const DeviceProfile& profile, const Eigen::Isometry3d& T_base_platform,
                       int withoutSensor = -1);

Conditioning conditioningAt(const DeviceProfile& profile, const Eigen::Isometry3d& T_base_platform);

// A two-angle family of platform poses for maps: T(θ1, θ2) = e^{ξ1θ1} e^{ξ2θ2} T_home, the same
// form as the ankle model's product of exponentials (eqs. 30–32) with the two axes given in the
// base frame. The defaults are an ankle-like pair through (0, 0, −50) mm, where the device link's
// simulator puts the talocrural axis: flexion about base y (medio-lateral: A lies in the sagittal
// plane y ≈ 0, B and C either side), inversion about base x.
struct PoseGrid {
  geometry::Line axis1{Eigen::Vector3d(0, 0, -50), Eigen::Vector3d::UnitY()};
  geometry::Line axis2{Eigen::Vector3d(0, 0, -50), Eigen::Vector3d::UnitX()};
  kinematics::AngleRange theta1{-20.0, 20.0};
  kinematics::AngleRange theta2{-20.0, 20.0};
  double step_deg = 5.0;

  Eigen::Isometry3d poseAt(const DeviceProfile& profile, double theta1_deg,
                           double theta2_deg) const;
  // Grid values from min to max inclusive (the last step may be shorter). Precondition: step > 0.
  std::vector<double> values1() const;
  std::vector<double> values2() const;
};

struct ConditioningCell {
  double theta1_deg = 0.0;
  double theta2_deg = 0.0;
  kinematics::PlatformPoints vertices_base;
  Conditioning conditioning;
};

// The conditioning at every grid pose, θ1 outer, θ2 inner.
std::vector<ConditioningCell> conditioningMap(const DeviceProfile& profile, const PoseGrid& grid);

}  // namespace turmell::device
