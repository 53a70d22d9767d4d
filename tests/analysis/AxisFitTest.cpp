#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "EigenMatchers.h"
#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/Simulator.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"

namespace turmell::analysis {
namespace {

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return geometry::radToDeg(
      std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)));
}

Eigen::Vector3d sagittal(const geometry::Line& l) {
  return *l.intersectPlane(Eigen::Vector3d::UnitY(), 0.0);
}

SimulationOptions noiseFree() {
  SimulationOptions o;
  o.noise_mm = 0.0;
  return o;
}

TEST(PoeFit, RecoversKnownAxesFromExactCoupledMotion) {
  const Simulation sim = simulateTrials(noiseFree());
  const FitResult r = fitAnkleAxes(sim.poses);
  ASSERT_TRUE(r.ok()) << r.message.toStdString();
  EXPECT_LT(angleDeg(r.tc.line.direction, sim.truth.tc.direction), 1e-5);
  EXPECT_LT(angleDeg(r.st.line.direction, sim.truth.st.direction), 1e-5);
  EXPECT_LT((r.tc.line.point_mm - sagittal(sim.truth.tc)).norm(), 1e-4);
  EXPECT_LT((r.st.line.point_mm - sagittal(sim.truth.st)).norm(), 1e-4);
  EXPECT_LT(r.rms_mm, 1e-5);
  for (std::size_t i = 0; i < sim.poses.size(); ++i) {
    EXPECT_NEAR(r.angles_deg[i].x(), sim.trueAngles_deg[i].x(), 1e-4) << i;
    EXPECT_NEAR(r.angles_deg[i].y(), sim.trueAngles_deg[i].y(), 1e-4) << i;
  }
  // The simulated extremes (the sweep's samples do not hit the peaks exactly).
  double hi = 0.0, lo = 0.0;
  for (const auto& a : sim.trueAngles_deg) {
    hi = std::max(hi, a.x());
    lo = std::min(lo, a.x());
  }
  EXPECT_NEAR(r.rom.dorsiflexion.value_deg, hi, 1e-4);
  EXPECT_NEAR(r.rom.plantarflexion.value_deg, -lo, 1e-4);
  EXPECT_GT(r.rom.inversion.value_deg, 15.0);
  EXPECT_GT(r.rom.eversion.value_deg, 5.0);
}

TEST(PoeFit, DirectionsFollowTheReferenceHemispheres) {
  const Simulation sim = simulateTrials(SimulationOptions{});
  FitOptions o;
  const FitResult a = fitAnkleAxes(sim.poses, o);
  o.tcReference = -o.tcReference;
  const FitResult b = fitAnkleAxes(sim.poses, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_GT(a.tc.line.direction.y(), 0.0);
  EXPECT_GT(a.st.line.direction.x(), 0.0);
  EXPECT_THAT(b.tc.line.direction, test::IsNear((-a.tc.line.direction).eval(), 1e-7));
  // θ1 changes sign with its axis: dorsi- and plantarflexion swap.
  EXPECT_NEAR(b.rom.dorsiflexion.value_deg, a.rom.plantarflexion.value_deg, 1e-5);
}

TEST(PoeFit, IsReproducibleToTheLastBit) {
  const Simulation sim = simulateTrials(SimulationOptions{});
  const FitResult a = fitAnkleAxes(sim.poses);
  const FitResult b = fitAnkleAxes(sim.poses);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a.tc.line.direction, b.tc.line.direction);
  EXPECT_EQ(a.st.line.point_mm, b.st.line.point_mm);
  EXPECT_EQ(a.tc.directionCi95_deg, b.tc.directionCi95_deg);
  EXPECT_EQ(a.rms_mm, b.rms_mm);
}

