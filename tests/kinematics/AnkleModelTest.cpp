#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "EigenMatchers.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"

namespace turmell::kinematics {
namespace {

using test::IsNear;
using test::IsRotation;

constexpr double kTol = 1e-6;  // mm

// Listing 2 (the Asymptote file) prints the points the SageMath Listing 1 computes with the
// default anthropometry. See tests/data/README.md.
TEST(AnkleModel, ReproducesListing2Points) {
  const AnkleModel model;
  const PlatformPoints& p0 = model.neutralPlatform();
  EXPECT_THAT(model.P0(), IsNear(Eigen::Vector3d(0, 0, 0), 0.0));
  EXPECT_THAT(p0.A, IsNear(Eigen::Vector3d(64.166666666667, 0.0, -283.5), kTol));
  EXPECT_THAT(p0.B, IsNear(Eigen::Vector3d(-32.0833333333333, 55.5699634095015, -283.5), kTol));
  EXPECT_THAT(p0.C, IsNear(Eigen::Vector3d(-32.0833333333333, -55.5699634095015, -283.5), kTol));
  EXPECT_THAT(p0.PM, IsNear(Eigen::Vector3d(0.0, 0.0, -283.5), kTol));
  EXPECT_THAT(model.r1(), IsNear(Eigen::Vector3d(0.0, 0.0, -215.25), kTol));
  EXPECT_THAT(model.r2(), IsNear(Eigen::Vector3d(-3.77354790111386, 0.0, -218.530295144953), kTol));
  EXPECT_THAT(model.N1(),
              IsNear(Eigen::Vector3d(56.0996689565118, 25.4146727215185, -275.072086499470), kTol));
  EXPECT_THAT(model.M1(),
              IsNear(Eigen::Vector3d(3.79386995439788, 36.0962614380663, -221.649803587915), kTol));
  EXPECT_THAT(
      model.M2(),
      IsNear(Eigen::Vector3d(-3.23181514633894, -30.7486671509453, -209.798315462147), kTol));
}

// Listing 2's closed-form pm(t), t = (θ1, θ2) in degrees, as printed. The text of the paper lost
// part of the x component at a line break: its cos θ1 and cos θ2 terms and the sign of the
// sin(θ1 + θ2) term (read as minus: the only sign consistent with the other printed terms). So x
// is checked through its parts that are odd in θ1 and in θ2, in which the two lost terms cancel,
// and at t = 0. See tests/data/README.md.
struct ClosedFormPm {
  static double term(const double* c, double a, double b) {
    return c[0] * std::cos(a + b) + c[1] * std::cos(-a + b) + c[2] * std::cos(a) +
           c[3] * std::cos(b) + c[4] * std::sin(a + b) + c[5] * std::sin(-a + b) +
           c[6] * std::sin(a) + c[7] * std::sin(b) + c[8];
  }
  // cos θ1 and cos θ2 coefficients of x are unknown; set to 0 (they cancel in the odd parts).
  static constexpr double x[9] = {-16.48474746562729,
                                  -10.166838471101048,
                                  0.0,
                                  0.0,
                                  -30.07656063465307,
                                  6.799869652374312,
                                  -29.968498301984226,
                                  4.11787048538047,
                                  2.227536436860234};
  static constexpr double y[9] = {-3.5988642455907733, -0.1574203300851842, -7.851215460082017,
                                  -9.586093459590682,  5.9580368183586465,  -2.4772749693983664,
                                  -1.4096266870201895, 39.17892057319622,   21.193593495348665};
  static constexpr double z[9] = {-30.070693601917178, -6.914891650849512, -29.206425431552418,
                                  1.6995974893975312,  15.774905204951304, -9.941327559108188,
                                  -25.716232764059498, -6.946353624049991, -219.00758680507846};
  static Eigen::Vector3d at(double t1_deg, double t2_deg) {
    const double a = geometry::degToRad(t1_deg), b = geometry::degToRad(t2_deg);
    return {term(x, a, b), term(y, a, b), term(z, a, b)};
  }
};

TEST(AnkleModel, ReproducesListing2ClosedFormPm) {
  const AnkleModel model;
  const double angles[][2] = {{0, 0},   {10, 10},   {5, 5},    {-15, 15}, {15, -15},
                              {-8, -6}, {4, 7},     {-26, 28}, {21, -15}, {90, 0},
                              {0, 90},  {-180, 45}, {33, -71}, {12.5, 3}, {-0.5, 0.25}};
  for (const auto& t : angles) {
    SCOPED_TRACE(testing::Message() << "theta = (" << t[0] << ", " << t[1] << ")");
    const Eigen::Vector3d pm = model.platformAt(t[0], t[1]).PM;
    const Eigen::Vector3d ref = ClosedFormPm::at(t[0], t[1]);
    EXPECT_NEAR(pm.y(), ref.y(), kTol);
    EXPECT_NEAR(pm.z(), ref.z(), kTol);
    // Odd part in θ1 and odd part in θ2 of x.
    const auto x = [&](double a, double b) { return model.platformAt(a, b).PM.x(); };
    const auto xr = [&](double a, double b) { return ClosedFormPm::at(a, b).x(); };
    EXPECT_NEAR(x(t[0], t[1]) - x(-t[0], t[1]), xr(t[0], t[1]) - xr(-t[0], t[1]), kTol);
    EXPECT_NEAR(x(t[0], t[1]) - x(t[0], -t[1]), xr(t[0], t[1]) - xr(t[0], -t[1]), kTol);
  }
  EXPECT_NEAR(model.platformAt(0, 0).PM.x(), 0.0, kTol);
}

TEST(AnkleModel, NeutralPoseIsTheIdentity) {
  const AnkleModel model;
  EXPECT_THAT(model.motion(0.0, 0.0).matrix(), IsNear(Eigen::Matrix4d::Identity(), 0.0));
  const PlatformPoints p = model.platformAt(0.0, 0.0);
  EXPECT_THAT(p.A, IsNear(model.neutralPlatform().A, 0.0));
  EXPECT_THAT(p.C, IsNear(model.neutralPlatform().C, 0.0));
}

TEST(AnkleModel, AxisDirectionsFollowListing1) {
  const AnkleModel model;
  EXPECT_THAT(model.tcTwist().omega,
              IsNear(Eigen::Vector3d((model.M1() - model.M2()).normalized()), 1e-12));
  EXPECT_THAT(model.stTwist().omega,
              IsNear(Eigen::Vector3d((model.N1() - model.N2()).normalized()), 1e-12));
  // ω1 is ẑ rotated +80° about x then −6° about z, with the sign Listing 1 gives it (M1 − M2).
  const double c80 = std::cos(geometry::degToRad(80.0)), s80 = std::sin(geometry::degToRad(80.0));
  const double c6 = std::cos(geometry::degToRad(-6.0)), s6 = std::sin(geometry::degToRad(-6.0));
  const Eigen::Vector3d vTC(-s6 * -s80, c6 * -s80, c80);
  EXPECT_THAT(model.tcTwist().omega, IsNear(Eigen::Vector3d(-vTC), 1e-12));
  EXPECT_NEAR((model.r2() - model.r1()).norm(), 5.0, 1e-12);  // eq. 2: ‖r1 − r2‖ = Q
}

TEST(AnkleModel, MotionIsRigidAtRandomAngles) {
  const AnkleModel model;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> angle(-60.0, 60.0);
  const PlatformPoints p0 = model.neutralPlatform();
  for (int i = 0; i < 200; ++i) {
    const double a = angle(rng), b = angle(rng);
    EXPECT_THAT(model.motion(a, b).linear(), IsRotation(1e-12));
    const PlatformPoints p = model.platformAt(a, b);
    EXPECT_NEAR((p.A - p.B).norm(), (p0.A - p0.B).norm(), 1e-9);
    EXPECT_NEAR((p.B - p.C).norm(), (p0.B - p0.C).norm(), 1e-9);
    EXPECT_NEAR((p.C - p.A).norm(), (p0.C - p0.A).norm(), 1e-9);
    EXPECT_THAT(p.PM, IsNear(Eigen::Vector3d((p.A + p.B + p.C) / 3.0), 1e-9));
  }
}

TEST(AnkleModel, PointsOnEachAxisStayPut) {
  const AnkleModel model;
  // A point on the TC axis does not move under θ1; a point on the ST axis not under θ2.
  for (double s : {-40.0, 0.0, 25.0}) {
    const Eigen::Vector3d onTc = model.r1() + s * model.tcTwist().omega;
    EXPECT_THAT(model.motion(17.0, 0.0) * onTc, IsNear(onTc, 1e-9));
    const Eigen::Vector3d onSt = model.r2() + s * model.stTwist().omega;
    EXPECT_THAT(model.motion(0.0, -23.0) * onSt, IsNear(onSt, 1e-9));
  }
  // And M1, M2 (on the TC axis) stay put under θ1 whatever θ2 was before it.
  EXPECT_THAT(model.motion(30.0, 0.0) * model.M1(), IsNear(model.M1(), 1e-9));
  EXPECT_THAT(model.motion(30.0, 0.0) * model.M2(), IsNear(model.M2(), 1e-9));
}

TEST(AnkleModel, StAxisIsCarriedByTheTalocruralRotation) {
  const AnkleModel model;
  const double t1 = 12.0;
  const geometry::Line st = model.stAxisAt(t1);
  EXPECT_NEAR(st.point_mm.y(), 0.0, 1e-9);
  // Moving N1 and N2 by the TC rotation puts them on the reported line.
  const Eigen::Isometry3d g1 = model.motion(t1, 0.0);
  EXPECT_NEAR(st.distanceTo(g1 * model.N1()), 0.0, 1e-9);
  EXPECT_NEAR(st.distanceTo(g1 * model.N2()), 0.0, 1e-9);
  // At θ1 = 0 the axes pass through r1 and r2.
  EXPECT_THAT(model.tcAxis().point_mm, IsNear(model.r1(), 1e-9));
  EXPECT_THAT(model.stAxisAt(0.0).point_mm, IsNear(model.r2(), 1e-9));
}

TEST(AnkleModel, PluckerCoordinatesAreConsistent) {
  const AnkleModel model;
  const auto l = model.tcAxis().plucker();
  EXPECT_NEAR(l.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(l.direction.dot(l.moment_mm), 0.0, 1e-9);  // Plücker condition ω·m = 0
  // Any point of the line gives the same moment.
  const Eigen::Vector3d other = model.r1() + 33.0 * l.direction;
  EXPECT_THAT(Eigen::Vector3d(other.cross(l.direction)), IsNear(l.moment_mm, 1e-9));
}

TEST(AnkleModel, TallerPatientScalesTheModel) {
  Anthropometry a;
  a.height_mm = 1900.0;
  const AnkleModel model(a);
  EXPECT_NEAR(model.neutralPlatform().A.z(), -(0.285 - 0.039) * 1900.0 / 2 - 0.039 * 1900.0, 1e-9);
  EXPECT_NEAR(model.platformRadius_mm(), 0.055 * 1900.0 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(model.r1().z(), -(0.285 - 0.039) * 1900.0 / 2.0, 1e-12);
}

}  // namespace
}  // namespace turmell::kinematics
