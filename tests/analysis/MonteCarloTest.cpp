// Monte-Carlo validation of the PoE fit against the project's numerical Cramér–Rao bound, and the
// comparison with the circle method, at the baseline noise (0.5 mm per coordinate) with coupled
// motion. Bounded run time: 30 simulated sessions of 140 samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/PortableNormal.h"
#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/CramerRao.h"
#include "turmell/analysis/Simulator.h"
#include "turmell/geometry/Units.h"

namespace turmell::analysis {
namespace {

constexpr int kRuns = 30;

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return geometry::radToDeg(
      std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)));
}

Eigen::Vector3d sagittal(const geometry::Line& l) {
  return *l.intersectPlane(Eigen::Vector3d::UnitY(), 0.0);
}

struct Errors {
  double tcDir2 = 0.0, tcPt2 = 0.0, stDir2 = 0.0, stPt2 = 0.0;  // sums of squares
  int tcDirCovered = 0, stDirCovered = 0, tcPtCovered = 0, stPtCovered = 0;
  void add(const FitResult& r, const TwoAxisModel& truth) {
    const double e[4] = {angleDeg(r.tc.line.direction, truth.tc.direction),
                         (r.tc.line.point_mm - sagittal(truth.tc)).norm(),
                         angleDeg(r.st.line.direction, truth.st.direction),
                         (r.st.line.point_mm - sagittal(truth.st)).norm()};
    tcDir2 += e[0] * e[0];
    tcPt2 += e[1] * e[1];
    stDir2 += e[2] * e[2];
    stPt2 += e[3] * e[3];
    tcDirCovered += e[0] <= r.tc.directionCi95_deg;
    tcPtCovered += e[1] <= r.tc.pointCi95_mm;
    stDirCovered += e[2] <= r.st.directionCi95_deg;
    stPtCovered += e[3] <= r.st.pointCi95_mm;
  }
  double rms(double s) const { return std::sqrt(s / kRuns); }
};

struct Study {
  CramerRaoBound bound;
  Errors poe, circles;
};

const Study& study() {
  static const Study s = [] {
    Study out;
    SimulationOptions o;  // 20 neutral + 60 flexion + 60 inversion, 0.5 mm, coupling 3°
    const Simulation first = simulateTrials(o);
    std::vector<Trial> trials;
    for (const LabelledPose& p : first.poses) trials.push_back(p.trial);
    out.bound = *cramerRaoBound(first.truth, trials, first.trueAngles_deg, o.noise_mm);
    FitOptions poe, circles;
    circles.method = FitMethod::Circles;
    for (int run = 0; run < kRuns; ++run) {
      o.seed = 1000 + static_cast<std::uint64_t>(run);
      const Simulation sim = simulateTrials(o);
      out.poe.add(fitAnkleAxes(sim.poses, poe), sim.truth);
      out.circles.add(fitAnkleAxes(sim.poses, circles), sim.truth);
    }
    std::printf(
        "[ bound    ] TC %.3f deg %.3f mm, ST %.3f deg %.3f mm (RMS)\n"
        "[ PoE      ] TC %.3f deg %.3f mm, ST %.3f deg %.3f mm; 95%% CI coverage TC %d/%d "
        "%d/%d, ST %d/%d %d/%d\n"
        "[ circles  ] TC %.3f deg %.3f mm, ST %.3f deg %.3f mm; 95%% CI coverage TC %d/%d "
        "%d/%d, ST %d/%d %d/%d\n",
        out.bound.tc.directionRms_deg, out.bound.tc.pointRms_mm, out.bound.st.directionRms_deg,
        out.bound.st.pointRms_mm, out.poe.rms(out.poe.tcDir2), out.poe.rms(out.poe.tcPt2),
        out.poe.rms(out.poe.stDir2), out.poe.rms(out.poe.stPt2), out.poe.tcDirCovered, kRuns,
        out.poe.tcPtCovered, kRuns, out.poe.stDirCovered, kRuns, out.poe.stPtCovered, kRuns,
        out.circles.rms(out.circles.tcDir2), out.circles.rms(out.circles.tcPt2),
        out.circles.rms(out.circles.stDir2), out.circles.rms(out.circles.stPt2),
        out.circles.tcDirCovered, kRuns, out.circles.tcPtCovered, kRuns, out.circles.stDirCovered,
        kRuns, out.circles.stPtCovered, kRuns);
    return out;
  }();
  return s;
}

// With 30 runs the RMS of a Gaussian error with two degrees of freedom is within about ±20 % of
// its expectation at the 99 % level; an efficient estimator sits at the bound.
TEST(MonteCarlo, PoeDirectionErrorsSitAtTheCramerRaoBound) {
  const Study& s = study();
  EXPECT_GT(s.poe.rms(s.poe.tcDir2), 0.75 * s.bound.tc.directionRms_deg);
  EXPECT_LT(s.poe.rms(s.poe.tcDir2), 1.3 * s.bound.tc.directionRms_deg);
  EXPECT_GT(s.poe.rms(s.poe.stDir2), 0.75 * s.bound.st.directionRms_deg);
  EXPECT_LT(s.poe.rms(s.poe.stDir2), 1.3 * s.bound.st.directionRms_deg);
}