TEST(PoeFit, ReportsConfidenceAndIdentifiabilityAtBaselineNoise) {
  const Simulation sim = simulateTrials(SimulationOptions{});
  const FitResult r = fitAnkleAxes(sim.poses);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.solver.covarianceOk);
  for (const AxisEstimate* a : {&r.tc, &r.st}) {
    EXPECT_TRUE(a->identifiable) << a->reason.toStdString();
    EXPECT_TRUE(a->reason.isEmpty());
    EXPECT_GT(a->directionCi95_deg, 0.0);
    EXPECT_LT(a->directionCi95_deg, 10.0);
    EXPECT_GT(a->pointCi95_mm, 0.0);
    EXPECT_NEAR(a->line.point_mm.y(), 0.0, 1e-9);
    EXPECT_THAT(a->plucker.moment_mm,
                test::IsNear(a->line.point_mm.cross(a->line.direction).eval(), 1e-9));
  }
  // The noise estimate recovers the simulated σ (0.5 mm); the RMS 3D distance is √3 σ reduced
  // by the degrees of freedom the fit absorbs (m residuals, n unknowns).
  EXPECT_NEAR(r.sigma_mm, 0.5, 0.05);
  const double m = 9.0 * static_cast<double>(sim.poses.size());
  const double n = 17.0 + 2.0 * static_cast<double>(sim.poses.size() - 20);
  EXPECT_NEAR(r.rms_mm, 0.5 * std::sqrt(3.0 * (m - n) / m), 0.05);
  for (const RomValue* v :
       {&r.rom.dorsiflexion, &r.rom.plantarflexion, &r.rom.inversion, &r.rom.eversion}) {
    EXPECT_GT(v->ci95_deg, 0.0);
    EXPECT_LT(v->ci95_deg, 3.0);
  }
}

TEST(PoeFit, SaysSoWhenAnAxisCannotBePinnedDown) {
  SimulationOptions o;
  o.inversion_deg = 1.5;
  o.eversion_deg = 1.0;
  o.coupling_deg = 0.3;
  const FitResult r = fitAnkleAxes(simulateTrials(o).poses);
  ASSERT_TRUE(r.ok()) << r.message.toStdString();
  EXPECT_TRUE(r.tc.identifiable) << r.tc.reason.toStdString();
  EXPECT_FALSE(r.st.identifiable);
  EXPECT_FALSE(r.st.reason.isEmpty());
}

TEST(PoeFit, LargeConfidenceMakesAnAxisUnidentifiable) {
  SimulationOptions o;
  o.noise_mm = 3.0;
  o.inversion_deg = 6.0;
  o.eversion_deg = 3.0;
  FitOptions f;
  const FitResult r = fitAnkleAxes(simulateTrials(o).poses, f);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.st.identifiable);
  EXPECT_TRUE(r.st.reason.contains("confidence")) << r.st.reason.toStdString();
}

TEST(PoeFit, RobustLossResistsOutlierSamples) {
  SimulationOptions o;
  o.outlierFraction = 0.08;
  o.outlierMagnitude_mm = 20.0;
  o.seed = 7;
  const Simulation sim = simulateTrials(o);
  FitOptions plain, robust;  // robust is the default
  plain.robustLoss = false;
  const FitResult a = fitAnkleAxes(sim.poses, plain);
  const FitResult b = fitAnkleAxes(sim.poses, robust);
  ASSERT_TRUE(a.ok() && b.ok());
  const double errPlain = angleDeg(a.st.line.direction, sim.truth.st.direction) +
                          angleDeg(a.tc.line.direction, sim.truth.tc.direction);
  const double errRobust = angleDeg(b.st.line.direction, sim.truth.st.direction) +
                           angleDeg(b.tc.line.direction, sim.truth.tc.direction);
  std::printf("[ robust   ] summed direction error: plain %.2f deg, robust %.2f deg\n", errPlain,
              errRobust);
  EXPECT_LT(errRobust, 0.5 * errPlain);
}

TEST(PoeFit, ParametricBootstrapWidensIntervalsWhereItIsAskedFor) {
  // Forced on an ordinary session (every excitation counts as small): the seeded refits of data
  // simulated from the fit give intervals at least the covariance's, reproducibly, and the
  // decision still holds for axes this well determined.
  const Simulation sim = simulateTrials(SimulationOptions{});
  FitOptions plain, forced;
  forced.bootstrapBelowExcitation_deg = 1000.0;
  forced.bootstrapReplicates = 20;
  const FitResult a = fitAnkleAxes(sim.poses, plain);
  const FitResult b = fitAnkleAxes(sim.poses, forced);
  const FitResult c = fitAnkleAxes(sim.poses, forced);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.solver.bootstrapReplicates, 0);
  EXPECT_EQ(b.solver.bootstrapReplicates, 20);
  for (auto [lin, boot] : {std::pair{&a.tc, &b.tc}, {&a.st, &b.st}}) {
    EXPECT_GE(boot->directionCi95_deg, lin->directionCi95_deg);
    EXPECT_GE(boot->pointCi95_mm, lin->pointCi95_mm);
    EXPECT_LT(boot->directionCi95_deg, 2.0 * lin->directionCi95_deg);  // same noise model
    EXPECT_TRUE(boot->identifiable) << boot->reason.toStdString();
  }
  EXPECT_EQ(b.st.directionCi95_deg, c.st.directionCi95_deg);
}

