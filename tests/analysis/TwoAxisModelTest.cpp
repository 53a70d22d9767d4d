#include <gtest/gtest.h>

#include "EigenMatchers.h"
#include "FiniteDifference.h"
#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/Simulator.h"
#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"

namespace turmell::analysis {
namespace {

using test::IsNear;

TwoAxisModel truth() { return simulateTrials(SimulationOptions{}).truth; }

TEST(TwoAxisModel, MatchesTheAnkleModelItWasBuiltFrom) {
  const kinematics::AnkleModel ankle;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  T.linear() = kinematics::rotationAboutAxis(Eigen::Vector3d::UnitZ(), 0.2);
  const TwoAxisModel m = TwoAxisModel::fromAnkleModel(ankle, T);
  for (auto [t1, t2] : {std::pair{0.0, 0.0}, {10.0, -5.0}, {-20.0, 12.0}}) {
    const auto a = ankle.platformAt(t1, t2);
    const auto b = m.platformAt(t1, t2);
    EXPECT_THAT(b.A, IsNear((T * a.A).eval(), 1e-9));
    EXPECT_THAT(b.C, IsNear((T * a.C).eval(), 1e-9));
    EXPECT_THAT(b.PM, IsNear((T * a.PM).eval(), 1e-9));
  }
}

TEST(InverseKinematics, RecoversTheAnglesOfExactPoses) {
  const TwoAxisModel m = truth();
  for (auto [t1, t2] :
       {std::pair{0.0, 0.0}, {14.0, -3.0}, {-24.0, 2.5}, {3.0, 19.0}, {-1.0, -9.5}}) {
    const auto ik = inverseKinematics(m, m.platformAt(t1, t2));
    ASSERT_TRUE(ik);
    EXPECT_NEAR(ik->theta1_deg, t1, 1e-7);
    EXPECT_NEAR(ik->theta2_deg, t2, 1e-7);
    EXPECT_NEAR(ik->rms_mm, 0.0, 1e-7);
  }
}

TEST(InverseKinematics, CentreJacobianMatchesFiniteDifferences) {
  const TwoAxisModel m = truth();
  for (auto [t1, t2] : {std::pair{0.0, 0.0}, {10.0, -7.0}}) {
    const Eigen::Matrix<double, 3, 2> J = m.centreJacobian(t1, t2);  // mm per radian
    const Eigen::MatrixXd fd = test::centralDifferenceJacobian(
        [&](const Eigen::VectorXd& theta_rad) {
          return Eigen::VectorXd(
              m.platformAt(geometry::radToDeg(theta_rad[0]), geometry::radToDeg(theta_rad[1])).PM);
        },
        Eigen::Vector2d(geometry::degToRad(t1), geometry::degToRad(t2)), 1e-5);
    const Eigen::Matrix<double, 3, 2> numeric = fd;
    EXPECT_THAT(numeric, IsNear(J, 1e-5));
  }
}

TEST(ScrewAxis, RecoversTheAxisOfARotation) {
  const TwoAxisModel m = truth();
  const auto s = screwAxis(m.motion(12.0, 0.0));
  ASSERT_TRUE(s);
  EXPECT_NEAR(std::abs(s->axis.direction.dot(m.tc.direction)), 1.0, 1e-12);
  EXPECT_NEAR(m.tc.distanceTo(s->axis.point_mm), 0.0, 1e-9);
  EXPECT_NEAR(s->angle_rad, geometry::degToRad(12.0), 1e-12);
  EXPECT_FALSE(screwAxis(Eigen::Isometry3d(Eigen::Translation3d(1.0, 2.0, 3.0))));
}

TEST(MalleolarEstimate, FollowsEquations42To45) {
  kinematics::Anthropometry a;
  const Eigen::Vector3d MLP(3.0, -40.0, -200.0), MMP(-2.0, 35.0, -190.0);
  const auto e = estimateFromMalleoli(MLP, MMP, a);
  ASSERT_TRUE(e);
  EXPECT_THAT(e->M1, IsNear(Eigen::Vector3d(3.0 - a.L_mm, -40.0, -200.0 - a.K_mm), 1e-12));
  EXPECT_THAT(e->M2, IsNear(Eigen::Vector3d(-2.0 + a.P_mm, 35.0, -190.0 - a.O_mm), 1e-12));
  EXPECT_NEAR(e->r1.y(), 0.0, 1e-12);
  EXPECT_NEAR(geometry::Line::throughPoints(e->M1, e->M2).distanceTo(e->r1), 0.0, 1e-9);
  // eq. 45 with Listing 1's angle and sign: Q from r1, below and behind it.
  const double beta = geometry::degToRad(a.st_about_y_deg);
  EXPECT_THAT((e->r2 - e->r1).eval(),
              IsNear(Eigen::Vector3d(-std::cos(beta), 0.0, -std::sin(beta)) * a.Q_mm, 1e-12));
}

// The malleoli that eqs. 42–43 map onto the model's M1 and M2.
std::pair<Eigen::Vector3d, Eigen::Vector3d> malleoliOf(const kinematics::AnkleModel& m,
                                                       const Eigen::Isometry3d& T) {
  const kinematics::Anthropometry& a = m.anthropometry();
  return {T * m.M1() + Eigen::Vector3d(a.L_mm, 0.0, a.K_mm),
          T * m.M2() + Eigen::Vector3d(-a.P_mm, 0.0, a.O_mm)};
}

TEST(MalleolarEstimate, GivesBackTheAxesOfTheModelWhoseMalleoliItSees) {
  const kinematics::AnkleModel ankle;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(4.0, 0.0, -60.0);
  const auto [MLP, MMP] = malleoliOf(ankle, T);
  const auto e = estimateFromMalleoli(MLP, MMP, ankle.anthropometry());
  ASSERT_TRUE(e);
  const geometry::Line tc = kinematics::withSagittalPoint(ankle.tcAxis());
  const geometry::Line st = kinematics::withSagittalPoint(ankle.stAxisAt(0.0));
  EXPECT_THAT(e->r1, IsNear((T * tc.point_mm).eval(), 1e-9));
  EXPECT_THAT(e->r2, IsNear((T * st.point_mm).eval(), 1e-9));
  EXPECT_NEAR(std::abs(e->omega1.dot(tc.direction)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(e->omega2.dot(st.direction)), 1.0, 1e-12);
}

TEST(MalleolarEstimate, TurnsTheSubtalarDirectionWithARotatedFoot) {
  // The foot turned 15° outwards in the device: the registered TC line turns with it, and the
  // ST direction follows (up to a twist about TC, which the malleoli cannot see).
  const kinematics::AnkleModel ankle;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = kinematics::rotationAboutAxis(Eigen::Vector3d::UnitZ(), geometry::degToRad(15.0));
  const auto [MLP, MMP] = malleoliOf(ankle, T);
  const auto e = estimateFromMalleoli(MLP, MMP, ankle.anthropometry());
  ASSERT_TRUE(e);
  const Eigen::Vector3d stTurned = T.linear() * ankle.stAxisAt(0.0).direction;
  const Eigen::Vector3d stUnturned = ankle.stAxisAt(0.0).direction;
  const double turnedError = std::acos(std::min(1.0, std::abs(e->omega2.dot(stTurned))));
  const double unturnedError = std::acos(std::min(1.0, std::abs(e->omega2.dot(stUnturned))));
  EXPECT_LT(geometry::radToDeg(turnedError), 3.0);
  EXPECT_GT(geometry::radToDeg(unturnedError), 10.0);
}

TEST(Radius95, IsTheChiSquareRadiusForIsotropicCovariance) {
  EXPECT_NEAR(radius95(Eigen::Matrix2d::Identity() * 4.0), 2.0 * std::sqrt(5.991464547), 1e-6);
  // Degenerate along one axis: the 1D 95 % half-width 1.96σ.
  Eigen::Matrix2d thin = Eigen::Matrix2d::Zero();
  thin(0, 0) = 9.0;
  thin(1, 1) = 1e-16;
  EXPECT_NEAR(radius95(thin), 3.0 * 1.959964, 0.02);
}

}  // namespace
}  // namespace turmell::analysis
