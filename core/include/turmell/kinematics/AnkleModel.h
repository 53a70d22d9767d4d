#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "turmell/geometry/Line.h"
#include "turmell/kinematics/Anthropometry.h"
#include "turmell/kinematics/Twist.h"

// The two-axis ankle model of paper §2.1, exactly as Listing 1 builds it. All points are in the
// model frame: origin P0 at mid-shank, sagittal plane y = 0, z up along the shank (the platform
// sits at z < 0), mm. Angles at the interface in degrees; θ1 rotates about the talocrural (TC)
// axis, θ2 about the subtalar (ST) axis, both zero at the initial (neutral) pose.
namespace turmell::kinematics {

// The platform's vertices and centre, mm, in the frame of whoever produced them.
struct PlatformPoints {
  Eigen::Vector3d A = Eigen::Vector3d::Zero();
  Eigen::Vector3d B = Eigen::Vector3d::Zero();
  Eigen::Vector3d C = Eigen::Vector3d::Zero();
  Eigen::Vector3d PM = Eigen::Vector3d::Zero();  // centroid of A, B, C
};

class AnkleModel {
 public:
  explicit AnkleModel(const Anthropometry& anthropometry = {});

  const Anthropometry& anthropometry() const { return m_anthropometry; }

  // Derived reference points of Listing 1 (model frame, mm).
  const Eigen::Vector3d& P0() const { return m_P0; }
  const Eigen::Vector3d& r1() const { return m_r1; }  // TC ∩ sagittal plane
  const Eigen::Vector3d& r2() const {
    return m_r2;
  }  // ST ∩ sagittal plane, r1 + Q(−cos β,0,−sin β)
  const Eigen::Vector3d& M1() const { return m_M1; }
  const Eigen::Vector3d& M2() const { return m_M2; }
  const Eigen::Vector3d& N1() const { return m_N1; }
  const Eigen::Vector3d& N2() const { return m_N2; }
  const PlatformPoints& neutralPlatform() const { return m_platform0; }  // A0, B0, C0, PM0

  // Unit axis directions ω1 = (M1 − M2)/‖·‖ and ω2 = (N1 − N2)/‖·‖ (Listing 1), and the twists
  // ξi = (−ωi × ri, ωi) at the neutral pose.
  const Twist& tcTwist() const { return m_xi1; }
  const Twist& stTwist() const { return m_xi2; }

  // Half the knee–ankle distance d_m, the platform radius r_p and the platform height z_p as
  // Listing 1 computes them.
  double kneeAnkleHalfDistance_mm() const;
  double platformRadius_mm() const;
  double platformHeight_mm() const;

  // g(θ1, θ2) = e^{ξ1θ1} e^{ξ2θ2} (eqs. 30–32): the rigid motion that takes a platform point
  // from its neutral position to its position at (θ1, θ2), model frame.
  Eigen::Isometry3d motion(double theta1_deg, double theta2_deg) const;

  // The platform points after the motion (θ1, θ2).
  PlatformPoints platformAt(double theta1_deg, double theta2_deg) const;

  // The TC axis (fixed to the shank) and the ST axis after the TC rotation θ1 (it is carried by
  // the talus). Each line's point is its intersection with the sagittal plane y = 0, or, when the
  // line is parallel to that plane, its point closest to P0.
  geometry::Line tcAxis() const;
  geometry::Line stAxisAt(double theta1_deg) const;

 private:
  Anthropometry m_anthropometry;
  Eigen::Vector3d m_P0, m_r1, m_r2, m_M1, m_M2, m_N1, m_N2;
  PlatformPoints m_platform0;
  Twist m_xi1, m_xi2;
};

// The line's intersection with the plane y = 0, or its point closest to the origin when it is
// parallel to that plane; the direction is kept.
geometry::Line withSagittalPoint(const geometry::Line& line);

}  // namespace turmell::kinematics