TEST(PoeFit, MultiStartFindsTheSameMinimumFromEveryStart) {
  const Simulation sim = simulateTrials(SimulationOptions{});
  FitOptions one, many;
  one.starts = 1;
  many.starts = 6;
  const FitResult a = fitAnkleAxes(sim.poses, one);
  const FitResult b = fitAnkleAxes(sim.poses, many);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(b.solver.startsTried, 6);
  EXPECT_LT(angleDeg(a.tc.line.direction, b.tc.line.direction), 1e-4);
  EXPECT_LT((a.st.line.point_mm - b.st.line.point_mm).norm(), 1e-3);
}

TEST(PoeFit, ProgressIsReportedAndCancelStops) {
  const Simulation sim = simulateTrials(SimulationOptions{});
  FitOptions o;
  int calls = 0;
  double last = -1.0;
  bool monotone = true;
  o.progress = [&](double f, const QString&) {
    monotone = monotone && f >= last;
    last = f;
    ++calls;
    return true;
  };
  ASSERT_TRUE(fitAnkleAxes(sim.poses, o).ok());
  EXPECT_GT(calls, 2);
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);
  int n = 0;
  o.progress = [&](double, const QString&) { return ++n < 3; };
  EXPECT_EQ(fitAnkleAxes(sim.poses, o).status, FitStatus::Cancelled);
}

TEST(PoeFit, RefusesTooFewSamples) {
  SimulationOptions o;
  o.inversionSamples = 2;
  const FitResult r = fitAnkleAxes(simulateTrials(o).poses);
  EXPECT_EQ(r.status, FitStatus::NotEnoughData);
  EXPECT_TRUE(r.message.contains("inversion"));
}

TEST(PoeFit, UsesPerSampleInformationWhenGiven) {
  // Whitening by the true σ gives the same axes and unit-variance residuals.
  // Without the robust loss, whose scale is set in the residuals' units (mm or σ).
  Simulation sim = simulateTrials(SimulationOptions{});
  FitOptions f;
  f.robustLoss = false;
  const FitResult plain = fitAnkleAxes(sim.poses, f);
  for (LabelledPose& p : sim.poses)
    p.sqrtInformation = Eigen::Matrix<double, 9, 9>::Identity() / 0.5;
  const FitResult white = fitAnkleAxes(sim.poses, f);
  ASSERT_TRUE(plain.ok() && white.ok());
  EXPECT_LT(angleDeg(plain.tc.line.direction, white.tc.line.direction), 1e-5);
  EXPECT_NEAR(white.sigma_mm, 1.0, 0.1);  // dimensionless: residuals in units of σ
  EXPECT_NEAR(white.tc.directionCi95_deg, plain.tc.directionCi95_deg,
              0.15 * plain.tc.directionCi95_deg);
}

// The second half of the flexion trial as a slipped base leaves it once the base gyro's rotation
// is undone (device/SlipReframe.h): every vertex short of its true place by f·s, f the slip's
// progress growing from 0 to 1 over that half, s the slip's translation.
struct SlippedFlexion {
  std::vector<LabelledPose> poses;
  Eigen::Vector3d shift_mm;
};

