// A named wire fault repaired: the poses of the affected samples solved again from the six other
// wires (device::repairNamedWire), through the real data path (simulated bytes → decoder →
// pipeline with the device EWMA and the least-squares pose → crossCheckTrial → repair). The
// truth is the simulator's platform pose at each sample. Measured per span (which samples are
// re-solved) and per wire: the vertex error of the poses the fit would use, against the poses of
// the same trial without the fault (docs/device.md, "Repairing a named wire fault").
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "StudySize.h"
#include "turmell/acquisition/CrossCheckInput.h"
#include "turmell/acquisition/Pipeline.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/device/AnalysisUse.h"
#include "turmell/device/Conditioning.h"
#include "turmell/device/ImuCrossCheck.h"
#include "turmell/device/SlipReframe.h"
#include "turmell/device/WireRepair.h"

namespace turmell::acquisition {
namespace {

constexpr double kTrialSeconds = 8.0;

struct Trial {
  device::DeviceProfile profile;
  std::vector<device::CrossCheckSample> samples;
  std::vector<Eigen::Isometry3d> truth;  // the platform's true pose per sample (base frame)
  std::vector<Eigen::Isometry3d> slip;   // the slipped base's true pose per sample (base frame)
  device::ImuCrossCheck check;
};

Trial runTrial(InjectedFault fault, int sensor, TrialKind kind, std::uint64_t seed) {
  SimulatorOptions o;
  o.trial = kind;
  o.scriptSeconds = kTrialSeconds;
  o.seed = seed;
  o.gyroBias_dps = simulatedGyroBiases(seed);
  o.faults.injected.kind = fault;
  o.faults.injected.sensor = sensor;
  const MovementScript script = MovementScript::make(kind, kTrialSeconds, o.script);
  const auto window = faultWindow(script);
  o.faults.injected.start_s = window->first;
  o.faults.injected.end_s = window->second;
  const SimulatedDevice truthDevice(o);
  const SimulatedRecording r = simulateRecording(o, kTrialSeconds);
  PipelineOptions po;
  po.pose = PoseMethod::LeastSquares;
  Pipeline pipeline(o.profile, po);
  PipelineOutput out;
  pipeline.feed(r.bytes, 0, out);
  pipeline.finish(out);
  Trial t;
  t.profile = o.profile;
  t.samples = crossCheckSamples(out.samples);
  for (const TruthSample& s : r.truth) {
    if (!s.sent) continue;
    t.truth.push_back(truthDevice.T_base_platform(s.angles));
    t.slip.push_back(truthDevice.T_base_slippedBase(s.time_s));
  }
  device::CrossCheckOptions co;
  co.wireNoise_mm = o.wireNoise_mm;
  co.ewmaAlpha = o.alpha_q8 / 256.0;
  t.check = device::crossCheckTrial(o.profile, t.samples, co);
  return t;
}

// Σ of squared vertex errors (A, B, C; mm²) and the count of the poses used.
struct Error {
  double sum2 = 0.0;
  int used = 0;
  double rms() const { return used ? std::sqrt(sum2 / (3.0 * used)) : NAN; }
};

Error usedPoseError(const Trial& t, const std::vector<device::SampleUse>& use,
                    const std::vector<Eigen::Isometry3d>& poses) {
  Error e;
  for (std::size_t i = 0; i < t.samples.size() && i < t.truth.size(); ++i) {
    if (!t.samples[i].poseOk || use[i] == device::SampleUse::LeftOut) continue;
    const kinematics::PlatformPoints v = t.profile.verticesAt(poses[i]);
    const kinematics::PlatformPoints w = t.profile.verticesAt(t.truth[i]);
    e.sum2 += (v.A - w.A).squaredNorm() + (v.B - w.B).squaredNorm() + (v.C - w.C).squaredNorm();
    ++e.used;
  }
  return e;
}

// TURMELL_REPAIR_TRIALS=N runs the documented, longer study per wire (docs/device.md).
constexpr const char* kTrialsVariable = "TURMELL_REPAIR_TRIALS";

struct Tally {
  Error clean, all, excluded, repaired[3];
  int flagged = 0, left[3] = {0, 0, 0}, fixed[3] = {0, 0, 0}, refused = 0;
  double chosen_ms = 0.0;  // the time repairNamedWire took with the chosen span (printed)
  int trials = 0;
};

constexpr device::RepairSpan kSpans[] = {device::RepairSpan::Flagged, device::RepairSpan::FromOnset,
                                         device::RepairSpan::FromOnsetToEnd};
constexpr const char* kSpanNames[] = {"flagged", "from onset", "onset to end"};
constexpr int kChosen = 1;  // WireRepairOptions' default, RepairSpan::FromOnset

void add(Error& to, const Error& e) {
  to.sum2 += e.sum2;
  to.used += e.used;
}

void tally(Tally& t, const Trial& clean, const Trial& f) {
  const std::vector<device::SampleUse> all(f.samples.size(), device::SampleUse::Used);
  std::vector<Eigen::Isometry3d> cleanPoses, faultPoses;
  for (const auto& s : clean.samples) cleanPoses.push_back(s.T_base_platform);
  for (const auto& s : f.samples) faultPoses.push_back(s.T_base_platform);
  add(t.clean,
      usedPoseError(clean,
                    std::vector<device::SampleUse>(clean.samples.size(), device::SampleUse::Used),
                    cleanPoses));
  add(t.all, usedPoseError(f, all, faultPoses));
  const std::vector<bool> ex = device::excludedSamples(f.check);
  std::vector<device::SampleUse> exUse(ex.size());
  for (std::size_t k = 0; k < ex.size(); ++k)
    exUse[k] = ex[k] ? device::SampleUse::LeftOut : device::SampleUse::Used;
  add(t.excluded, usedPoseError(f, exUse, faultPoses));
  t.flagged += static_cast<int>(std::count(ex.begin(), ex.end(), true));
  for (int s = 0; s < 3; ++s) {
    device::WireRepairOptions ro;
    ro.span = kSpans[s];
    QElapsedTimer timer;
    timer.start();
    const device::WireRepair r = device::repairNamedWire(f.profile, f.samples, f.check, ro);
    if (s == kChosen) {
      t.chosen_ms += static_cast<double>(timer.nsecsElapsed()) * 1e-6;
      ++t.trials;
    }
    add(t.repaired[s], usedPoseError(f, r.use, r.T_base_platform));
    t.left[s] += r.leftOut;
    t.fixed[s] += r.repaired;
    if (s == kChosen) t.refused += r.illConditioned;
  }
}

// Per wire, a slack and a snag (flexion and inversion trials in turn; TURMELL_REPAIR_TRIALS=N
// runs N of each per wire): the RMS vertex error (A, B, C) of the poses the fit would use —
// all seven-wire poses, the exclusion's, or re-solved over each span — against the clean trial
// of the same seed. Where the six wires fix the pose the repair keeps the movement and stays
// within 1.5× of the clean trial's error; where they do not it refuses, and never leaves out
// more than the exclusion.
TEST(WireRepair, ResolvedPosesOfANamedWireStayNearTheCleanTrials) {
  const int perWire = test::studySize(kTrialsVariable, 1);
  const InjectedFault faults[] = {InjectedFault::Slack, InjectedFault::Snag};
  Tally tallies[2][device::kSensorCount];
  for (int wire = 0; wire < device::kSensorCount; ++wire) {
    for (int i = 0; i < perWire; ++i) {
      const TrialKind kind = (wire + i) % 2 == 0 ? TrialKind::Flexion : TrialKind::Inversion;
      const std::uint64_t seed =
          6000 + 100 * static_cast<std::uint64_t>(wire) + static_cast<std::uint64_t>(i);
      const Trial clean = runTrial(InjectedFault::None, wire, kind, seed);
      for (int k = 0; k < 2; ++k) {
        const Trial f = runTrial(faults[k], wire, kind, seed);
        ASSERT_TRUE(f.check.available) << f.check.reason.toStdString();
        ASSERT_EQ(f.truth.size(), f.samples.size());
        tally(tallies[k][wire], clean, f);
      }
    }
  }
  int repairedWires = 0;
  for (int k = 0; k < 2; ++k) {
    for (int wire = 0; wire < device::kSensorCount; ++wire) {
      const Tally& t = tallies[k][wire];
      const char* name = injectedFaultName(faults[k]);
      std::printf("%-5s %s: clean %.3f mm; 7 wires %.3f; excluded %.3f (%d out)", name,
                  device::defaultDeviceProfile()
                      .sensors[static_cast<std::size_t>(wire)]
                      .id.toStdString()
                      .c_str(),
                  t.clean.rms(), t.all.rms(), t.excluded.rms(), t.flagged);
      for (int s = 0; s < 3; ++s)
        std::printf("; %s %.3f (%d re-solved, %d out)", kSpanNames[s], t.repaired[s].rms(),
                    t.fixed[s], t.left[s]);
      std::printf("; refused %d; %.1f ms per trial\n", t.refused, t.chosen_ms / t.trials);
      EXPECT_LE(t.left[kChosen], t.flagged) << name << " wire " << wire;
      // A wire the six others replace (at least 90 % of what the exclusion left out re-solved).
      if (t.fixed[kChosen] >= 0.9 * t.flagged) {
        ++repairedWires;
        EXPECT_LE(t.repaired[kChosen].rms(), 1.5 * t.clean.rms()) << name << " wire " << wire;
      }
    }
  }
  // The wires whose six others fix the pose (docs/device.md): l1M1, l3M1, l1M3, l2M3.
  EXPECT_GE(repairedWires, 6);
}

// A base slip re-expressed (device::reframeBaseSlip) on flexion and inversion trials through the
// real data path: the base gyro's rotation matches the simulator's slip sample by sample, the
// slip's progress matches its ramp, and the stored vertices turned back by it and shifted by
// progress × the slip's true translation land where the clean trial's do. What the fit must
// still estimate is that one translation (analysis::LabelledPose::offsetGroup).
TEST(SlipReframe, TheBaseGyroTurnsASlippedTrialBackIntoItsStartingFrame) {
  const FaultInjection defaults;
  const Eigen::Vector3d axis = defaults.slipAxis_base.normalized();
  for (const TrialKind kind : {TrialKind::Flexion, TrialKind::Inversion}) {
    SCOPED_TRACE(trialKindName(kind));
    const std::uint64_t seed = kind == TrialKind::Flexion ? 7101 : 7102;
    const Trial clean = runTrial(InjectedFault::None, 0, kind, seed);
    const Trial f = runTrial(InjectedFault::BaseSlip, 0, kind, seed);
    ASSERT_TRUE(f.check.available) << f.check.reason.toStdString();
    ASSERT_EQ(f.slip.size(), f.samples.size());
    const device::SlipReframe r = device::reframeBaseSlip(f.check);
    ASSERT_TRUE(r.applied) << r.reason.toStdString();
    EXPECT_NEAR(r.rotation_deg, defaults.slipRotation_deg, 0.1);
    EXPECT_LT(std::acos(std::min(1.0, r.axis_base.dot(axis))) * 180.0 / M_PI, 2.0);
    EXPECT_LT(r.axisWander_deg, 5.0);
    EXPECT_GT(r.reframed, static_cast<int>(f.samples.size()) - 20);

    double worstRotation_deg = 0.0, worstProgress = 0.0;
    Error reframed, stored, cleanError;
    for (std::size_t i = 0; i < f.samples.size(); ++i) {
      const Eigen::Isometry3d& S = f.slip[i];
      worstRotation_deg = std::max(
          worstRotation_deg,
          Eigen::AngleAxisd(r.R_start_base[i] * S.linear().transpose()).angle() * 180.0 / M_PI);
      const double ramp =
          Eigen::AngleAxisd(S.linear()).angle() * 180.0 / M_PI / defaults.slipRotation_deg;
      worstProgress = std::max(worstProgress, std::abs(r.progress[i] - ramp));
      if (!f.samples[i].poseOk || r.leftOut[i]) continue;
      const kinematics::PlatformPoints v = f.profile.verticesAt(f.samples[i].T_base_platform);
      const kinematics::PlatformPoints w = f.profile.verticesAt(f.truth[i]);
      const Eigen::Vector3d shift = r.progress[i] * defaults.slipShift_base;
      const Eigen::Matrix3d& R = r.R_start_base[i];
      reframed.sum2 += (R * v.A + shift - w.A).squaredNorm() +
                       (R * v.B + shift - w.B).squaredNorm() +
                       (R * v.C + shift - w.C).squaredNorm();
      ++reframed.used;
      stored.sum2 +=
          (v.A - w.A).squaredNorm() + (v.B - w.B).squaredNorm() + (v.C - w.C).squaredNorm();
      ++stored.used;
    }
    std::vector<Eigen::Isometry3d> cleanPoses;
    for (const auto& s : clean.samples) cleanPoses.push_back(s.T_base_platform);
    cleanError = usedPoseError(
        clean, std::vector<device::SampleUse>(clean.samples.size(), device::SampleUse::Used),
        cleanPoses);
    std::printf(
        "%s: slip %.2f deg, wander %.1f deg, worst rotation error %.3f deg, worst "
        "progress error %.3f; vertex RMS turned back %.3f mm, as stored %.3f mm, clean "
        "%.3f mm\n",
        trialKindName(kind), r.rotation_deg, r.axisWander_deg, worstRotation_deg, worstProgress,
        reframed.rms(), stored.rms(), cleanError.rms());
    EXPECT_LT(worstRotation_deg, 0.1);
    EXPECT_LT(worstProgress, 0.05);
    EXPECT_LT(reframed.rms(), 1.3 * cleanError.rms());
    EXPECT_GT(stored.rms(), 3.0 * cleanError.rms());
  }
  // Nothing to re-express in a clean trial, nor in a wire fault's.
  const Trial clean = runTrial(InjectedFault::None, 0, TrialKind::Flexion, 7103);
  EXPECT_FALSE(device::reframeBaseSlip(clean.check).applied);
  EXPECT_EQ(device::reframeBaseSlip(clean.check).reason.toStdString(), "no base slip");
  const Trial snag = runTrial(InjectedFault::Snag, 5, TrialKind::Flexion, 7103);
  ASSERT_FALSE(snag.check.faults.empty());
  EXPECT_FALSE(device::reframeBaseSlip(snag.check).applied);
}

// How the analysis uses each sample (device::analysisUse). With the fusion on (not the default,
// docs/device.md), every sample the check passed takes the pose the wires and the IMUs' rotation
// give together, closer to the truth at vertex C (the worst-conditioned vertex) than the wires'
// own, and a slip's samples are fused, then turned back; by default the wires' poses are kept as
// they are.
TEST(AnalysisUse, TheSamplesTheCheckPassedTakeTheFusedPose) {
  device::CrossCheckOptions fuse;
  fuse.fuseImuRotation = true;
  const device::CrossCheckOptions wiresOnly;  // the default
  for (const TrialKind kind : {TrialKind::Flexion, TrialKind::Inversion}) {
    SCOPED_TRACE(trialKindName(kind));
    const Trial t =
        runTrial(InjectedFault::None, 0, kind, kind == TrialKind::Flexion ? 7201 : 7202);
    ASSERT_TRUE(t.check.clean()) << t.check.reason.toStdString();
    const device::AnalysisUse fused = device::analysisUse(t.profile, t.samples, t.check, fuse);
    const device::AnalysisUse plain = device::analysisUse(t.profile, t.samples, t.check, wiresOnly);
    int checked = 0;
    for (const device::SampleCheck& c : t.check.perSample) checked += c.checked && !c.flagged;
    EXPECT_EQ(fused.fused, checked);
    EXPECT_EQ(fused.leftOut, 0);
    EXPECT_EQ(plain.fused, 0);
    EXPECT_EQ(plain.used, static_cast<int>(t.samples.size()));
    const Eigen::Vector3d C = t.profile.platform_platform.C;
    double wire2 = 0.0, fused2 = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      ASSERT_TRUE(plain.T_base_platform[i].isApprox(t.samples[i].T_base_platform));
      if (fused.use[i] != device::SampleUse::Fused) continue;
      const Eigen::Vector3d truth = t.truth[i] * C;
      wire2 += (t.samples[i].T_base_platform * C - truth).squaredNorm();
      fused2 += (fused.T_base_platform[i] * C - truth).squaredNorm();
      ++n;
    }
    ASSERT_GT(n, 0);
    const double wire = std::sqrt(wire2 / n), withImu = std::sqrt(fused2 / n);
    std::printf("%s: vertex C RMS %.3f mm from the wires, %.3f mm fused (%d samples)\n",
                trialKindName(kind), wire, withImu, n);
    EXPECT_LT(withImu, 0.85 * wire);
  }
  const Trial slip = runTrial(InjectedFault::BaseSlip, 0, TrialKind::Flexion, 7203);
  const device::AnalysisUse u = device::analysisUse(slip.profile, slip.samples, slip.check, fuse);
  ASSERT_TRUE(u.reframe.applied) << u.reframe.reason.toStdString();
  EXPECT_EQ(u.reframed + u.leftOut, static_cast<int>(slip.samples.size()));
  EXPECT_GT(u.fused, u.reframed - 20);
  for (std::size_t i = 0; i < slip.samples.size(); ++i) {
    if (u.use[i] == device::SampleUse::LeftOut) {
      EXPECT_FALSE(u.slipProgress[i]);
      continue;
    }
    ASSERT_TRUE(u.slipProgress[i]);
    if (u.use[i] != device::SampleUse::Fused) continue;
    const Eigen::Matrix3d R = u.reframe.R_start_base[i] * slip.check.perSample[i].T_fused.linear();
    ASSERT_TRUE(u.T_base_platform[i].linear().isApprox(R));
  }
}

}  // namespace
}  // namespace turmell::acquisition
