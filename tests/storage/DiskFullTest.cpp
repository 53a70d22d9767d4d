#include <gtest/gtest.h>
#include <unistd.h>

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QThread>
#include <atomic>

#include "StorageTestSupport.h"
#include "turmell/storage/CaptureWriter.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

struct FullDiskOutcome {
  qint64 stored = 0;
  qint64 noticeDelay_ms = -1;  // from the first sample that could not be stored to the notice
  QString message;
};

// Feeds 2 000 samples/s into a new trial until the writer reports a write error (or 20 s pass).
FullDiskOutcome captureUntilFull(const DatabaseConfig& config, CaptureWriterOptions options) {
  FullDiskOutcome out;
  auto db = Database::open(config);
  EXPECT_TRUE(db);
  if (!db) return out;
  ClinicalRecords records(*db);
  const qint64 pid = records.addPatient(samplePatient("H-1", "Anna")).id;
  Session s;
  s.patientId = pid;
  s.startedAt = QDateTime::currentDateTimeUtc();
  const qint64 trial = records
                           .beginTrial(records.addSession(s).id, TrialKind::Neutral,
                                       QDateTime::currentMSecsSinceEpoch())
                           .id;
  EXPECT_GT(trial, 0);

  std::atomic<qint64> noticedAt{0};
  std::vector<qint64> pushTimes;
  CaptureWriter writer(config, trial, options);
  QString message;
  writer.setErrorCallback([&](const QString& m) {
    message = m;
    noticedAt = QDateTime::currentMSecsSinceEpoch();
  });
  QElapsedTimer timer;
  timer.start();
  qint64 seq = 0;
  while (noticedAt.load() == 0 && timer.elapsed() < 20000) {
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    for (int i = 0; i < 2; ++i) {
      RawSample sample = syntheticSample(seq++, now);
      sample.rawFrame = QByteArray(64, char(seq & 0x7f));
      pushTimes.push_back(now);
      writer.push(sample);
    }
    QThread::msleep(1);
  }
  const CaptureSummary summary = writer.finish(TrialStatus::Complete);
  EXPECT_NE(noticedAt.load(), 0) << "no write error reported";
  EXPECT_TRUE(writer.hasFailed());
  EXPECT_FALSE(summary.error.isEmpty());
  EXPECT_NE(summary.finalStatus, TrialStatus::Complete);
  out.stored = summary.samplesStored;
  out.message = message;
  if (noticedAt.load() && out.stored < qint64(pushTimes.size()))
    out.noticeDelay_ms = noticedAt.load() - pushTimes[std::size_t(out.stored)];

  // Everything committed before is still there and readable.
  const auto samples = records.samples(trial);
  EXPECT_EQ(qint64(samples.size()), out.stored);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(samples[i].deviceSequence, qint64(i));
    if (samples[i].deviceSequence != qint64(i)) break;
  }
  QSqlQuery q(db->connection());
  EXPECT_TRUE(q.exec("PRAGMA quick_check"));
  EXPECT_TRUE(q.next());
  EXPECT_EQ(q.value(0).toString(), "ok");
  return out;
}

TEST(DiskFull, PageLimitStopsTheCaptureCleanlyAndTellsTheUserWithinTwoSeconds) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  CaptureWriterOptions options;
  options.sqliteMaxPageCount = 120;  // ≈ 480 kB with 4 kB pages, schema included
  const FullDiskOutcome r =
      captureUntilFull(DatabaseConfig::sqlite(dir.filePath("small.sqlite")), options);
  EXPECT_GT(r.stored, 100);
  EXPECT_TRUE(r.message.contains("full")) << r.message.toStdString();
  EXPECT_GE(r.noticeDelay_ms, 0);
  EXPECT_LE(r.noticeDelay_ms, 2000);
  // And the file opens again, normally.
  OpenReport report;
  EXPECT_TRUE(Database::open(DatabaseConfig::sqlite(dir.filePath("small.sqlite")), &report))
      << report.message.toStdString();
}

// A real full file system: a 1 MB tmpfs (needs root; skipped otherwise).
TEST(DiskFull, RealFullFileSystemStopsTheCaptureCleanly) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString mountPoint = dir.filePath("tiny");
  ASSERT_TRUE(QDir().mkpath(mountPoint));
  if (QProcess::execute("mount", {"-t", "tmpfs", "-o", "size=1m", "tmpfs", mountPoint}) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here";
  {
    const FullDiskOutcome r =
        captureUntilFull(DatabaseConfig::sqlite(mountPoint + "/full.sqlite"), {});
    EXPECT_GT(r.stored, 100);
    EXPECT_GE(r.noticeDelay_ms, 0);
    EXPECT_LE(r.noticeDelay_ms, 2000);
    std::printf(
        "[ stats    ] tmpfs full after %lld samples: \"%s\", noticed %lld ms after the "
        "first lost sample\n",
        static_cast<long long>(r.stored), qPrintable(r.message),
        static_cast<long long>(r.noticeDelay_ms));
  }
  QProcess::execute("umount", {mountPoint});
}

}  // namespace
}  // namespace turmell::test