SlippedFlexion slipFlexion(const Simulation& sim, const SimulationOptions& o, int group) {
  SlippedFlexion out{sim.poses, Eigen::Vector3d(0.0, 2.0, -2.0)};
  const int first = o.neutralSamples + o.flexionSamples / 2;
  const int last = o.neutralSamples + o.flexionSamples - 1;
  for (int i = first; i <= last; ++i) {
    LabelledPose& p = out.poses[static_cast<std::size_t>(i)];
    EXPECT_EQ(p.trial, Trial::Flexion);
    const double f = static_cast<double>(i - first) / static_cast<double>(last - first);
    const Eigen::Vector3d d = -f * out.shift_mm;
    p = makePose(p.trial, p.points.A + d, p.points.B + d, p.points.C + d);
    if (group >= 0) {
      p.offsetGroup = group;
      p.offsetScale = f;
    }
  }
  return out;
}

TEST(PoeFit, EstimatesTheTranslationOfASlippedBaseWithTheAxes) {
  // Each sample knows how far the slip had gone (offsetScale), not where the base went: the fit
  // estimates that one 3-vector with the axes and ends where the fit of the unslipped data does.
  SimulationOptions o;
  o.noise_mm = 0.2;
  o.flexionSamples = 200;
  o.inversionSamples = 200;
  const Simulation sim = simulateTrials(o);
  const FitResult clean = fitAnkleAxes(sim.poses);
  const SlippedFlexion declared = slipFlexion(sim, o, 7);
  const FitResult fitted = fitAnkleAxes(declared.poses);
  const FitResult ignored = fitAnkleAxes(slipFlexion(sim, o, -1).poses);
  ASSERT_TRUE(clean.ok() && fitted.ok() && ignored.ok()) << fitted.message.toStdString();

  ASSERT_EQ(fitted.offsets_mm.size(), 1u);
  EXPECT_EQ(fitted.offsets_mm.front().first, 7);
  EXPECT_LT((fitted.offsets_mm.front().second - declared.shift_mm).norm(), 0.3);
  EXPECT_TRUE(clean.offsets_mm.empty());
  const double cleanTc = angleDeg(clean.tc.line.direction, sim.truth.tc.direction);
  const double fittedTc = angleDeg(fitted.tc.line.direction, sim.truth.tc.direction);
  const double ignoredTc = angleDeg(ignored.tc.line.direction, sim.truth.tc.direction);
  // The same noise: the three extra unknowns cost little; the undeclared shift bends the axis.
  EXPECT_LT(angleDeg(fitted.tc.line.direction, clean.tc.line.direction),
            0.5 * clean.tc.directionCi95_deg);
  EXPECT_LT(fittedTc, 1.5 * cleanTc + 0.1);
  EXPECT_GT(ignoredTc, 2.0 * fittedTc);
  // The unknown translation widens the interval of the axis it was estimated with, a little.
  EXPECT_GE(fitted.tc.directionCi95_deg, 0.99 * clean.tc.directionCi95_deg);
  EXPECT_LT(fitted.tc.directionCi95_deg, 1.5 * clean.tc.directionCi95_deg);
  EXPECT_LT(fitted.rms_mm, 1.05 * clean.rms_mm);
}

TEST(PoeFit, TheSchurCovarianceCarriesTheOffsetUnknowns) {
  // Above 2000 moving samples the covariance comes from the Schur complement, whose shared block
  // now includes the offset: its intervals agree with those of ceres::Covariance on the same
  // problem thinned below that size (scaled by the square root of the sample ratio).
  SimulationOptions o;
  o.noise_mm = 0.2;
  o.flexionSamples = 1200;
  o.inversionSamples = 1000;
  const Simulation sim = simulateTrials(o);
  const SlippedFlexion declared = slipFlexion(sim, o, 0);
  const FitResult big = fitAnkleAxes(declared.poses);
  ASSERT_TRUE(big.ok()) << big.message.toStdString();
  ASSERT_EQ(big.offsets_mm.size(), 1u);
  EXPECT_LT((big.offsets_mm.front().second - declared.shift_mm).norm(), 0.15);
  std::vector<LabelledPose> thinned;
  for (std::size_t i = 0; i < declared.poses.size(); ++i)
    if (declared.poses[i].trial == Trial::Neutral || i % 2 == 0)
      thinned.push_back(declared.poses[i]);
  const FitResult small = fitAnkleAxes(thinned);
  ASSERT_TRUE(small.ok()) << small.message.toStdString();
  ASSERT_GT(big.tc.directionCi95_deg, 0.0);
  const double ratio = small.tc.directionCi95_deg / big.tc.directionCi95_deg;
  EXPECT_NEAR(ratio, std::sqrt(2.0), 0.25);
  EXPECT_NEAR(small.st.directionCi95_deg / big.st.directionCi95_deg, std::sqrt(2.0), 0.25);
}

