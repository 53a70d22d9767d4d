// A measurement, not a production change: does the IMUs' relative rotation, fused into the
// wires' least-squares pose, lower the pose error at vertex C (whose conditioning amplifies the
// wire error most)? Clean simulated trials through the real data path (bytes → decoder →
// pipeline with the device EWMA and the least-squares pose); the IMU rotation is the cross-check's
// track (device::crossCheckTrial: gyro integration with the biases from the leading rest,
// gravity-corrected, anchored to the wires' rest pose), passed through the same EWMA as the
// lengths. The fused pose minimises the weighted wire residuals plus the rotation disagreement,
// as the cross-check's own per-sample system does. The truth is the simulator's platform pose.
// Printed, not asserted (docs/device.md, "Fusing the IMU rotation into the pose").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "FaultedSession.h"
#include "StudySize.h"
#include "turmell/acquisition/CrossCheckInput.h"
#include "turmell/acquisition/Pipeline.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/device/ImuCrossCheck.h"
#include "turmell/device/PoseEstimator.h"
#include "turmell/session/SessionAnalysis.h"

namespace turmell::acquisition {
namespace {

Eigen::Vector3d logSo3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd a(R);
  return a.angle() * a.axis();
}

Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

struct Errors {
  std::vector<double> wire, fused;  // |C − C_true|, mm
  void add(double w, double f) {
    wire.push_back(w);
    fused.push_back(f);
  }
};

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x * x;
  return v.empty() ? NAN : std::sqrt(s / static_cast<double>(v.size()));
}

TEST(ImuFusionStudy, PoseErrorAtVertexCWithAndWithoutTheImuRotation) {
  int trials = 4;
  if (const char* v = std::getenv("TURMELL_FUSION_TRIALS")) trials = std::max(1, std::atoi(v));
  Errors rest, moving;
  for (int i = 0; i < trials; ++i) {
    SimulatorOptions o;
    o.trial = i % 2 == 0 ? TrialKind::Flexion : TrialKind::Inversion;
    o.scriptSeconds = 8.0;
    o.seed = 5000 + static_cast<std::uint64_t>(i);
    o.gyroBias_dps = simulatedGyroBiases(o.seed);
    const SimulatedDevice truthDevice(o);
    const SimulatedRecording r = simulateRecording(o, 8.0);
    PipelineOptions po;
    po.pose = PoseMethod::LeastSquares;
    Pipeline pipeline(o.profile, po);
    PipelineOutput out;
    pipeline.feed(r.bytes, 0, out);
    pipeline.finish(out);
    device::CrossCheckOptions co;
    co.wireNoise_mm = o.wireNoise_mm;
    co.ewmaAlpha = o.alpha_q8 / 256.0;
    const std::vector<device::CrossCheckSample> samples = crossCheckSamples(out.samples);
    const device::ImuCrossCheck check = device::crossCheckTrial(o.profile, samples, co);
    ASSERT_TRUE(check.available) << check.reason.toStdString();
    ASSERT_TRUE(check.faults.empty());
    // The samples and the truth, one for one (nothing dropped on the simulated link).
    std::vector<const TruthSample*> truth;
    for (const TruthSample& t : r.truth)
      if (t.sent) truth.push_back(&t);
    ASSERT_EQ(truth.size(), samples.size());

    const double alpha = co.ewmaAlpha;
    const Eigen::Matrix3d R0 = check.track.R_base_platform.front();
    const Eigen::Vector3d C_platform = o.profile.platform_platform.C;
    const double sigmaL = check.wireSigma_mm;
    Eigen::Vector3d filtered = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Eigen::Vector3d phi = logSo3(check.track.R_base_platform[k] * R0.transpose());
      filtered = k == 0 ? phi : Eigen::Vector3d(filtered + alpha * (phi - filtered));
      const device::CrossCheckSample& s = samples[k];
      if (!s.poseOk) continue;
      const Eigen::Matrix3d Rimu = expSo3(filtered) * R0;
      // The IMU's σ, never below 0.01° (the first samples' σ is zero: the anchor itself).
      const double sz = std::max(check.track.sigmaRelative_deg[k], 0.01) * std::numbers::pi / 180.0;
      // Gauss–Newton from the wires' pose: 7 wire rows and 3 rotation rows.
      Eigen::Isometry3d T = s.T_base_platform;
      for (int it = 0; it < 3; ++it) {
        const device::WireLengths model = o.profile.lengthsAt(T);
        const Eigen::Matrix<double, device::kSensorCount, 6> J =
            device::lengthJacobian(o.profile, T);
        Eigen::Matrix<double, device::kSensorCount + 3, 6> A =
            Eigen::Matrix<double, device::kSensorCount + 3, 6>::Zero();
        Eigen::Matrix<double, device::kSensorCount + 3, 1> y;
        for (std::size_t w = 0; w < device::kSensorCount; ++w) {
          const auto row = static_cast<Eigen::Index>(w);
          A.row(row) = J.row(row) / sigmaL;
          y(row) = (s.lengths_mm[w] - model[w]) / sigmaL;
        }
        A.block<3, 3>(device::kSensorCount, 0) = Eigen::Matrix3d::Identity() / sz;
        y.tail<3>() = logSo3(Rimu * T.linear().transpose()) / sz;
        const Eigen::Matrix<double, 6, 1> step =
            (A.transpose() * A).ldlt().solve(A.transpose() * y);
        if (!step.allFinite()) break;
        T.linear() = expSo3(step.head<3>()) * T.linear();
        T.translation() += step.tail<3>();
      }
      const Eigen::Vector3d C_true = truthDevice.T_base_platform(truth[k]->angles) * C_platform;
      const double wire = (s.T_base_platform * C_platform - C_true).norm();
      const double fused = (T * C_platform - C_true).norm();
      // At rest (the EWMA settled: no motion over the last 0.5 s) the lag of the filtered
      // samples does not enter; in motion both poses lag the truth alike.
      bool still = true;
      for (std::size_t b = k >= 100 ? k - 100 : 0; b < k && still; ++b)
        still = std::abs(truth[b]->angles.theta1_deg - truth[k]->angles.theta1_deg) < 1e-6 &&
                std::abs(truth[b]->angles.theta2_deg - truth[k]->angles.theta2_deg) < 1e-6;
      (still && k >= 100 ? rest : moving).add(wire, fused);
    }
  }
  std::printf(
      "vertex C error over %d trials: at rest %zu samples, wires %.4f mm RMS, fused %.4f mm "
      "(%.2fx); moving %zu samples, wires %.4f mm, fused %.4f mm (%.2fx)\n",
      trials, rest.wire.size(), rms(rest.wire), rms(rest.fused), rms(rest.fused) / rms(rest.wire),
      moving.wire.size(), rms(moving.wire), rms(moving.fused),
      rms(moving.fused) / rms(moving.wire));
  EXPECT_FALSE(rest.wire.empty());
}

}  // namespace
}  // namespace turmell::acquisition