TEST(MonteCarlo, PoeSagittalPointErrorsSitAtTheCramerRaoBound) {
  const Study& s = study();
  EXPECT_GT(s.poe.rms(s.poe.tcPt2), 0.75 * s.bound.tc.pointRms_mm);
  EXPECT_LT(s.poe.rms(s.poe.tcPt2), 1.3 * s.bound.tc.pointRms_mm);
  EXPECT_GT(s.poe.rms(s.poe.stPt2), 0.75 * s.bound.st.pointRms_mm);
  EXPECT_LT(s.poe.rms(s.poe.stPt2), 1.3 * s.bound.st.pointRms_mm);
}

TEST(MonteCarlo, PoeConfidenceIntervalsCoverTheTruth) {
  // 95 % nominal; with 30 runs, at least 24 covered is far from chance failure (P < 0.2 %).
  const Study& s = study();
  EXPECT_GE(s.poe.tcDirCovered, 24);
  EXPECT_GE(s.poe.tcPtCovered, 24);
  EXPECT_GE(s.poe.stDirCovered, 24);
  EXPECT_GE(s.poe.stPtCovered, 24);
}

TEST(MonteCarlo, CircleMethodIsFarFromTheBoundUnderCoupledMotion) {
  const Study& s = study();
  EXPECT_GT(s.circles.rms(s.circles.stPt2), 2.0 * s.poe.rms(s.poe.stPt2));
  EXPECT_GT(s.circles.rms(s.circles.tcPt2) + s.circles.rms(s.circles.stPt2),
            2.0 * (s.poe.rms(s.poe.tcPt2) + s.poe.rms(s.poe.stPt2)));
}

TEST(MonteCarlo, CircleConfidenceIntervalsCoverTheTruthWithoutCoupling) {
  // The bootstrap measures the noise's effect on the circle method, not its bias: without
  // coupled motion (where the method is unbiased) its 95 % intervals hold the truth about 95 %
  // of the time. 30 runs, at least 24 covered (as for the PoE fit).
  SimulationOptions o;
  o.coupling_deg = 0.0;
  FitOptions f;
  f.method = FitMethod::Circles;
  Errors e;
  for (int run = 0; run < kRuns; ++run) {
    o.seed = 2000 + static_cast<std::uint64_t>(run);
    const Simulation sim = simulateTrials(o);
    const FitResult r = fitAnkleAxes(sim.poses, f);
    ASSERT_TRUE(r.ok());
    e.add(r, sim.truth);
  }
  std::printf(
      "[ circles  ] uncoupled: TC %.3f deg %.3f mm, ST %.3f deg %.3f mm; 95%% CI coverage TC "
      "%d/%d %d/%d, ST %d/%d %d/%d\n",
      e.rms(e.tcDir2), e.rms(e.tcPt2), e.rms(e.stDir2), e.rms(e.stPt2), e.tcDirCovered, kRuns,
      e.tcPtCovered, kRuns, e.stDirCovered, kRuns, e.stPtCovered, kRuns);
  EXPECT_GE(e.tcDirCovered, 24);
  EXPECT_GE(e.tcPtCovered, 24);
  EXPECT_GE(e.stDirCovered, 24);
  EXPECT_GE(e.stPtCovered, 24);
}