// The malleoli that eqs. 42–43 map onto the simulated model's M1 and M2.
std::optional<MalleolarEstimate> registrationOf(const SimulationOptions& o) {
  const kinematics::AnkleModel ankle(o.anthropometry);
  const Eigen::Isometry3d T = simulationPlacement(o);
  const kinematics::Anthropometry& a = o.anthropometry;
  return estimateFromMalleoli(T * ankle.M1() + Eigen::Vector3d(a.L_mm, 0.0, a.K_mm),
                              T * ankle.M2() + Eigen::Vector3d(-a.P_mm, 0.0, a.O_mm), a);
}

TEST(PoeFit, ConvergesFromTheRegistrationWhereTheMotionStartIsPoor) {
  // Tiny movements (±3°) drowned in coupled motion (10°): the screw axes of the trials point
  // anywhere, and a single start from them ends in a wrong minimum. The registration's start,
  // tried in addition, reaches the lower minimum near the true axes.
  SimulationOptions o;
  o.dorsiflexion_deg = o.plantarflexion_deg = o.inversion_deg = o.eversion_deg = 3.0;
  o.coupling_deg = 10.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    o.seed = seed;
    const Simulation sim = simulateTrials(o);
    FitOptions f;
    f.starts = 1;
    const FitResult plain = fitAnkleAxes(sim.poses, f);
    f.registration = registrationOf(o);
    ASSERT_TRUE(f.registration);
    const FitResult registered = fitAnkleAxes(sim.poses, f);
    ASSERT_TRUE(plain.ok() && registered.ok());
    EXPECT_GT(angleDeg(plain.tc.line.direction, sim.truth.tc.direction), 30.0) << seed;
    EXPECT_EQ(registered.solver.startsTried, 2);
    EXPECT_EQ(registered.solver.bestStart, 1) << seed;  // the registration's
    EXPECT_LT(registered.solver.finalCost, plain.solver.finalCost) << seed;
    EXPECT_LT(angleDeg(registered.tc.line.direction, sim.truth.tc.direction), 10.0) << seed;
    EXPECT_LT(angleDeg(registered.st.line.direction, sim.truth.st.direction), 10.0) << seed;
    // Deterministic: the same input gives the same bits.
    const FitResult again = fitAnkleAxes(sim.poses, f);
    EXPECT_EQ(again.tc.line.direction, registered.tc.line.direction);
    EXPECT_EQ(again.st.line.point_mm, registered.st.line.point_mm);
  }
}

TEST(PoeFit, KeepsItsResultWhenTheRegistrationStartIsNotBetter) {
  // At normal ranges the motion starts already find the minimum; the registration changes
  // nothing but the count of starts.
  const SimulationOptions o;
  const Simulation sim = simulateTrials(o);
  FitOptions f;
  const FitResult plain = fitAnkleAxes(sim.poses, f);
  f.registration = registrationOf(o);
  const FitResult registered = fitAnkleAxes(sim.poses, f);
  ASSERT_TRUE(plain.ok() && registered.ok());
  EXPECT_EQ(registered.solver.startsTried, plain.solver.startsTried + 1);
  EXPECT_LT(angleDeg(plain.tc.line.direction, registered.tc.line.direction), 1e-4);
  EXPECT_LT((plain.st.line.point_mm - registered.st.line.point_mm).norm(), 1e-3);
}