namespace turmell::session {
namespace {

// The axes with and without the IMUs' rotation fused into the poses (device/AnalysisUse.h): the
// same stored clean demo sessions (seeds 11 on, as ImuExclusion's study) analysed both ways
// through the real data path. TURMELL_IMU_SESSION_SEEDS=N runs N seeds (docs/device.md,
// "Fusing the IMU rotation into the pose": over 6 seeds the fusion halves the model residual
// but not the axes' errors, so it is not the default). Asserted: the default fuses nothing,
// ApplyAndFuse fuses every sample the check passed, and the fused poses fit the model more
// closely with residuals more serially correlated than the wires': the fit's τ
// (FitDiagnostics::serialCorrelation) is larger and widens the fused intervals by it. Before τ
// the fused intervals were half the wires' for the same errors, a confident wrong axis; with it
// they are 0.55-1.3 times the wires' and hold the errors as often (docs/device.md).
TEST(ImuFusionStudy, AxisErrorWithAndWithoutTheFusedRotation) {
  const int seeds = test::studySize("TURMELL_IMU_SESSION_SEEDS", 1);
  std::vector<double> tc, st, wiresTc, wiresSt, rmsFused, rmsWires, tauRatio;
  for (int i = 0; i < seeds; ++i) {
    const std::uint64_t seed = 11 + static_cast<std::uint64_t>(i);
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    FaultedSession s(seed, acquisition::InjectedFault::None);
    ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
    for (const TrialImuSummary& c : s.demo.analysisImuChecks) EXPECT_EQ(c.fusedSamples, 0);
    // Every sample the check passes is fused (a clean trial's lone false alarm, if any, keeps
    // the wires' pose).
    const SessionInput fusing =
        readSessionInput(*s.records, s.demo.sessionId, ImuExclusion::ApplyAndFuse);
    ASSERT_TRUE(fusing.ok());
    int fused = 0, ok = 0;
    for (const TrialImuSummary& c : fusing.imuChecks) {
      EXPECT_TRUE(c.checked) << c.reason.toStdString();
      fused += c.fusedSamples;
      ok += c.okPoses;
    }
    EXPECT_GE(fused, ok - 5);
    const AnalysisOutcome withImu =
        analyseSession(*s.records, s.demo.sessionId, {}, false, ImuExclusion::ApplyAndFuse);
    ASSERT_TRUE(withImu.ok()) << withImu.error.toStdString();
    const analysis::FitResult& fit = withImu.fit;
    const analysis::FitResult& wires = s.demo.fit;
    const AxisErrors f = axisErrors(fit);
    const AxisErrors w = axisErrors(wires);
    tc.push_back(f.tc);
    st.push_back(f.st);
    wiresTc.push_back(w.tc);
    wiresSt.push_back(w.st);
    rmsFused.push_back(fit.rms_mm);
    rmsWires.push_back(wires.rms_mm);
    tauRatio.push_back(fit.diagnostics.serialCorrelation / wires.diagnostics.serialCorrelation);
    std::printf(
        "seed %llu: fused %d of %d samples; TC %.3f (95%% %.3f) ST %.3f (95%% %.3f) deg, model "
        "RMS %.3f mm, tau %.1f; wires only TC %.3f (95%% %.3f) ST %.3f (95%% %.3f) deg, model RMS "
        "%.3f mm, tau %.1f\n",
        static_cast<unsigned long long>(seed), fused, ok, f.tc, fit.tc.directionCi95_deg, f.st,
        fit.st.directionCi95_deg, fit.rms_mm, fit.diagnostics.serialCorrelation, w.tc,
        wires.tc.directionCi95_deg, w.st, wires.st.directionCi95_deg, wires.rms_mm,
        wires.diagnostics.serialCorrelation);
  }
  std::printf(
      "RMS over %d seeds: fused TC %.3f ST %.3f deg; wires only TC %.3f ST %.3f deg (fused/wires "
      "%.2f, %.2f)\n",
      seeds, rms(tc), rms(st), rms(wiresTc), rms(wiresSt), rms(tc) / rms(wiresTc),
      rms(st) / rms(wiresSt));
  EXPECT_LT(rms(rmsFused), 0.7 * rms(rmsWires));
  // Measured over seeds 11-16: 1.37-6.9 (τ 9.6-50 fused, 6.7-7.8 wires).
  for (const double r : tauRatio) EXPECT_GT(r, 1.2);
}

}  // namespace
}  // namespace turmell::session
