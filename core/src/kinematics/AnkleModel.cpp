#include "turmell/kinematics/AnkleModel.h"

#include <cmath>

#include "turmell/geometry/Units.h"

namespace turmell::kinematics {

using geometry::degToRad;

namespace {

// Listing 1's rot_ax_ang(u, a): rotation by a degrees about unit axis u.
Eigen::Matrix3d rotDeg(const Eigen::Vector3d& u, double a_deg) {
  return rotationAboutAxis(u, degToRad(a_deg));
}

}  // namespace

AnkleModel::AnkleModel(const Anthropometry& a) : m_anthropometry(a) {
  const double H = a.height_mm;
  const double d_m = kneeAnkleHalfDistance_mm();
  const double z_p = platformHeight_mm();
  const double r_p = platformRadius_mm();
  const double ae = 2.0 * geometry::kPi / 3.0;

  const Eigen::Vector3d vTC = rotDeg(Eigen::Vector3d::UnitZ(), a.tc_about_z_deg) *
                              rotDeg(Eigen::Vector3d::UnitX(), a.tc_about_x_deg) *
                              Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d vST = rotDeg(Eigen::Vector3d::UnitZ(), a.st_about_z_deg) *
                              rotDeg(Eigen::Vector3d::UnitY(), a.st_about_y_deg) *
                              Eigen::Vector3d::UnitX();

  m_P0 = Eigen::Vector3d::Zero();
  m_platform0.A = {r_p, 0.0, z_p};
  m_platform0.B = {r_p * std::cos(ae), r_p * std::sin(ae), z_p};
  m_platform0.C = {r_p * std::cos(-ae), r_p * std::sin(-ae), z_p};
  m_platform0.PM = (m_platform0.A + m_platform0.B + m_platform0.C) / 3.0;

  m_r1 = {0.0, 0.0, -d_m};
  const double ap = 0.039 * H;  // ankle–foot height
  const double lp = 0.152 * H;  // foot length
  m_M1 = m_r1 - ap * a.R * vTC;
  m_M2 = m_r1 + ap * (1.0 - a.R) * vTC;

  const double beta = degToRad(a.st_about_y_deg);
  m_r2 = a.Q_mm * Eigen::Vector3d(-std::cos(beta), 0.0, -std::sin(beta)) + m_r1;
  m_N1 = m_r2 + 0.6 * lp * a.R * vST;
  m_N2 = m_r2 - 0.3 * lp * a.R * vST;

  const Eigen::Vector3d w1 = (m_M1 - m_M2).normalized();
  const Eigen::Vector3d w2 = (m_N1 - m_N2).normalized();
  m_xi1 = Twist::revolute(geometry::Line{m_r1, w1});
  m_xi2 = Twist::revolute(geometry::Line{m_r2, w2});
}

double AnkleModel::kneeAnkleHalfDistance_mm() const {
  return (0.285 - 0.039) * m_anthropometry.height_mm / 2.0;
}

double AnkleModel::platformRadius_mm() const {
  return 0.055 * m_anthropometry.height_mm * 2.0 / 3.0;
}

double AnkleModel::platformHeight_mm() const {
  return -(kneeAnkleHalfDistance_mm() + 0.039 * m_anthropometry.height_mm);
}

Eigen::Isometry3d AnkleModel::motion(double theta1_deg, double theta2_deg) const {
  return m_xi1.exp(degToRad(theta1_deg)) * m_xi2.exp(degToRad(theta2_deg));
}

PlatformPoints AnkleModel::platformAt(double theta1_deg, double theta2_deg) const {
  const Eigen::Isometry3d g = motion(theta1_deg, theta2_deg);
  return PlatformPoints{g * m_platform0.A, g * m_platform0.B, g * m_platform0.C,
                        g * m_platform0.PM};
}

geometry::Line AnkleModel::tcAxis() const { return withSagittalPoint(m_xi1.axis()); }

geometry::Line AnkleModel::stAxisAt(double theta1_deg) const {
  const Twist moved = transformed(m_xi1.exp(degToRad(theta1_deg)), m_xi2);
  return withSagittalPoint(moved.axis());
}

geometry::Line withSagittalPoint(const geometry::Line& line) {
  if (auto p = line.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-9))
    return geometry::Line{*p, line.direction};
  return geometry::Line{line.closestPointTo(Eigen::Vector3d::Zero()), line.direction};
}

}  // namespace turmell::kinematics