TEST(CircleFitMethod, IsExactForUncoupledNoiseFreeTrials) {
  SimulationOptions o = noiseFree();
  o.coupling_deg = 0.0;
  const Simulation sim = simulateTrials(o);
  FitOptions f;
  f.method = FitMethod::Circles;
  const FitResult r = fitAnkleAxes(sim.poses, f);
  ASSERT_TRUE(r.ok()) << r.message.toStdString();
  EXPECT_EQ(r.method, FitMethod::Circles);
  EXPECT_LT(angleDeg(r.tc.line.direction, sim.truth.tc.direction), 1e-6);
  EXPECT_LT(angleDeg(r.st.line.direction, sim.truth.st.direction), 1e-6);
  EXPECT_LT((r.tc.line.point_mm - sagittal(sim.truth.tc)).norm(), 1e-5);
  EXPECT_LT((r.st.line.point_mm - sagittal(sim.truth.st)).norm(), 1e-5);
  // Exact data: every bootstrap replicate gives the same axes, so the confidences are ~0.
  EXPECT_LT(r.tc.directionCi95_deg, 1e-5);
  EXPECT_LT(r.st.pointCi95_mm, 1e-4);
  EXPECT_TRUE(r.tc.identifiable) << r.tc.reason.toStdString();
  // Without the bootstrap: no confidence, so it cannot claim identifiability.
  f.circleBootstrap = 0;
  const FitResult none = fitAnkleAxes(sim.poses, f);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(std::isnan(none.tc.directionCi95_deg));
  EXPECT_FALSE(none.tc.identifiable);
  EXPECT_TRUE(none.tc.reason.contains("no confidence")) << none.tc.reason.toStdString();
}

TEST(CircleFitMethod, ConfidenceIsReproducibleAndShrinksWithTheNoise) {
  SimulationOptions o;
  o.coupling_deg = 0.0;
  FitOptions f;
  f.method = FitMethod::Circles;
  const FitResult a = fitAnkleAxes(simulateTrials(o).poses, f);
  const FitResult b = fitAnkleAxes(simulateTrials(o).poses, f);
  o.noise_mm = 0.25;
  const FitResult quiet = fitAnkleAxes(simulateTrials(o).poses, f);
  ASSERT_TRUE(a.ok() && quiet.ok());
  EXPECT_EQ(a.tc.directionCi95_deg, b.tc.directionCi95_deg);
  EXPECT_EQ(a.st.pointCi95_mm, b.st.pointCi95_mm);
  EXPECT_TRUE(a.solver.covarianceOk);
  // Linear in σ to first order: half the noise, about half the width.
  for (auto [loud, soft] : {std::pair{a.tc.directionCi95_deg, quiet.tc.directionCi95_deg},
                            {a.st.directionCi95_deg, quiet.st.directionCi95_deg},
                            {a.tc.pointCi95_mm, quiet.tc.pointCi95_mm},
                            {a.st.pointCi95_mm, quiet.st.pointCi95_mm}}) {
    EXPECT_GT(loud, 0.0);
    EXPECT_NEAR(soft / loud, 0.5, 0.15);
  }
  // The ROM about an identifiable axis has its interval; about one that is not (here ST, whose
  // sagittal point's ±12 mm exceeds the 10 mm limit), neither value nor interval.
  const std::array<std::pair<const AxisEstimate*, std::array<const RomValue*, 2>>, 2> roms{
      {{&a.tc, {&a.rom.dorsiflexion, &a.rom.plantarflexion}},
       {&a.st, {&a.rom.inversion, &a.rom.eversion}}}};
  for (const auto& [axis, values] : roms) {
    for (const RomValue* v : values) {
      if (axis->identifiable) {
        EXPECT_GT(v->ci95_deg, 0.0);
        EXPECT_LT(v->ci95_deg, 5.0);
      } else {
        EXPECT_TRUE(std::isnan(v->value_deg) && std::isnan(v->ci95_deg));
      }
    }
  }
  EXPECT_TRUE(a.tc.identifiable) << a.tc.reason.toStdString();
}

TEST(CircleFitMethod, IsBiasedByCoupledMotionWherePoeIsNot) {
  const Simulation sim = simulateTrials(noiseFree());
  FitOptions f;
  f.method = FitMethod::Circles;
  const FitResult circles = fitAnkleAxes(sim.poses, f);
  const FitResult poe = fitAnkleAxes(sim.poses);
  ASSERT_TRUE(circles.ok() && poe.ok());
  const double circleErr = (circles.st.line.point_mm - sagittal(sim.truth.st)).norm() +
                           (circles.tc.line.point_mm - sagittal(sim.truth.tc)).norm();
  EXPECT_GT(circleErr, 1.0);
  EXPECT_GT(circles.rms_mm, 0.1);
  EXPECT_LT(poe.rms_mm, 1e-5);
}

}  // namespace
}  // namespace turmell::analysis
