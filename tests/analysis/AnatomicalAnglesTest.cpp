// The anatomical axis angles: the exact inverse of the parametrisation `turmell-cli fk
// --anthropometry` uses, the sign rule for lines, mirroring of left ankles, the registration
// frame, fk → fit round trips on simulated sessions, and the delta-method intervals' coverage
// by a seeded Monte-Carlo (bounded: 40 fits).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "FiniteDifference.h"
#include "turmell/analysis/AnatomicalAngles.h"
#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/Simulator.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"

namespace turmell::analysis {
namespace {

using geometry::degToRad;

constexpr double kExact = 1e-9;

struct Keys {
  double tcX, tcZ, stY, stZ;
};

Keys keysOf(const kinematics::Anthropometry& a) {
  return {a.tc_about_x_deg, a.tc_about_z_deg, a.st_about_y_deg, a.st_about_z_deg};
}

kinematics::Anthropometry withAngles(Keys k) {
  kinematics::Anthropometry a;
  a.tc_about_x_deg = k.tcX;
  a.tc_about_z_deg = k.tcZ;
  a.st_about_y_deg = k.stY;
  a.st_about_z_deg = k.stZ;
  return a;
}

Eigen::Vector3d mirrored(const Eigen::Vector3d& v) { return {v.x(), -v.y(), v.z()}; }

TEST(AnatomicalAngles, ForwardFunctionsAreTheVectorsTheAnkleModelIsBuiltFrom) {
  // The model's ω1 = (M1 − M2)/‖·‖ is −vTC (M1 = r1 − ap·R·vTC), ω2 = (N1 − N2)/‖·‖ is +vST.
  const kinematics::Anthropometry a = withAngles({72.0, 9.0, 33.0, 17.0});
  const kinematics::AnkleModel m(a);
  EXPECT_LT((m.tcTwist().omega + tcDirectionFromAngles(72.0, 9.0)).norm(), kExact);
  EXPECT_LT((m.stTwist().omega - stDirectionFromAngles(33.0, 17.0)).norm(), kExact);
}

TEST(AnatomicalAngles, DefaultAnthropometryHasTheSignsOfTheRule) {
  // Defaults 80/−6/41/23: vTC = (−0.103, −0.979, 0.174) has y < 0 and vST = (0.695, 0.295,
  // −0.656) x > 0, so the rule picks Listing 1's own vectors; the model's ω1 (y > 0) is flipped.
  const kinematics::AnkleModel m;
  EXPECT_GT(m.tcTwist().omega.y(), 0.0);
  EXPECT_LT(tcDirectionFromAngles(80.0, -6.0).y(), 0.0);
  EXPECT_GT(stDirectionFromAngles(41.0, 23.0).x(), 0.0);
  const AxisAnglePair tc = tcAnglesOf(m.tcTwist().omega);
  const AxisAnglePair st = stAnglesOf(m.stTwist().omega);
  EXPECT_NEAR(tc.first_deg, 80.0, kExact);
  EXPECT_NEAR(tc.second_deg, -6.0, kExact);
  EXPECT_NEAR(st.first_deg, 41.0, kExact);
  EXPECT_NEAR(st.second_deg, 23.0, kExact);
}

TEST(AnatomicalAngles, InvertsTheAnkleModelExactlyOverAGridOfAnthropometries) {
  int checked = 0;
  for (double x = 5.0; x < 180.0; x += 15.0) {
    for (double z = -85.0; z < 90.0; z += 17.0) {
      // The ST pair runs over its own range alongside.
      const double y = -85.0 + std::fmod(x + 3.0 * z + 400.0, 170.0);
      const double sz = -85.0 + std::fmod(2.0 * x - z + 400.0, 170.0);
      const kinematics::AnkleModel m(withAngles({x, z, y, sz}));
      for (const Eigen::Vector3d& s : {m.tcTwist().omega, Eigen::Vector3d(-m.tcTwist().omega)}) {
        const AxisAnglePair tc = tcAnglesOf(s);
        EXPECT_NEAR(tc.first_deg, x, kExact) << x << " " << z;
        EXPECT_NEAR(tc.second_deg, z, kExact) << x << " " << z;
      }
      for (const Eigen::Vector3d& s : {m.stTwist().omega, Eigen::Vector3d(-m.stTwist().omega)}) {
        const AxisAnglePair st = stAnglesOf(s);
        EXPECT_NEAR(st.first_deg, y, kExact) << y << " " << sz;
        EXPECT_NEAR(st.second_deg, sz, kExact) << y << " " << sz;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12 * 11);
}

TEST(AnatomicalAngles, AnglesOutsideTheRangeComeBackAsTheSameLine) {
  // Rx(−a)ẑ is the line of Rx(180° − a)ẑ: the representative, not the input, comes back.
  const AxisAnglePair tc = tcAnglesOf(tcDirectionFromAngles(-80.0, -6.0));
  EXPECT_NEAR(tc.first_deg, 100.0, kExact);
  EXPECT_NEAR(tc.second_deg, -6.0, kExact);
  const Eigen::Vector3d back = tcDirectionFromAngles(tc.first_deg, tc.second_deg);
  EXPECT_NEAR(std::abs(back.dot(tcDirectionFromAngles(-80.0, -6.0))), 1.0, kExact);
}

TEST(AnatomicalAngles, DeltaMethodMatchesFiniteDifferences) {
  const Eigen::Vector3d w = stDirectionFromAngles(38.0, 27.0);
  Eigen::Matrix<double, 3, 2> B;
  const Eigen::Vector3d t1 = w.unitOrthogonal();
  B << t1, w.cross(t1);
  Eigen::Matrix2d S;
  S << 4e-4, 1e-4, 1e-4, 2e-4;
  const double yaw = degToRad(14.0);
  AnatomicalFrame frame;
  frame.R_anatomical_base = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (bool tc : {true, false}) {
    for (AnkleSide side : {AnkleSide::Right, AnkleSide::Left}) {
      AnatomicalOptions o{side, frame};
      const auto [first, second] = axisAngles(w, B, S, tc, o);
      // The two angles (rad) of the direction stepped by u in the tangent basis B.
      const Eigen::Matrix2d J = test::centralDifferenceJacobianAtZero(
          [&](const Eigen::VectorXd& u) {
            const auto [a1, a2] = axisAngles((w + B * u).normalized(), B, S, tc, o);
            return Eigen::VectorXd(Eigen::Vector2d(degToRad(a1.value_deg), degToRad(a2.value_deg)));
          },
          2, 1e-6);
      const Eigen::Matrix2d V = J * S * J.transpose();
      EXPECT_NEAR(first.ci95_deg, 1.96 * geometry::radToDeg(std::sqrt(V(0, 0))), 1e-6);
      EXPECT_NEAR(second.ci95_deg, 1.96 * geometry::radToDeg(std::sqrt(V(1, 1))), 1e-6);
    }
  }
}

TEST(AnatomicalAngles, LeftAnkleThatMirrorsARightOneGivesTheSameFourNumbers) {
  const Eigen::Vector3d tc = tcDirectionFromAngles(78.0, -4.0);
  const Eigen::Vector3d st = stDirectionFromAngles(44.0, 20.0);
  const Eigen::Matrix<double, 3, 2> none = Eigen::Matrix<double, 3, 2>::Constant(std::nan(""));
  const AnatomicalOptions left{AnkleSide::Left, std::nullopt};
  const auto r1 = axisAngles(tc, none, Eigen::Matrix2d::Zero(), true);
  const auto l1 = axisAngles(mirrored(tc), none, Eigen::Matrix2d::Zero(), true, left);
  const auto r2 = axisAngles(st, none, Eigen::Matrix2d::Zero(), false);
  const auto l2 = axisAngles(mirrored(st), none, Eigen::Matrix2d::Zero(), false, left);
  EXPECT_NEAR(l1.first.value_deg, r1.first.value_deg, kExact);
  EXPECT_NEAR(l1.second.value_deg, r1.second.value_deg, kExact);
  EXPECT_NEAR(l2.first.value_deg, r2.first.value_deg, kExact);
  EXPECT_NEAR(l2.second.value_deg, r2.second.value_deg, kExact);
  // Read unmirrored, the left ankle's deviations change sign.
  const auto raw = axisAngles(mirrored(st), none, Eigen::Matrix2d::Zero(), false);
  EXPECT_NEAR(raw.second.value_deg, -20.0, kExact);
  EXPECT_TRUE(std::isnan(raw.second.ci95_deg));
}

TEST(AnatomicalFrame, IsTheBaseFrameForAFootSquareInTheDevice) {
  const auto f = anatomicalFrame({0.0, -35.0, -60.0}, {0.0, 35.0, -70.0}, AnkleSide::Right);
  ASSERT_TRUE(f);
  EXPECT_LT((f->R_anatomical_base - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((f->origin_base_mm - Eigen::Vector3d(0.0, 0.0, -65.0)).norm(), 1e-12);
  // A left ankle in the same place, mirrored: MMP on +y. Its frame is the base frame too, so
  // that the mirroring that follows is a pure y → −y.
  const auto l = anatomicalFrame({0.0, 35.0, -60.0}, {0.0, -35.0, -70.0}, AnkleSide::Left);
  ASSERT_TRUE(l);
  EXPECT_LT((l->R_anatomical_base - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(AnatomicalFrame, RefusesMalleoliOnTheShankLine) {
  EXPECT_FALSE(anatomicalFrame({0.0, 0.0, -60.0}, {0.0, 0.0, -60.0}, AnkleSide::Right));
  EXPECT_FALSE(anatomicalFrame({0.0, 0.0, -60.0}, {0.0, 0.0, -90.0}, AnkleSide::Right));
  EXPECT_FALSE(anatomicalFrame({0.0, -35.0, -60.0}, {0.0, 35.0, -70.0}, AnkleSide::Right,
                               Eigen::Vector3d::Zero()));
}

TEST(AnatomicalFrame, UndoesAFootTurnedAboutTheShank) {
  const Eigen::Vector3d mmp(6.0, -34.0, -60.0), mlp(-4.0, 36.0, -72.0);
  const Eigen::Vector3d tc = tcDirectionFromAngles(80.0, -6.0);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(degToRad(17.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto f0 = anatomicalFrame(mmp, mlp, AnkleSide::Right);
  const auto f1 = anatomicalFrame(turn * mmp, turn * mlp, AnkleSide::Right);
  ASSERT_TRUE(f0 && f1);
  const Eigen::Matrix<double, 3, 2> none = Eigen::Matrix<double, 3, 2>::Constant(std::nan(""));
  const auto a0 = axisAngles(tc, none, Eigen::Matrix2d::Zero(), true, {AnkleSide::Right, f0});
  const auto a1 =
      axisAngles(turn * tc, none, Eigen::Matrix2d::Zero(), true, {AnkleSide::Right, f1});
  EXPECT_NEAR(a1.first.value_deg, a0.first.value_deg, kExact);
  EXPECT_NEAR(a1.second.value_deg, a0.second.value_deg, kExact);
  // In the device frame the turn shows as a change of the transverse deviation.
  const auto d1 = axisAngles(turn * tc, none, Eigen::Matrix2d::Zero(), true);
  EXPECT_NEAR(d1.second.value_deg, -6.0 + 17.0, kExact);
}

TEST(AnatomicalAngles, ReferenceTableHoldsThePapersMeansWithoutInventedSpreads) {
  const auto table = publishedAxisAngles();
  ASSERT_EQ(table.size(), 4u);
  const Keys paper = keysOf(kinematics::Anthropometry{});  // Listing 1's defaults
  const double means[4] = {paper.tcX, paper.tcZ, paper.stY, paper.stZ};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(table[k].mean_deg, means[k]);
    EXPECT_FALSE(table[k].spread_deg.has_value());
    EXPECT_NE(std::string(table[k].source).find("mean only"), std::string::npos);
  }
}

// --- fk → fit on simulated sessions -------------------------------------------------------

std::vector<LabelledPose> mirroredPoses(std::vector<LabelledPose> poses) {
  for (LabelledPose& p : poses) {
    for (Eigen::Vector3d* v : {&p.points.A, &p.points.B, &p.points.C, &p.points.PM})
      *v = mirrored(*v);
  }
  return poses;
}

// Estimate within 4.5 σ of the truth (4.5 σ = 2.3 × the 95 % half-width): a failure means a
// wrong angle, not bad luck.
void expectCovers(const AngleValue& v, double truth, const char* what) {
  ASSERT_TRUE(std::isfinite(v.value_deg)) << what;
  ASSERT_TRUE(std::isfinite(v.ci95_deg)) << what;
  EXPECT_GT(v.ci95_deg, 0.0) << what;
  EXPECT_LT(v.ci95_deg, 10.0) << what;
  EXPECT_NEAR(v.value_deg, truth, 2.3 * v.ci95_deg + 1e-6) << what << " ±" << v.ci95_deg;
}

void expectKeys(const AnatomicalAngles& a, const Keys& k) {
  expectCovers(a.tcAboutX, k.tcX, "tc_about_x_deg");
  expectCovers(a.tcAboutZ, k.tcZ, "tc_about_z_deg");
  expectCovers(a.stAboutY, k.stY, "st_about_y_deg");
  expectCovers(a.stAboutZ, k.stZ, "st_about_z_deg");
}

class AnatomicalRoundTrip : public ::testing::TestWithParam<Keys> {};

TEST_P(AnatomicalRoundTrip, FitOfBothSidesGivesTheAnthropometryBack) {
  for (FitMethod method : {FitMethod::Poe, FitMethod::Circles}) {
    SCOPED_TRACE(fitMethodName(method).toStdString());
    SimulationOptions o;
    o.anthropometry = withAngles(GetParam());
    o.seed = 77;
    // The circle method assumes one axis per trial: without coupled motion it is unbiased.
    if (method == FitMethod::Circles) o.coupling_deg = 0.0;
    const Simulation sim = simulateTrials(o);
    FitOptions fo;
    fo.method = method;
    // The circles' bootstrap puts the ST sagittal point at ±13–19 mm here, beyond the 10 mm
    // rule; the angles use the direction only (within ±6°), so the point limit is relaxed.
    if (method == FitMethod::Circles) fo.maxPointCi95_mm = 30.0;
    // Their ST direction interval (±5.7–5.9°) also leaves more than a 1-in-10 000 chance of an
    // error beyond 10°, which the rule refuses; the round trip checks the angles, not the rule.
    if (method == FitMethod::Circles) fo.maxDirectionError_deg = 20.0;
    const FitResult right = fitAnkleAxes(sim.poses, fo);
    ASSERT_TRUE(right.ok()) << right.message.toStdString();
    ASSERT_TRUE(right.st.identifiable)
        << right.st.reason.toStdString() << " " << right.st.directionCi95_deg;
    const AnatomicalAngles r = anatomicalAngles(right);
    EXPECT_EQ(r.frame, AngleFrame::Device);
    expectKeys(r, GetParam());

    // The left ankle that is this one's mirror image: the same four numbers.
    const FitResult left = fitAnkleAxes(mirroredPoses(sim.poses), fo);
    ASSERT_TRUE(left.ok()) << left.message.toStdString();
    const AnatomicalAngles l = anatomicalAngles(left, {AnkleSide::Left, std::nullopt});
    EXPECT_EQ(l.side, AnkleSide::Left);
    expectKeys(l, GetParam());
    const std::array<std::pair<AngleValue, AngleValue>, 4> pairs{{{l.tcAboutX, r.tcAboutX},
                                                                  {l.tcAboutZ, r.tcAboutZ},
                                                                  {l.stAboutY, r.stAboutY},
                                                                  {l.stAboutZ, r.stAboutZ}}};
    for (const auto& [lv, rv] : pairs) EXPECT_NEAR(lv.value_deg, rv.value_deg, rv.ci95_deg);
    // Read as a right ankle, the mirror image is not the same ankle.
    EXPECT_GT(std::abs(anatomicalAngles(left).stAboutZ.value_deg - r.stAboutZ.value_deg), 20.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Anthropometries, AnatomicalRoundTrip,
                         ::testing::Values(Keys{80.0, -6.0, 41.0, 23.0},
                                           Keys{72.0, 4.0, 34.0, 14.0},
                                           Keys{86.0, -13.0, 49.0, 31.0}));

TEST(AnatomicalAngles, RegistrationFrameFollowsAFootTurnedInTheDevice) {
  SimulationOptions o;
  o.seed = 91;
  const Simulation sim = simulateTrials(o);
  const Eigen::Isometry3d place = simulationPlacement(o);
  const kinematics::AnkleModel model(o.anthropometry);
  const kinematics::Anthropometry& an = o.anthropometry;
  // The malleoli that eqs. 42–43 map onto the model's M1, M2.
  const Eigen::Vector3d mlp = place * (model.M1() + Eigen::Vector3d(an.L_mm, 0.0, an.K_mm));
  const Eigen::Vector3d mmp = place * (model.M2() + Eigen::Vector3d(-an.P_mm, 0.0, an.O_mm));
  const Eigen::Isometry3d turn(Eigen::AngleAxisd(degToRad(12.0), Eigen::Vector3d::UnitZ()));
  std::vector<LabelledPose> turned = sim.poses;
  for (LabelledPose& p : turned) {
    for (Eigen::Vector3d* v : {&p.points.A, &p.points.B, &p.points.C, &p.points.PM}) *v = turn * *v;
  }
  FitOptions fo;
  fo.tcReference = turn.linear() * fo.tcReference;
  fo.stReference = turn.linear() * fo.stReference;
  const FitResult fit = fitAnkleAxes(turned, fo);
  ASSERT_TRUE(fit.ok());
  const auto frame = anatomicalFrame(turn * mmp, turn * mlp, AnkleSide::Right);
  ASSERT_TRUE(frame);
  const AnatomicalAngles a = anatomicalAngles(fit, {AnkleSide::Right, frame});
  EXPECT_EQ(a.frame, AngleFrame::Registration);
  // The truth, read independently in the unturned set-up's own registration frame.
  const auto frame0 = anatomicalFrame(mmp, mlp, AnkleSide::Right);
  const Eigen::Vector3d tc0 = frame0->R_anatomical_base * sim.truth.tc.direction;
  const Eigen::Vector3d st0 = frame0->R_anatomical_base * sim.truth.st.direction;
  expectKeys(a, {tcAnglesOf(tc0).first_deg, tcAnglesOf(tc0).second_deg, stAnglesOf(st0).first_deg,
                 stAnglesOf(st0).second_deg});
  // The device frame sees the turn.
  const AngleValue device = anatomicalAngles(fit).tcAboutZ;
  EXPECT_NEAR(device.value_deg, -6.0 + 12.0, 2.3 * device.ci95_deg);
}

TEST(AnatomicalAngles, WithheldAxisHasNoAngles) {
  SimulationOptions o;
  o.inversion_deg = 1.5;  // next to no inversion: the ST axis cannot be identified
  o.eversion_deg = 1.5;
  o.coupling_deg = 0.5;
  const FitResult fit = fitAnkleAxes(simulateTrials(o).poses);
  ASSERT_TRUE(fit.ok());
  ASSERT_FALSE(fit.st.identifiable);
  const AnatomicalAngles a = anatomicalAngles(fit);
  EXPECT_TRUE(std::isnan(a.stAboutY.value_deg));
  EXPECT_TRUE(std::isnan(a.stAboutZ.value_deg));
  EXPECT_TRUE(std::isnan(a.stAboutZ.ci95_deg));
  EXPECT_EQ(std::isfinite(a.tcAboutX.value_deg), fit.tc.identifiable);
}

TEST(AnatomicalAngles, TangentBasisIsOrthonormalAndNormalToTheDirection) {
  for (FitMethod method : {FitMethod::Poe, FitMethod::Circles}) {
    FitOptions fo;
    fo.method = method;
    const FitResult fit = fitAnkleAxes(simulateTrials({}).poses, fo);
    ASSERT_TRUE(fit.ok());
    for (const AxisEstimate* a : {&fit.tc, &fit.st}) {
      const Eigen::Matrix<double, 3, 2>& B = a->directionTangentBasis;
      ASSERT_TRUE(B.allFinite());
      EXPECT_LT((B.transpose() * B - Eigen::Matrix2d::Identity()).norm(), 1e-9);
      EXPECT_LT((B.transpose() * a->line.direction).norm(), 1e-9);
    }
  }
}

// Coverage of the 95 % intervals by Monte-Carlo: 40 seeded sessions at the baseline noise and
// coupling (PoE fit). With 40 runs a true 95 % coverage gives at least 34/40 with probability
// 0.99 (binomial); the counts are printed for docs/axis-estimation.md.
TEST(AnatomicalAngles, IntervalsCoverTheTruthInMonteCarlo) {
  constexpr int kRuns = 40;
  SimulationOptions o;
  o.anthropometry = withAngles({76.0, -9.0, 44.0, 19.0});
  const Keys truth = keysOf(o.anthropometry);
  std::array<int, 4> covered{};
  std::array<double, 4> width{};
  for (int run = 0; run < kRuns; ++run) {
    o.seed = 5000 + static_cast<std::uint64_t>(run);
    const bool left = run % 2 == 1;  // half the sessions as mirrored left ankles
    const Simulation sim = simulateTrials(o);
    const FitResult fit = fitAnkleAxes(left ? mirroredPoses(sim.poses) : sim.poses);
    ASSERT_TRUE(fit.ok());
    const AnatomicalAngles a =
        anatomicalAngles(fit, {left ? AnkleSide::Left : AnkleSide::Right, std::nullopt});
    const std::array<AngleValue, 4> v{a.tcAboutX, a.tcAboutZ, a.stAboutY, a.stAboutZ};
    const std::array<double, 4> t{truth.tcX, truth.tcZ, truth.stY, truth.stZ};
    for (std::size_t k = 0; k < 4; ++k) {
      ASSERT_TRUE(std::isfinite(v[k].ci95_deg));
      covered[k] += std::abs(v[k].value_deg - t[k]) <= v[k].ci95_deg;
      width[k] += v[k].ci95_deg / kRuns;
    }
  }
  std::printf(
      "[ coverage ] tc_about_x %d/%d (mean ±%.3f°), tc_about_z %d/%d (±%.3f°), st_about_y "
      "%d/%d (±%.3f°), st_about_z %d/%d (±%.3f°)\n",
      covered[0], kRuns, width[0], covered[1], kRuns, width[1], covered[2], kRuns, width[2],
      covered[3], kRuns, width[3]);
  for (int c : covered) {
    EXPECT_GE(c, 34);
    EXPECT_LE(c, kRuns);
  }
}

}  // namespace
}  // namespace turmell::analysis
