// storage_crash_writer DB: a capture that runs until it is killed. Opens (and so recovers) the
// SQLite database DB, starts a new flexion trial of patient "CRASH-1", prints "ready <trial id>"
// once the first batch is committed, then feeds 2 000 synthetic samples per second in real time
// (host time = wall clock at push). Used by the SIGKILL test.
#include <QCoreApplication>
#include <QDateTime>
#include <QThread>
#include <atomic>
#include <cstdio>

#include "StorageTestSupport.h"
#include "turmell/storage/CaptureWriter.h"

using namespace turmell::storage;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: storage_crash_writer DB\n");
    return 2;
  }
  DatabaseConfig config = DatabaseConfig::sqlite(QString::fromLocal8Bit(argv[1]));
  config.actor = QStringLiteral("crash writer");
  OpenReport report;
  auto db = Database::open(config, &report);
  if (!db) {
    std::fprintf(stderr, "%s\n", qPrintable(report.message));
    return 1;
  }
  ClinicalRecords records(*db);
  auto patient = records.patientByIdentifier(QStringLiteral("CRASH-1"));
  qint64 patientId = patient ? patient->id : 0;
  if (!patientId)
    patientId = records.addPatient(turmell::test::samplePatient("CRASH-1", "Crash Test")).id;
  Session s;
  s.patientId = patientId;
  s.startedAt = QDateTime::currentDateTimeUtc();
  const qint64 sessionId = records.addSession(s).id;
  const WriteResult trial =
      records.beginTrial(sessionId, TrialKind::Flexion, QDateTime::currentMSecsSinceEpoch());
  if (!trial) {
    std::fprintf(stderr, "%s\n", qPrintable(trial.error));
    return 1;
  }
  CaptureWriter writer(config, trial.id);
  std::atomic<bool> ready{false};
  QObject::connect(
      &writer, &CaptureWriter::committed, &writer, [&](qint64) { ready = true; },
      Qt::DirectConnection);
  qint64 seq = 0;
  bool announced = false;
  const qint64 start = QDateTime::currentMSecsSinceEpoch();
  for (;;) {
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    while (seq < (now - start + 1) * 2) writer.push(turmell::test::syntheticSample(seq++, now));
    if (!announced && ready) {
      std::printf("ready %lld\n", static_cast<long long>(trial.id));
      std::fflush(stdout);
      announced = true;
    }
    QThread::msleep(1);
  }
}
