#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "turmell/geometry/Line.h"
#include "turmell/kinematics/AnkleModel.h"

// A two-axis ankle model expressed in the device base frame (mm), as estimated from data: the
// talocrural (TC) axis fixed to the shank, the subtalar (ST) axis at the neutral pose, and the
// neutral platform vertices. Motion by the product of exponentials g = e^{ξ1θ1} e^{ξ2θ2}
// (eqs. 30–32); θ in degrees at the interface.
namespace turmell::analysis {

struct TwoAxisModel {
  geometry::Line tc;  // unit direction ω1, any point on the axis
  geometry::Line st;  // at θ1 = 0; unit direction ω2
  kinematics::PlatformPoints neutral;

  // The model of `model` moved into the base frame by T_base_model.
  static TwoAxisModel fromAnkleModel(const kinematics::AnkleModel& model,
                                     const Eigen::Isometry3d& T_base_model);

  Eigen::Isometry3d motion(double theta1_deg, double theta2_deg) const;
  kinematics::PlatformPoints platformAt(double theta1_deg, double theta2_deg) const;
  geometry::Line stAxisAt(double theta1_deg) const;

  // ∂PM/∂θ1 and ∂PM/∂θ2 at (θ1, θ2), mm per radian (columns), base frame.
  Eigen::Matrix<double, 3, 2> centreJacobian(double theta1_deg, double theta2_deg) const;
};

struct JointAngles {
  double theta1_deg = 0.0;
  double theta2_deg = 0.0;
  double rms_mm = 0.0;  // RMS 3D distance of the observed vertices to the model's
};

// Inverse kinematics: the (θ1, θ2) whose platform is closest, in least squares over the three
// vertices, to `observed` (A, B, C used; PM ignored). ceres::TinySolver (Levenberg–Marquardt)
// from `start` (degrees) and from (0, 0); the better answer is returned. No value if neither
// converges to a finite answer.
std::optional<JointAngles> inverseKinematics(const TwoAxisModel& model,
                                             const kinematics::PlatformPoints& observed,
                                             const Eigen::Vector2d& start_deg = {0.0, 0.0});

// Rigid transform (rotation, translation) taking the points `from` onto `to` in least squares
// (Kabsch, by Eigen::umeyama without scale). Precondition: three non-collinear points each.
Eigen::Isometry3d registerPoints(const kinematics::PlatformPoints& from,
                                 const kinematics::PlatformPoints& to);

}  // namespace turmell::analysis
