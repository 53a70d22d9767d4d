// The per-process cache of stored trials' IMU checks (session::checkStoredTrial): a trial read
// again gives the check it gave before, and any change to what the check reads (a stored
// sample, the options) is checked anew rather than answered from the cache.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QSqlError>
#include <QSqlQuery>
#include <cstdio>

#include "FaultedSession.h"
#include "turmell/session/TrialImuCheck.h"

namespace turmell::session {
namespace {

// The first complete trial of `kind` in the demo session, 0 when there is none.
qint64 trialOf(const FaultedSession& s, storage::TrialKind kind) {
  for (const storage::Trial& t : s.records->trialsOfSession(s.demo.sessionId))
    if (t.kind == kind && t.status == storage::TrialStatus::Complete) return t.id;
  return 0;
}

void expectSameCheck(const StoredTrialCheck& a, const StoredTrialCheck& b) {
  EXPECT_EQ(a.available, b.available);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.flaggedSamples, b.flaggedSamples);
  EXPECT_EQ(a.excludedSequences, b.excludedSequences);
  ASSERT_EQ(a.storedFaults.size(), b.storedFaults.size());
  for (std::size_t i = 0; i < a.storedFaults.size(); ++i) {
    EXPECT_EQ(a.storedFaults[i].fault.kind, b.storedFaults[i].fault.kind);
    EXPECT_EQ(a.storedFaults[i].sensorId, b.storedFaults[i].sensorId);
  }
  EXPECT_EQ(device::toJson(a.profile), device::toJson(b.profile));
  EXPECT_EQ(a.repairedWithout, b.repairedWithout);
  EXPECT_EQ(a.repairedPoses.size(), b.repairedPoses.size());
  ASSERT_EQ(a.fusedPoses.size(), b.fusedPoses.size());
  for (std::size_t i = 0; i < a.fusedPoses.size(); ++i) {
    EXPECT_EQ(a.fusedPoses[i].deviceSequence, b.fusedPoses[i].deviceSequence);
    EXPECT_EQ(a.fusedPoses[i].C_mm, b.fusedPoses[i].C_mm);
  }
}

TEST(TrialCheckCache, ATrialReadAgainGivesTheCheckAFreshComputationGives) {
  FaultedSession s(21, acquisition::InjectedFault::None);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
  const qint64 trial = trialOf(s, storage::TrialKind::Flexion);
  ASSERT_GT(trial, 0);
  // Options no other caller uses, equivalent to the defaults for an 8 s trial: a cache miss, so
  // computed here.
  device::CrossCheckOptions fresh;
  fresh.minTrial_s = 0.999;
  QElapsedTimer timer;
  timer.start();
  const StoredTrialCheck computed = checkStoredTrial(*s.records, trial, fresh);
  const double computed_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  timer.restart();
  const StoredTrialCheck again = checkStoredTrial(*s.records, trial, fresh);
  const double again_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  ASSERT_TRUE(computed.available) << computed.reason.toStdString();
  EXPECT_GT(computed.samples, 1000);
  expectSameCheck(computed, again);
  // The default options (the analysis's): the same verdict on this clean trial.
  expectSameCheck(computed, checkStoredTrial(*s.records, trial));
  std::printf("check of a stored %d-sample trial: %.1f ms computed, %.1f ms from the cache\n",
              computed.samples, computed_ms, again_ms);
}

TEST(TrialCheckCache, AStoredSampleChangedIsCheckedAnew) {
  FaultedSession s(22, acquisition::InjectedFault::None);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
  const qint64 trial = trialOf(s, storage::TrialKind::Inversion);
  ASSERT_GT(trial, 0);
  const StoredTrialCheck before = checkStoredTrial(*s.records, trial);
  ASSERT_TRUE(before.available) << before.reason.toStdString();
  ASSERT_TRUE(before.storedFaults.empty()) << describeFaults(before.storedFaults).toStdString();

  // Behind the application's back: the shank base's gyro reads 30 °/s more about z for one
  // second (200 samples) in the middle of the trial, a turn of 30° the wires do not show.
  QSqlQuery q(s.db->connection());
  ASSERT_TRUE(q.exec(QStringLiteral("UPDATE samples SET imu1_gz_dps = imu1_gz_dps + 30 WHERE "
                                    "trial_id = %1 AND id IN (SELECT id FROM samples WHERE "
                                    "trial_id = %1 ORDER BY device_seq LIMIT 200 OFFSET 600)")
                         .arg(trial)))
      << q.lastError().text().toStdString();
  ASSERT_EQ(q.numRowsAffected(), 200);

  const StoredTrialCheck after = checkStoredTrial(*s.records, trial);
  ASSERT_TRUE(after.available) << after.reason.toStdString();
  EXPECT_FALSE(after.storedFaults.empty())
      << "a 30° turn of the base's gyro went unseen: the check came from the cache";
  EXPECT_GT(after.flaggedSamples, before.flaggedSamples);
}

TEST(TrialCheckCache, OtherOptionsAreCheckedWithThoseOptions) {
  FaultedSession s(23, acquisition::InjectedFault::None);
  ASSERT_TRUE(s.demo.ok()) << s.demo.error.toStdString();
  const qint64 trial = trialOf(s, storage::TrialKind::Flexion);
  ASSERT_GT(trial, 0);
  const StoredTrialCheck usual = checkStoredTrial(*s.records, trial);
  ASSERT_TRUE(usual.available) << usual.reason.toStdString();
  // A trial counts as too short to check below minTrial_s: with a minimum longer than the
  // trial, the same trial is not checked — an answer the cache must not give for the defaults,
  // nor the defaults' answer for these.
  device::CrossCheckOptions strict;
  strict.minTrial_s = 3600.0;
  const StoredTrialCheck tooShort = checkStoredTrial(*s.records, trial, strict);
  EXPECT_FALSE(tooShort.available);
  EXPECT_FALSE(tooShort.reason.isEmpty());
  EXPECT_TRUE(checkStoredTrial(*s.records, trial).available);
  // With the fusion: the same verdict and a fused pose per sample, and none for the defaults
  // from the check made with it.
  EXPECT_TRUE(usual.fusedPoses.empty());
  device::CrossCheckOptions fusing;
  fusing.fuseImuRotation = true;
  const StoredTrialCheck fused = checkStoredTrial(*s.records, trial, fusing);
  ASSERT_TRUE(fused.available);
  EXPECT_EQ(fused.flaggedSamples, usual.flaggedSamples);
  EXPECT_GT(fused.fusedPoses.size(), static_cast<std::size_t>(fused.samples - 5));
  EXPECT_TRUE(checkStoredTrial(*s.records, trial).fusedPoses.empty());
}

}  // namespace
}  // namespace turmell::session