TEST(MonteCarlo, PoeIntervalsCoverTheTruthWhenTheNoiseIsSmoothed) {
  // The device reports an EWMA of its counts (α = 0.25): each coordinate's noise is then
  // yₜ = (1 − α) yₜ₋₁ + α nₜ, serially correlated with τ = (2 − α) / α = 7. Treated as
  // independent, 140 such samples would give intervals √7 too narrow, holding the truth about
  // 1 − exp(−5.99 / 14) ≈ 35 % of the time; the fit measures τ from its residuals and widens
  // the axes' covariance by it. The noise runs through the whole session, as on the device;
  // 1.3 mm of raw noise is 0.49 mm per smoothed sample, the baseline's level.
  constexpr double kAlpha = 0.25, kRaw_mm = 1.3;
  SimulationOptions o;
  o.noise_mm = 0.0;
  Errors reported, independent;
  double tauSum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    o.seed = 3000 + static_cast<std::uint64_t>(run);
    Simulation sim = simulateTrials(o);
    detail::PortableNormal normal(o.seed);
    const auto raw = [&normal] { return kRaw_mm * normal(); };
    Eigen::Matrix<double, 9, 1> y;
    for (int k = 0; k < 9; ++k) y[k] = raw() * std::sqrt(kAlpha / (2.0 - kAlpha));
    for (LabelledPose& p : sim.poses) {
      for (int k = 0; k < 9; ++k) y[k] = (1.0 - kAlpha) * y[k] + kAlpha * raw();
      p = makePose(p.trial, p.points.A + y.segment<3>(0), p.points.B + y.segment<3>(3),
                   p.points.C + y.segment<3>(6));
    }
    FitResult r = fitAnkleAxes(sim.poses, FitOptions{});
    ASSERT_TRUE(r.ok()) << r.message.toStdString();
    tauSum += r.diagnostics.serialCorrelation;
    reported.add(r, sim.truth);
    // The same fit's intervals as they were before τ: the radii scale with √τ.
    const double narrow = 1.0 / std::sqrt(r.diagnostics.serialCorrelation);
    for (AxisEstimate* a : {&r.tc, &r.st}) {
      a->directionCi95_deg *= narrow;
      a->pointCi95_mm *= narrow;
    }
    independent.add(r, sim.truth);
  }
  std::printf(
      "[ smoothed ] mean tau %.2f; 95%% CI coverage TC %d/%d %d/%d, ST %d/%d %d/%d (as if "
      "independent: TC %d %d, ST %d %d)\n",
      tauSum / kRuns, reported.tcDirCovered, kRuns, reported.tcPtCovered, kRuns,
      reported.stDirCovered, kRuns, reported.stPtCovered, kRuns, independent.tcDirCovered,
      independent.tcPtCovered, independent.stDirCovered, independent.stPtCovered);
  // τ of the residuals, after each sample's θ took out the share of the noise along the motion
  // and with Geyer's truncation over 60-sample trials, measures about 5 here (not 7); the
  // coverage below is what counts.
  EXPECT_GT(tauSum / kRuns, 3.5);
  EXPECT_LT(tauSum / kRuns, 8.5);
  EXPECT_GE(reported.tcDirCovered, 24);
  EXPECT_GE(reported.tcPtCovered, 24);
  EXPECT_GE(reported.stDirCovered, 24);
  EXPECT_GE(reported.stPtCovered, 24);
  // Without τ the intervals fail far more often than 5 %: the test can tell the difference.
  // Measured: 74 of 120 against 110 (seeds 3000-3029).
  EXPECT_LE(independent.tcDirCovered + independent.tcPtCovered + independent.stDirCovered +
                independent.stPtCovered,
            90);
}

TEST(CramerRao, MatchesTheFitsOwnCovarianceAtTheTruth) {
  // The fit's covariance (ceres::Covariance with the known σ) and the bound computed
  // independently here describe the same Fisher information. Noise-free data put the estimate
  // on the truth, where the bound is evaluated.
  SimulationOptions o;
  o.noise_mm = 0.0;
  const Simulation sim = simulateTrials(o);
  std::vector<Trial> trials;
  for (const LabelledPose& p : sim.poses) trials.push_back(p.trial);
  const auto bound = cramerRaoBound(sim.truth, trials, sim.trueAngles_deg, 0.5);
  ASSERT_TRUE(bound);
  FitOptions f;
  f.noise_mm = 0.5;
  const FitResult r = fitAnkleAxes(sim.poses, f);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(std::sqrt(r.tc.directionCovariance_rad2.trace()),
              geometry::degToRad(bound->tc.directionRms_deg),
              1e-3 * geometry::degToRad(bound->tc.directionRms_deg));
  EXPECT_NEAR(std::sqrt(r.st.directionCovariance_rad2.trace()),
              geometry::degToRad(bound->st.directionRms_deg),
              1e-3 * geometry::degToRad(bound->st.directionRms_deg));
  EXPECT_NEAR(std::sqrt(r.tc.pointCovariance_mm2.trace()), bound->tc.pointRms_mm,
              1e-3 * bound->tc.pointRms_mm);
  EXPECT_NEAR(std::sqrt(r.st.pointCovariance_mm2.trace()), bound->st.pointRms_mm,
              1e-3 * bound->st.pointRms_mm);
}

TEST(CramerRao, GrowsWhenTheRangeOfMotionShrinks) {
  SimulationOptions wide, narrow;
  narrow.inversion_deg = 5.0;
  narrow.eversion_deg = 3.0;
  auto boundOf = [](const SimulationOptions& o) {
    const Simulation sim = simulateTrials(o);
    std::vector<Trial> trials;
    for (const LabelledPose& p : sim.poses) trials.push_back(p.trial);
    return *cramerRaoBound(sim.truth, trials, sim.trueAngles_deg, o.noise_mm);
  };
  EXPECT_GT(boundOf(narrow).st.directionRms_deg, 2.0 * boundOf(wide).st.directionRms_deg);
}

}  // namespace
}  // namespace turmell::analysis
