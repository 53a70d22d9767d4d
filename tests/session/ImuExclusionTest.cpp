// The axis fit leaves out what the IMUs flagged, or re-solves a named wire's samples without
// it, through the real data path: simulated device bytes → decoder → pipeline (least-squares
// poses) → capture writer → stored trial → the IMU check recomputed from the stored samples
// (session::checkStoredTrial) → readSessionInput → fit. The truth is the simulator's: the
// injected fault and the simulated ankle's axes.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <vector>

#include "FaultedSession.h"
#include "StudySize.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/report/C3dExport.h"
#include "turmell/session/DemoSession.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/storage/Database.h"

namespace turmell::session {
namespace {

const TrialImuSummary* faultedTrial(const std::vector<TrialImuSummary>& checks) {
  for (const TrialImuSummary& c : checks)
    if (!c.faults.empty()) return &c;
  return nullptr;
}

// A slack on l3M1, whose six other wires fix the pose: its samples are re-solved without it and
// used, in the fit, the export, the C3D and the result alike; nothing of the movement is lost.
TEST(ImuExclusion, ANamedWireIsResolvedWithoutItInTheFitTheExportAndTheC3d) {
  FaultedSession s(3, acquisition::InjectedFault::Slack, 2);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();

  const SessionInput used = readSessionInput(*s.records, s.demo.sessionId);
  const SessionInput all = readSessionInput(*s.records, s.demo.sessionId, ImuExclusion::Ignore);
  ASSERT_TRUE(used.ok() && all.ok());
  ASSERT_EQ(used.imuChecks.size(), used.trialIds.size());
  const TrialImuSummary* faulted = faultedTrial(used.imuChecks);
  ASSERT_NE(faulted, nullptr) << "the slack wire is found in the stored trial";
  const device::DeviceProfile profile = device::defaultDeviceProfile();
  EXPECT_EQ(faulted->faults.front().fault.kind, device::ImuFaultKind::WireSlack);
  EXPECT_EQ(faulted->faults.front().sensorId, profile.sensors[2].id);
  EXPECT_GT(faulted->repairedSamples, 800) << "the movement is kept";
  EXPECT_EQ(faulted->repairedWithout, profile.sensors[2].id);
  EXPECT_LT(faulted->excludedSamples, faulted->repairedSamples / 10);
  EXPECT_TRUE(
      describeImuCheck(*faulted).contains(QStringLiteral("re-solved without wire %1 for %2 samples")
                                              .arg(profile.sensors[2].id)
                                              .arg(faulted->repairedSamples)))
      << describeImuCheck(*faulted).toStdString();
  // The re-solved poses replace the stored ones: the same count of poses, different vertices
  // where re-solved; ImuExclusion::Ignore keeps the stored poses as they are.
  std::size_t changed = 0;
  {
    std::size_t u = 0;
    for (std::size_t a = 0; a < all.poses.size() && u < used.poses.size(); ++a) {
      if (!(all.poses[a].points.A == used.poses[u].points.A) &&
          !(all.poses[a].points.C == used.poses[u].points.C))
        ++changed;
      ++u;
    }
  }
  if (faulted->excludedSamples == 0) {
    EXPECT_EQ(changed, static_cast<std::size_t>(faulted->repairedSamples));
  }
  for (const TrialImuSummary& c : all.imuChecks) EXPECT_EQ(c.repairedSamples, 0);
  int excluded = 0;
  for (const TrialImuSummary& c : used.imuChecks) {
    EXPECT_TRUE(c.checked) << c.reason.toStdString();
    if (c.faults.empty()) {
      EXPECT_EQ(c.excludedSamples, 0) << "trial " << c.trialId;
    }
    excluded += c.excludedSamples;
  }
  EXPECT_EQ(used.poses.size() + static_cast<std::size_t>(excluded), all.poses.size());

  // The export (sessionPoses) and the C3D export hold exactly the fit's poses.
  const auto exported = sessionPoses(*s.records, s.demo.sessionId);
  ASSERT_EQ(exported.size(), used.poses.size());
  for (std::size_t i = 0; i < exported.size(); ++i)
    ASSERT_EQ(exported[i].points.C, used.poses[i].points.C) << i;
  QString error;
  const auto c3d = report::sessionC3d(*s.records, s.demo.sessionId, std::nullopt, &error);
  ASSERT_TRUE(c3d) << error.toStdString();
  EXPECT_EQ(c3d->frames.size(), used.poses.size());

  // The stored result lists the fault and what was left out.
  const auto result = s.records->result(s.demo.resultId);
  ASSERT_TRUE(result);
  const QJsonObject parameters = QJsonDocument::fromJson(result->parameters.toUtf8()).object();
  EXPECT_LE(parameters.value(QLatin1String("poses")).toInt(), static_cast<int>(used.poses.size()));
  const QJsonObject imu = parameters.value(QLatin1String("imu_check")).toObject();
  EXPECT_EQ(imu.value(QLatin1String("excluded_samples")).toInt(), excluded);
  EXPECT_EQ(imu.value(QLatin1String("repaired_samples")).toInt(), faulted->repairedSamples);
  EXPECT_EQ(imu.value(QLatin1String("unchecked_trials")).toInt(), 0);
  const std::vector<TrialImuSummary> back = imuCheckOfResult(*result);
  ASSERT_EQ(back.size(), used.imuChecks.size());
  const TrialImuSummary* stored = faultedTrial(back);
  ASSERT_NE(stored, nullptr);
  EXPECT_EQ(stored->trialId, faulted->trialId);
  EXPECT_EQ(stored->excludedSamples, faulted->excludedSamples);
  EXPECT_EQ(stored->repairedSamples, faulted->repairedSamples);
  EXPECT_EQ(stored->repairedWithout, profile.sensors[2].id);
  EXPECT_EQ(stored->faults.front().sensorId, profile.sensors[2].id);
  EXPECT_LT(stored->faults.front().first_s, stored->faults.front().last_s);
  EXPECT_EQ(s.demo.analysisImuChecks.size(), used.imuChecks.size());
}

// A slack on l2M1: without it A keeps two wires and the six barely fix the pose (worst vertex
// gain 48 at home against 17 for the seven anywhere in ±20°), so its flagged samples stay out
// and the check says why.
TEST(ImuExclusion, AWireTheOthersCannotReplaceStaysLeftOut) {
  FaultedSession s(5, acquisition::InjectedFault::Slack, 1);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
  const SessionInput used = readSessionInput(*s.records, s.demo.sessionId);
  const TrialImuSummary* faulted = faultedTrial(used.imuChecks);
  ASSERT_NE(faulted, nullptr);
  EXPECT_EQ(faulted->faults.front().sensorId, device::defaultDeviceProfile().sensors[1].id);
  EXPECT_GT(faulted->excludedSamples, 500);
  EXPECT_GT(faulted->repairRefused, 500);
  EXPECT_LT(faulted->repairedSamples, faulted->excludedSamples);
  const QString line = describeImuCheck(*faulted);
  EXPECT_TRUE(line.contains(QStringLiteral("samples left out of the fit"))) << line.toStdString();
  EXPECT_TRUE(line.contains(QStringLiteral("the six other wires do not fix the pose")))
      << line.toStdString();
}

TEST(ImuExclusion, ACleanSessionLosesNoSample) {
  FaultedSession s(4, acquisition::InjectedFault::None);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
  const SessionInput used = readSessionInput(*s.records, s.demo.sessionId);
  const SessionInput all = readSessionInput(*s.records, s.demo.sessionId, ImuExclusion::Ignore);
  EXPECT_EQ(used.poses.size(), all.poses.size());
  for (const TrialImuSummary& c : used.imuChecks) {
    EXPECT_TRUE(c.checked);
    EXPECT_TRUE(c.faults.empty()) << describeFaults(c.faults).toStdString();
    EXPECT_EQ(c.excludedSamples, 0);
    EXPECT_EQ(c.repairedSamples, 0);
  }
}

TEST(ImuExclusion, ATrialWithoutImuDataIsUsedWholeAndSaysSo) {
  FaultedSession s(6, acquisition::InjectedFault::None);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
  // Old data without IMUs: the stored IMU readings of the first trial are zero.
  const qint64 trial = s.demo.trialIds.front();
  QSqlQuery q(s.db->connection());
  ASSERT_TRUE(q.exec(QStringLiteral("UPDATE samples SET imu1_ax_mps2 = 0, imu1_ay_mps2 = 0, "
                                    "imu1_az_mps2 = 0, imu2_ax_mps2 = 0, imu2_ay_mps2 = 0, "
                                    "imu2_az_mps2 = 0 WHERE trial_id = %1")
                         .arg(trial)))
      << q.lastError().text().toStdString();
  const SessionInput used = readSessionInput(*s.records, s.demo.sessionId);
  ASSERT_FALSE(used.imuChecks.empty());
  const TrialImuSummary& c = used.imuChecks.front();
  EXPECT_EQ(c.trialId, trial);
  EXPECT_FALSE(c.checked);
  EXPECT_FALSE(c.reason.isEmpty());
  EXPECT_EQ(c.excludedSamples, 0);
  EXPECT_GT(c.okPoses, 0);
  EXPECT_TRUE(describeImuCheck(c).contains(QLatin1String("used whole")));
  EXPECT_EQ(imuCheckToJson(used.imuChecks).value(QLatin1String("unchecked_trials")).toInt(), 1);
}

// TURMELL_IMU_SESSION_SEEDS=N runs the documented study over N seeds (docs/device.md).
constexpr const char* kSeedsVariable = "TURMELL_IMU_SESSION_SEEDS";

// The Done-when target: a session with a flagged fault, after exclusion, has axis direction
// errors within 1.5× of the clean session's. One seed's clean error is a random draw that can
// come out near zero (0.02° for TC at seed 12 against 0.41° at seed 11), so the ratio is taken
// on the RMS error over the seeds. Measured over 6 seeds (docs/device.md, "Re-expressing a
// slipped base"): a named slack or snag is re-solved from the six other wires and a base slip
// is turned back by the base gyro's rotation with its translation fitted, so each keeps its
// movement; this asserts the target for all three on both axes, and that what the check does
// is needed (the stored poses' TC error is more than twice the target's for slack and slip).
TEST(ImuExclusion, AxisErrorAfterExcludingAFlaggedFaultStaysNearTheCleanSessions) {
  const int seeds = test::studySize(kSeedsVariable, 2);
  const struct {
    acquisition::InjectedFault kind;
    int sensor;
  } faults[] = {{acquisition::InjectedFault::Slack, 2},
                {acquisition::InjectedFault::Snag, 5},
                {acquisition::InjectedFault::BaseSlip, 0}};
  std::vector<double> cleanTc, cleanSt;
  std::vector<double> tc[3], st[3], wholeTc[3], wholeSt[3];
  for (int i = 0; i < seeds; ++i) {
    const std::uint64_t seed = 11 + static_cast<std::uint64_t>(i);
    FaultedSession clean(seed, acquisition::InjectedFault::None);
    ASSERT_TRUE(clean.demo.ok()) << clean.demo.error.toStdString();
    const AxisErrors c = axisErrors(clean.demo.fit);
    cleanTc.push_back(c.tc);
    cleanSt.push_back(c.st);
    std::printf("seed %llu clean    :                   TC %.3f ST %.3f deg\n",
                static_cast<unsigned long long>(seed), c.tc, c.st);
    for (std::size_t k = 0; k < std::size(faults); ++k) {
      const auto& f = faults[k];
      SCOPED_TRACE(testing::Message()
                   << "seed " << seed << ", " << acquisition::injectedFaultName(f.kind));
      FaultedSession s(seed, f.kind, f.sensor);
      ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
      const TrialImuSummary* flagged = faultedTrial(s.demo.analysisImuChecks);
      ASSERT_NE(flagged, nullptr) << "the fault is flagged";
      if (f.kind != acquisition::InjectedFault::BaseSlip) {
        EXPECT_GT(flagged->repairedSamples, 700) << "re-solved without the wire";
      } else {
        EXPECT_GT(flagged->reframedSamples, 1500) << "turned back by the base gyro";
        EXPECT_EQ(flagged->excludedSamples, 0);
        EXPECT_NEAR(flagged->slipRotation_deg, 3.0, 0.15);
        ASSERT_EQ(s.demo.fit.offsets_mm.size(), 1u) << "one slip translation fitted";
        // The simulator's slip shifts the base by (0, 2, −2) mm (FaultInjection).
        EXPECT_LT((s.demo.fit.offsets_mm.front().second - Eigen::Vector3d(0.0, 2.0, -2.0)).norm(),
                  0.5);
      }
      const AxisErrors e = axisErrors(s.demo.fit);
      const AnalysisOutcome whole =
          analyseSession(*s.records, s.demo.sessionId, {}, false, ImuExclusion::Ignore);
      ASSERT_TRUE(whole.ok()) << whole.error.toStdString();
      const AxisErrors w = axisErrors(whole.fit);
      tc[k].push_back(e.tc);
      st[k].push_back(e.st);
      wholeTc[k].push_back(w.tc);
      wholeSt[k].push_back(w.st);
      std::printf(
          "seed %llu %-9s: %4d re-solved, %4d turned back, %4d of %4d left out, TC %.3f ST %.3f "
          "deg; as stored TC %.3f ST %.3f deg\n",
          static_cast<unsigned long long>(seed), acquisition::injectedFaultName(f.kind),
          flagged->repairedSamples, flagged->reframedSamples, flagged->excludedSamples,
          flagged->okPoses, e.tc, e.st, w.tc, w.st);
      if (!s.demo.fit.offsets_mm.empty()) {
        const Eigen::Vector3d o = s.demo.fit.offsets_mm.front().second;
        std::printf("    slip translation fitted (%.2f, %.2f, %.2f) mm\n", o.x(), o.y(), o.z());
      }
    }
  }
  std::printf("RMS over %d seeds: clean TC %.3f ST %.3f deg\n", seeds, rms(cleanTc), rms(cleanSt));
  for (std::size_t k = 0; k < std::size(faults); ++k) {
    std::printf(
        "  %-9s as the check uses it: TC %.3f (%.2fx) ST %.3f (%.2fx); as stored TC %.3f (%.2fx) "
        "ST %.3f (%.2fx)\n",
        acquisition::injectedFaultName(faults[k].kind), rms(tc[k]), rms(tc[k]) / rms(cleanTc),
        rms(st[k]), rms(st[k]) / rms(cleanSt), rms(wholeTc[k]), rms(wholeTc[k]) / rms(cleanTc),
        rms(wholeSt[k]), rms(wholeSt[k]) / rms(cleanSt));
    const char* name = acquisition::injectedFaultName(faults[k].kind);
    EXPECT_LE(rms(st[k]), 1.5 * rms(cleanSt)) << name;
    EXPECT_LE(rms(tc[k]), 1.5 * rms(cleanTc)) << name;
    if (faults[k].kind != acquisition::InjectedFault::Snag) {
      EXPECT_GE(rms(wholeTc[k]), 3.0 * rms(cleanTc)) << name;
    }
  }
}

// What the recomputed check costs the analysis's read of a session (printed, not asserted).
TEST(ImuExclusion, ReportsWhatTheCheckCostsTheSessionRead) {
  FaultedSession s(7, acquisition::InjectedFault::None);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
  QElapsedTimer timer;
  timer.start();
  std::size_t plain = 0;
  for (const storage::Trial& t : s.records->trialsOfSession(s.demo.sessionId))
    for (const storage::PoseRecord& p : s.records->poses(t.id)) plain += isUsedPose(p) ? 1 : 0;
  const double plain_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  timer.restart();
  const SessionInput in = readSessionInput(*s.records, s.demo.sessionId);
  const double checked_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  EXPECT_EQ(in.poses.size(), plain);
  std::printf("read of %zu poses: %.1f ms without the IMU check, %.1f ms with it\n", plain,
              plain_ms, checked_ms);
}

}  // namespace
}  // namespace turmell::session
