// Storage speed: sustained capture at 2 000 samples/s (CPU share of one core), raw insert
// throughput, and opening a clinic-sized database and listing a patient's sessions.
#include <benchmark/benchmark.h>
#include <time.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QThread>

#include "turmell/storage/CaptureWriter.h"
#include "turmell/storage/ClinicalRecords.h"

namespace {

using namespace turmell::storage;

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

RawSample sample(qint64 seq, qint64 host) {
  RawSample s;
  s.deviceSequence = seq;
  s.deviceTime_us = seq * 5000;
  s.hostTime_ms = host;
  for (int i = 0; i < 7; ++i) s.counts[std::size_t(i)] = qint32(512 + seq % 100 + i);
  s.imu1Accel_mps2 = Eigen::Vector3d(0.1, -9.8, 0.2);
  s.imu2Accel_mps2 = Eigen::Vector3d(0.3, -9.7, 0.1);
  s.rawFrame = QByteArray(48, char(seq & 0x7f));  // about one wire frame
  return s;
}

qint64 newTrial(const DatabaseConfig& config) {
  auto db = Database::open(config);
  ClinicalRecords records(*db);
  Patient p;
  p.identifier = QStringLiteral("B-%1").arg(QDateTime::currentMSecsSinceEpoch());
  p.name = QStringLiteral("Bench");
  Session s;
  s.patientId = records.addPatient(p).id;
  s.startedAt = QDateTime::currentDateTimeUtc();
  return records.beginTrial(records.addSession(s).id, TrialKind::Flexion, 0).id;
}

// Real time: 2 000 samples/s plus 2 000 poses/s for two seconds; reports the whole process' CPU
// time (writer thread, feeding loop, SQLite) as a share of one core.
void BM_CaptureAt2000SamplesPerSecond(benchmark::State& state) {
  QTemporaryDir dir;
  const DatabaseConfig config = DatabaseConfig::sqlite(dir.filePath("capture.sqlite"));
  const qint64 trial = newTrial(config);
  double cpu = 0, wall = 0;
  qint64 stored = 0;
  for (auto _ : state) {
    CaptureWriter writer(config, trial);
    const double c0 = processCpuSeconds();
    const qint64 t0 = QDateTime::currentMSecsSinceEpoch();
    qint64 seq = 0;
    for (;;) {
      const qint64 now = QDateTime::currentMSecsSinceEpoch();
      if (now - t0 >= 2000) break;
      while (seq < (now - t0 + 1) * 2) {
        writer.push(sample(seq, now));
        PoseRecord p;
        p.deviceSequence = seq++;
        p.hostTime_ms = now;
        writer.push(p);
      }
      QThread::msleep(1);
    }
    stored = writer.finish().samplesStored;
    cpu = processCpuSeconds() - c0;
    wall = double(QDateTime::currentMSecsSinceEpoch() - t0) / 1000.0;
  }
  state.counters["samples_stored"] = double(stored);
  state.counters["cpu_percent_of_one_core"] = 100.0 * cpu / wall;
}
BENCHMARK(BM_CaptureAt2000SamplesPerSecond)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// As fast as possible: how many samples per second the writer can store.
void BM_CaptureThroughput(benchmark::State& state) {
  QTemporaryDir dir;
  const DatabaseConfig config = DatabaseConfig::sqlite(dir.filePath("throughput.sqlite"));
  const qint64 trial = newTrial(config);
  const int n = int(state.range(0));
  for (auto _ : state) {
    CaptureWriter writer(config, trial);
    for (int i = 0; i < n; ++i) writer.push(sample(i, i));
    benchmark::DoNotOptimize(writer.finish().samplesStored);
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_CaptureThroughput)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();

// A clinic: 1 000 patients, 2 sessions each, 10 000 trials (5 per session), written in one
// transaction through the audited path.
const QString& clinicPath() {
  static QTemporaryDir dir;
  static const QString path = [] {
    const QString p = dir.filePath("clinic.sqlite");
    auto db = Database::open(DatabaseConfig::sqlite(p));
    QString error;
    db->begin(true, &error);
    QSqlQuery patient(db->connection()), session(db->connection()), trial(db->connection());
    patient.prepare(
        "INSERT INTO patients (identifier, name, sex, height_mm) VALUES (?, ?, 'unknown', 1700) "
        "RETURNING id");
    session.prepare(
        "INSERT INTO sessions (patient_id, side, started_at) VALUES (?, ?, ?) RETURNING id");
    trial.prepare(
        "INSERT INTO trials (session_id, kind, started_at_ms, ended_at_ms, status, sample_count) "
        "VALUES (?, 'flexion', ?, ?, 'complete', 0)");
    for (int i = 0; i < 1000; ++i) {
      patient.addBindValue(QStringLiteral("P-%1").arg(i, 5, 10, QLatin1Char('0')));
      patient.addBindValue(QStringLiteral("Patient %1").arg(i));
      patient.exec();
      patient.next();
      const qint64 pid = patient.value(0).toLongLong();
      patient.finish();
      for (int s = 0; s < 2; ++s) {
        session.addBindValue(pid);
        session.addBindValue(s ? "right" : "left");
        session.addBindValue(QStringLiteral("2026-0%1-01T09:00:00.000Z").arg(s + 1));
        session.exec();
        session.next();
        const qint64 sid = session.value(0).toLongLong();
        session.finish();
        for (int t = 0; t < 5; ++t) {
          trial.addBindValue(sid);
          trial.addBindValue(qint64(1767225600000) + t * 60000);
          trial.addBindValue(qint64(1767225600000) + t * 60000 + 20000);
          trial.exec();
        }
      }
    }
    db->commit(&error);
    return p;
  }();
  return path;
}

void BM_OpenClinicAndListSessions(benchmark::State& state) {
  const QString path = clinicPath();
  OpenOptions options;
  options.checkIntegrity = state.range(0) != 0;
  std::size_t sessions = 0;
  for (auto _ : state) {
    auto db = Database::open(DatabaseConfig::sqlite(path), options);
    ClinicalRecords records(*db);
    const auto p = records.patientByIdentifier(QStringLiteral("P-00500"));
    sessions = records.sessionsOfPatient(p->id).size();
    benchmark::DoNotOptimize(sessions);
  }
  state.counters["sessions_listed"] = double(sessions);
}
BENCHMARK(BM_OpenClinicAndListSessions)
    ->ArgName("quick_check")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);

void BM_ListAllPatients(benchmark::State& state) {
  auto db = Database::open(DatabaseConfig::sqlite(clinicPath()));
  ClinicalRecords records(*db);
  for (auto _ : state) benchmark::DoNotOptimize(records.patients().size());
}
BENCHMARK(BM_ListAllPatients)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
