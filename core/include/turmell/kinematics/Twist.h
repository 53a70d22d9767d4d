#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "turmell/geometry/Line.h"

// Rigid motions and screws. A rigid motion is an Eigen::Isometry3d named by its frames,
// T_to_from (maps coordinates in `from` to coordinates in `to`); translations in mm.
namespace turmell::kinematics {

// Skew-symmetric matrix [w]× with [w]× x = w × x (eq. 27).
Eigen::Matrix3d hat(const Eigen::Vector3d& w);

// Rotation by angle_rad about the unit axis `u` (Rodrigues, eq. 26). Precondition: |u| = 1.
Eigen::Matrix3d rotationAboutAxis(const Eigen::Vector3d& u, double angle_rad);

// A twist ξ = (v, ω) in the spatial frame (eq. 21). For a revolute joint |ω| = 1 and
// v = −ω × r for a point r on the axis (eq. 20), so v ⊥ ω and the pitch is zero.
struct Twist {
  Eigen::Vector3d v_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::UnitZ();

  // The twist of a zero-pitch revolute joint about `axis` (unit direction).
  static Twist revolute(const geometry::Line& axis);

  // e^{ξθ} (eqs. 28–29): rotation e^{[ω]θ} and translation (I − e^{[ω]θ})(ω × v) + ω ωᵀ v θ.
  // Precondition: |ω| = 1. For a revolute twist this rotates about the axis line.
  Eigen::Isometry3d exp(double angle_rad) const;

  // The axis line of a unit twist: the point of the axis closest to the origin, ω × v, and ω.
  geometry::Line axis() const;

  Eigen::Matrix<double, 6, 1> asVector() const;
};

// Adjoint action: the twist ξ moved by the rigid motion T (Ad_T ξ), i.e. the same physical screw
// expressed after T has moved its axis.
Twist transformed(const Eigen::Isometry3d& T, const Twist& xi);

}  // namespace turmell::kinematics
