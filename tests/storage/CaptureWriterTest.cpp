#include <gtest/gtest.h>

#include <QDateTime>
#include <QProcess>
#include <QSqlQuery>
#include <QThread>
#include <thread>

#include "StorageTestSupport.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/CaptureWriter.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

class Capture : public BackendTest {
 protected:
  qint64 newTrial(ClinicalRecords& records, TrialKind kind = TrialKind::Flexion) {
    if (m_sessionId == 0) {
      const qint64 pid = records.addPatient(samplePatient("H-1", "Anna")).id;
      Session s;
      s.patientId = pid;
      s.startedAt = QDateTime::currentDateTimeUtc();
      m_sessionId = records.addSession(s).id;
    }
    const WriteResult t =
        records.beginTrial(m_sessionId, kind, QDateTime::currentMSecsSinceEpoch());
    EXPECT_TRUE(t) << t.error.toStdString();
    return t.id;
  }
  qint64 m_sessionId = 0;
};

TEST_P(Capture, StoresEverySampleAndPoseFromAnotherThreadAndEndsTheTrial) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const qint64 trial = newTrial(records);
  CaptureWriter writer(m_config, trial);
  const qint64 t0 = QDateTime::currentMSecsSinceEpoch();
  std::thread source([&] {
    for (int i = 0; i < 600; ++i) {
      writer.push(syntheticSample(i, t0 + i * 5));
      if (i % 2 == 0) {
        PoseRecord p;
        p.deviceSequence = i;
        p.hostTime_ms = t0 + i * 5;
        p.A_mm = Eigen::Vector3d(i, 1.5, -280.0);
        p.B_mm = Eigen::Vector3d(-30.0, i * 0.5, -281.0);
        p.C_mm = Eigen::Vector3d(5.0, 40.0, -i * 0.25);
        p.rms_mm = 0.05;
        writer.push(p);
      }
      if (i % 100 == 0) QThread::msleep(20);
    }
  });
  source.join();
  const CaptureSummary summary = writer.finish(TrialStatus::Complete);
  EXPECT_TRUE(summary.error.isEmpty()) << summary.error.toStdString();
  EXPECT_EQ(summary.samplesStored, 600);
  EXPECT_EQ(summary.posesStored, 300);
  EXPECT_EQ(summary.samplesLost, 0);
  EXPECT_EQ(summary.finalStatus, TrialStatus::Complete);

  const auto t = records.trial(trial);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->status, TrialStatus::Complete);
  EXPECT_EQ(t->sampleCount, 600);
  EXPECT_EQ(t->endedAt_ms, t0 + 599 * 5);

  const auto samples = records.samples(trial);
  ASSERT_EQ(samples.size(), 600u);
  for (int i : {0, 1, 299, 599}) {
    const RawSample expected = syntheticSample(i, t0 + i * 5);
    const RawSample& s = samples[std::size_t(i)];
    EXPECT_EQ(s.deviceSequence, expected.deviceSequence);
    EXPECT_EQ(s.deviceTime_us, expected.deviceTime_us);
    EXPECT_EQ(s.hostTime_ms, expected.hostTime_ms);
    EXPECT_EQ(s.counts, expected.counts);
    EXPECT_EQ(s.imu1Accel_mps2, expected.imu1Accel_mps2);
    EXPECT_EQ(s.imu2Gyro_dps, expected.imu2Gyro_dps);
    EXPECT_EQ(s.rawFrame, expected.rawFrame);
  }
  const auto poses = records.poses(trial);
  ASSERT_EQ(poses.size(), 300u);
  EXPECT_EQ(poses[10].A_mm, Eigen::Vector3d(20, 1.5, -280.0));
  EXPECT_EQ(poses[10].status, PoseStatus::Ok);
  EXPECT_TRUE(verifyAuditChain(*db).ok);
}

TEST_P(Capture, SamplesAreCommittedWhileTheTrialRuns) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const qint64 trial = newTrial(records);
  CaptureWriter writer(m_config, trial);
  const qint64 t0 = QDateTime::currentMSecsSinceEpoch();
  for (int i = 0; i < 50; ++i) writer.push(syntheticSample(i, t0 + i));
  // Another connection sees them before the trial ends.
  for (int attempt = 0; attempt < 500 && records.samples(trial).size() < 50; ++attempt)
    QThread::msleep(10);
  EXPECT_EQ(records.samples(trial).size(), 50u);
  EXPECT_EQ(records.trial(trial)->status, TrialStatus::Recording);
  writer.finish(TrialStatus::Rejected);
  EXPECT_EQ(records.trial(trial)->status, TrialStatus::Rejected);
}

TEST_P(Capture, TrialWhoseWriterDiedIsMarkedInterruptedAndKept) {
  qint64 trial = 0;
  qint64 lastTime = 0;
  {
    auto db = openOrFail();
    ASSERT_TRUE(db);
    ClinicalRecords records(*db);
    trial = newTrial(records, TrialKind::Inversion);
    CaptureWriter writer(m_config, trial);
    const qint64 t0 = QDateTime::currentMSecsSinceEpoch();
    for (int i = 0; i < 40; ++i) writer.push(syntheticSample(i, lastTime = t0 + i));
    for (int attempt = 0; attempt < 500 && writer.samplesStored() < 40; ++attempt)
      QThread::msleep(10);
    // A crash leaves the trial "recording" with a lease nobody renews (another workstation
    // that went away a minute ago).
    QSqlQuery q(db->connection());
    writer.finish(TrialStatus::Complete);
    // finish() ended it; put it back as a crash would have left it.
    ASSERT_TRUE(q.exec(QString("UPDATE trials SET status = 'recording', ended_at_ms = NULL, "
                               "sample_count = 0 WHERE id = %1")
                           .arg(trial)));
    ASSERT_TRUE(q.exec(QString("INSERT INTO capture_leases (trial_id, host, pid, heartbeat_ms) "
                               "VALUES (%1, 'elsewhere', 1, %2)")
                           .arg(trial)
                           .arg(QDateTime::currentMSecsSinceEpoch() - 60000)));
  }
  OpenReport report;
  auto db = open(&report);
  ASSERT_TRUE(db) << report.message.toStdString();
  ASSERT_EQ(report.recoveredTrials, std::vector<qint64>{trial});
  ClinicalRecords records(*db);
  const auto t = records.trial(trial);
  EXPECT_EQ(t->status, TrialStatus::Interrupted);
  EXPECT_EQ(t->sampleCount, 40);
  EXPECT_EQ(t->endedAt_ms, lastTime);
  EXPECT_EQ(records.samples(trial).size(), 40u);
}

TEST_P(Capture, LiveTrialOfAnotherWriterIsLeftAlone) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const qint64 trial = newTrial(records);
  CaptureWriter writer(m_config, trial);
  writer.push(syntheticSample(0, QDateTime::currentMSecsSinceEpoch()));
  OpenReport report;
  auto second = open(&report);
  ASSERT_TRUE(second);
  EXPECT_TRUE(report.recoveredTrials.empty());
  EXPECT_EQ(records.trial(trial)->status, TrialStatus::Recording);
  writer.finish();
}

TURMELL_BOTH_BACKENDS(Capture);

}  // namespace
}  // namespace turmell::test
