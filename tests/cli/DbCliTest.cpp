#include <gtest/gtest.h>

#include <QDateTime>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlQuery>
#include <QTemporaryDir>

#include "CliRunner.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/storage/CalibrationInUse.h"
#include "turmell/storage/CaptureWriter.h"
#include "turmell/storage/ClinicalRecords.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

// A database with one patient, one session and two trials (complete, rejected) holding samples
// and poses.
struct Fixture {
  QTemporaryDir dir;
  QString path;
  qint64 sessionId = 0;
  qint64 completeTrial = 0;
  qint64 lastHostTime = 0;

  Fixture() {
    path = dir.filePath("clinic.sqlite");
    DatabaseConfig config = DatabaseConfig::sqlite(path);
    auto db = Database::open(config);
    ClinicalRecords records(*db);
    Patient p;
    p.identifier = "H-7";
    p.name = "Eva Mas";
    Session s;
    s.patientId = records.addPatient(p).id;
    s.startedAt = QDateTime::currentDateTimeUtc();
    sessionId = records.addSession(s).id;
    const qint64 t0 = 1767225600000;
    for (TrialStatus status : {TrialStatus::Complete, TrialStatus::Rejected}) {
      const qint64 trial =
          records
              .beginTrial(
                  sessionId,
                  status == TrialStatus::Complete ? TrialKind::Flexion : TrialKind::Inversion, t0)
              .id;
      CaptureWriter writer(config, trial);
      for (int i = 0; i < 30; ++i) {
        RawSample r;
        r.deviceSequence = i;
        r.hostTime_ms = lastHostTime = t0 + 5 * i;
        r.counts[0] = 100 + i;
        r.rawFrame = QByteArray("\x01\x02", 2);
        writer.push(r);
        PoseRecord pose;
        pose.deviceSequence = i;
        pose.hostTime_ms = r.hostTime_ms;
        pose.A_mm = Eigen::Vector3d(0.125 * i, 1, -280);
        pose.B_mm = Eigen::Vector3d(-30, 5, -282);
        pose.C_mm = Eigen::Vector3d(4, 45, -281);
        pose.status = i == 3 ? PoseStatus::NoSolution : PoseStatus::Ok;
        writer.push(pose);
      }
      writer.finish(status);
      if (status == TrialStatus::Complete) completeTrial = trial;
    }
  }
};

TEST(DbCli, CheckReportsIntegrityChainAndTrials) {
  Fixture f;
  const CliResult r = runCli({"db", "check", "--database", f.path, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = r.json();
  EXPECT_EQ(o.value("integrity").toString(), "ok");
  EXPECT_EQ(o.value("schema_version").toInt(), kSchemaVersion);
  EXPECT_EQ(o.value("audit_chain").toString(), "ok");
  const QJsonArray trials = o.value("trials").toArray();
  ASSERT_EQ(trials.size(), 2);
  const QJsonObject t = trials.at(0).toObject();
  EXPECT_EQ(t.value("id").toInteger(), f.completeTrial);
  EXPECT_EQ(t.value("session").toInteger(), f.sessionId);
  EXPECT_EQ(t.value("kind").toString(), "flexion");
  EXPECT_EQ(t.value("status").toString(), "complete");
  EXPECT_EQ(t.value("samples").toInteger(), 30);
  EXPECT_EQ(t.value("last_host_time_ms").toInteger(), f.lastHostTime);
  EXPECT_EQ(trials.at(1).toObject().value("status").toString(), "rejected");
}

TEST(DbCli, CheckChangesNothing) {
  Fixture f;
  QFile before(f.path);
  ASSERT_TRUE(before.open(QIODevice::ReadOnly));
  const QByteArray bytes = before.readAll();
  before.close();
  ASSERT_EQ(runCli({"db", "check", "--database", f.path}).exitCode, 0);
  QFile after(f.path);
  ASSERT_TRUE(after.open(QIODevice::ReadOnly));
  EXPECT_EQ(after.readAll(), bytes);
}

TEST(DbCli, DamagedOrMissingFilesGiveAnErrorLine) {
  QTemporaryDir dir;
  QFile junk(dir.filePath("junk.sqlite"));
  ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
  junk.write(QByteArray(8192, 'z'));
  junk.close();
  const CliResult r = runCli({"db", "check", "--database", junk.fileName(), "--json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.errLine().contains("not a Turmell database")) << r.errLine().toStdString();
  EXPECT_EQ(r.errLine().count('\n'), 0);

  const CliResult missing = runCli({"db", "check", "--database", dir.filePath("none.sqlite")});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(missing.errLine().contains("none.sqlite"));
  EXPECT_FALSE(QFile::exists(dir.filePath("none.sqlite")));
  EXPECT_EQ(runCli({"db", "frobnicate"}).exitCode, 2);
}

TEST(DbCli, BrokenAuditChainIsReported) {
  Fixture f;
  {
    auto db = Database::open(DatabaseConfig::sqlite(f.path));
    QSqlQuery q(db->connection());
    ASSERT_TRUE(q.exec("DROP TRIGGER audit_log_seal_only"));
    ASSERT_TRUE(q.exec("UPDATE audit_log SET who = 'nobody' WHERE chain_seq = 2"));
  }
  const CliResult r = runCli({"db", "check", "--database", f.path, "--json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.json().value("integrity").toString(), "ok");
  EXPECT_TRUE(r.json().value("audit_chain").toString().contains("entry 2")) << r.out.toStdString();
}

// The issue's own case: the result edited with the triggers out of the way. The chain stays
// intact, so only the content check can see it; db check names the row and exits 1.
TEST(DbCli, ContentChangedBehindTheLogIsNamedAndFailsTheCheck) {
  Fixture f;
  const CliResult clean = runCli({"db", "check", "--database", f.path, "--json"});
  ASSERT_EQ(clean.exitCode, 0) << clean.errLine().toStdString();
  const QJsonObject content = clean.json().value("content").toObject();
  EXPECT_TRUE(content.value("checked").toBool());
  EXPECT_EQ(content.value("rows_checked").toInteger(), 4);  // patient, session, two trials
  EXPECT_EQ(content.value("trials_sealed").toInteger(), 2);
  EXPECT_TRUE(content.value("mismatches").toArray().isEmpty());
  EXPECT_TRUE(content.value("direct_sql").toArray().isEmpty());
  {
    auto db = Database::open(DatabaseConfig::sqlite(f.path));
    QSqlQuery q(db->connection());
    ASSERT_TRUE(q.exec("DROP TRIGGER audit_trials_update"));
    ASSERT_TRUE(
        q.exec(QString("UPDATE trials SET kind = 'inversion' WHERE id = %1").arg(f.completeTrial)));
  }
  const CliResult r = runCli({"db", "check", "--database", f.path, "--json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.json().value("audit_chain").toString(), "ok");
  const QJsonArray mismatches = r.json().value("content").toObject().value("mismatches").toArray();
  ASSERT_EQ(mismatches.size(), 1) << r.out.toStdString();
  EXPECT_EQ(mismatches.at(0).toObject().value("table").toString(), "trials");
  EXPECT_EQ(mismatches.at(0).toObject().value("id").toInteger(), f.completeTrial);
  EXPECT_EQ(mismatches.at(0).toObject().value("reason").toString(), "changed");
  EXPECT_TRUE(r.errLine().contains("do not match the audit log")) << r.errLine().toStdString();
  EXPECT_EQ(r.errLine().count('\n'), 0);
  // The text output names it too.
  const CliResult text = runCli({"db", "check", "--database", f.path});
  EXPECT_EQ(text.exitCode, 1);
  EXPECT_TRUE(text.out.contains(QString("trials %1: changed").arg(f.completeTrial).toUtf8()))
      << text.out.toStdString();
}

TEST(DbCli, BackupAndRestoreRoundTrip) {
  Fixture f;
  const QString backup = f.dir.filePath("backup.sqlite");
  ASSERT_EQ(runCli({"db", "backup", "--database", f.path, "--to", backup}).exitCode, 0);
  {
    auto db = Database::open(DatabaseConfig::sqlite(f.path));
    Patient p;
    p.identifier = "H-8";
    p.name = "Later";
    ASSERT_TRUE(ClinicalRecords(*db).addPatient(p));
  }
  const CliResult r = runCli({"db", "restore", "--database", f.path, "--from", backup});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  auto db = Database::open(DatabaseConfig::sqlite(f.path));
  ASSERT_TRUE(db);
  EXPECT_FALSE(ClinicalRecords(*db).patientByIdentifier("H-8"));
  EXPECT_TRUE(ClinicalRecords(*db).patientByIdentifier("H-7"));
}

QStringList dataLines(const QString& file) {
  QFile f(file);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  QStringList lines;
  for (const QByteArray& l : f.readAll().split('\n'))
    if (!l.isEmpty() && !l.startsWith('#')) lines << QString::fromUtf8(l);
  return lines;
}

TEST(ExportCli, PosesAreWrittenInTheFitFormat) {
  Fixture f;
  const QString out = f.dir.filePath("poses.csv");
  const CliResult r = runCli(
      {"export", "--database", f.path, "--session", QString::number(f.sessionId), "--poses", out});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  QFile file(out);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QString text = QString::fromUtf8(file.readAll());
  EXPECT_TRUE(text.startsWith("# ")) << text.left(200).toStdString();
  EXPECT_TRUE(text.contains("mm")) << "units in the header comment";
  const QStringList lines = dataLines(out);
  ASSERT_FALSE(lines.isEmpty());
  EXPECT_EQ(lines[0], "trial,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z");
  // The complete trial's 29 solved poses; the rejected trial and the unsolved pose left out.
  ASSERT_EQ(lines.size(), 1 + 29);
  EXPECT_EQ(lines[1], "flexion,0,1,-280,-30,5,-282,4,45,-281");
  EXPECT_EQ(lines[29].section(',', 1, 1).toDouble(), 0.125 * 29);
}

TEST(ExportCli, FramesHoldEveryRawSampleWithUnits) {
  Fixture f;
  const QString out = f.dir.filePath("frames.csv");
  ASSERT_EQ(runCli({"export", "--database", f.path, "--session", QString::number(f.sessionId),
                    "--frames", out})
                .exitCode,
            0);
  QFile file(out);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_TRUE(file.readAll().contains("m/s^2"));
  const QStringList lines = dataLines(out);
  ASSERT_EQ(lines.size(), 1 + 60);
  EXPECT_TRUE(lines[0].startsWith("trial_id,trial,status,device_seq"));
  const QStringList first = lines[1].split(',');
  EXPECT_EQ(first.value(3), "0");
  EXPECT_EQ(first.value(6), "100");
  EXPECT_EQ(first.last(), "0102");
}

TEST(ExportCli, BadArgumentsAreNamed) {
  Fixture f;
  EXPECT_EQ(runCli({"export", "--database", f.path, "--poses", "x.csv"}).exitCode, 2);
  const CliResult unknown = runCli(
      {"export", "--database", f.path, "--session", "999", "--poses", f.dir.filePath("x.csv")});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_TRUE(unknown.errLine().contains("999")) << unknown.errLine().toStdString();
  EXPECT_EQ(
      runCli({"export", "--database", f.path, "--session", "abc", "--poses", "x.csv"}).exitCode, 2);
  EXPECT_EQ(runCli({"export", "--database", f.path, "--session", "1"}).exitCode, 2);
}

// capture --simulate --fault: the fault injected into the simulated device is named on stderr
// in one line when the trial ends, the JSON's imu_check lists it, and --exclude-faulted keeps the
// whole trial out of the analysis with the fault as the reason.
TEST(CaptureCli, AnInjectedFaultIsNamedAndExcludeFaultedKeepsTheTrialOut) {
  QTemporaryDir dir;
  const QString db = dir.filePath("capture.sqlite");
  const CliResult r = runCli({"capture", "--simulate", "--database", db, "--patient", "Pau Riera",
                              "--trial", "flexion", "--seconds", "8", "--fault", "snag",
                              "--fault-sensor", "l2M1", "--exclude-faulted"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = QJsonDocument::fromJson(r.out).object();
  const qint64 trial = o.value("trial").toInteger();
  EXPECT_TRUE(o.value("excluded").toBool());
  const QJsonArray faults = o.value("imu_check").toObject().value("faults").toArray();
  ASSERT_EQ(faults.size(), 1);
  EXPECT_EQ(faults[0].toObject().value("kind").toString(), "wire_snag");
  EXPECT_EQ(faults[0].toObject().value("sensor").toString(), "l2M1");
  const QString err = QString::fromUtf8(r.err);
  EXPECT_TRUE(err.contains(
      QStringLiteral("warning: trial %1 (flexion): wire_snag on wire l2M1").arg(trial)))
      << err.toStdString();
  EXPECT_TRUE(err.contains(
      QStringLiteral("warning: trial %1 excluded from the analysis (--exclude-faulted)")
          .arg(trial)))
      << err.toStdString();
  auto opened = Database::open(DatabaseConfig::sqlite(db));
  ASSERT_TRUE(opened);
  const auto stored = ClinicalRecords(*opened).trial(trial);
  ASSERT_TRUE(stored);
  EXPECT_TRUE(stored->excluded);
  EXPECT_TRUE(stored->exclusionReason.contains("wire_snag on wire l2M1"))
      << stored->exclusionReason.toStdString();

  // The fault belongs to the simulated device, and to the trial's own movement.
  const CliResult port =
      runCli({"capture", "--port", dir.filePath("tty"), "--database", db, "--patient", "Pau Riera",
              "--trial", "flexion", "--seconds", "1", "--fault", "base_slip"});
  EXPECT_EQ(port.exitCode, 2);
  EXPECT_TRUE(port.errLine().contains("needs --simulate")) << port.errLine().toStdString();
  const CliResult other =
      runCli({"capture", "--simulate", "--database", db, "--patient", "Pau Riera", "--trial",
              "flexion", "--seconds", "1", "--fault", "base_slip", "--fault-trial", "inversion"});
  EXPECT_EQ(other.exitCode, 2);
  EXPECT_TRUE(other.errLine().contains("--fault-trial")) << other.errLine().toStdString();
}

TEST(CaptureCli, SimulatedTrialIsStoredAsItArrives) {
  QTemporaryDir dir;
  const QString db = dir.filePath("capture.sqlite");
  const CliResult r = runCli({"capture", "--simulate", "--database", db, "--patient", "Pau Riera",
                              "--side", "right", "--trial", "flexion", "--seconds", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = QJsonDocument::fromJson(r.out).object();
  EXPECT_EQ(o.value("status").toString(), "complete");
  const qint64 samples = o.value("samples").toInteger();
  EXPECT_GT(samples, 100) << "2 s at the simulator's rate";
  EXPECT_EQ(o.value("samples_lost").toInteger(), 0);

  // A second capture reuses the patient and today's session.
  const CliResult again =
      runCli({"capture", "--simulate", "--database", db, "--patient", "Pau Riera", "--side",
              "right", "--trial", "neutral", "--seconds", "1"});
  ASSERT_EQ(again.exitCode, 0) << again.errLine().toStdString();
  const QJsonObject o2 = QJsonDocument::fromJson(again.out).object();
  EXPECT_EQ(o2.value("session").toInteger(), o.value("session").toInteger());
  EXPECT_EQ(o2.value("patient").toInteger(), o.value("patient").toInteger());

  const CliResult check = runCli({"db", "check", "--database", db, "--json"});
  ASSERT_EQ(check.exitCode, 0) << check.errLine().toStdString();
  const QJsonArray trials = check.json().value("trials").toArray();
  ASSERT_EQ(trials.size(), 2);
  EXPECT_EQ(trials.at(0).toObject().value("samples").toInteger(), samples);
  EXPECT_EQ(trials.at(0).toObject().value("kind").toString(), "flexion");

  auto opened = Database::open(DatabaseConfig::sqlite(db));
  ASSERT_TRUE(opened);
  const auto stored = ClinicalRecords(*opened).samples(o.value("trial").toInteger());
  ASSERT_EQ(qint64(stored.size()), samples);
  EXPECT_FALSE(stored.front().rawFrame.isEmpty());
  for (std::size_t i = 1; i < stored.size(); ++i)
    EXPECT_GT(stored[i].deviceSequence, stored[i - 1].deviceSequence);

  // Poses by least squares over the seven wires, as in the GUI: the stored RMS wire residual is
  // a non-negative fraction of a millimetre (the analytic solution stores its signed side
  // mismatch there instead, up to ~11 mm in the same 1 s trial).
  const auto poses = ClinicalRecords(*opened).poses(o.value("trial").toInteger());
  ASSERT_FALSE(poses.empty());
  int solved = 0;
  for (const PoseRecord& p : poses) {
    if (p.status != PoseStatus::Ok) continue;
    ++solved;
    ASSERT_TRUE(p.rms_mm.has_value());
    EXPECT_GE(*p.rms_mm, 0.0);
    EXPECT_LT(*p.rms_mm, 1.0);
  }
  EXPECT_GT(solved, int(poses.size()) * 9 / 10);
}

TEST(CaptureCli, RecordsTheExaminerTheAnnouncedDeviceAndTheCalibrationInUse) {
  QTemporaryDir dir;
  const QString db = dir.filePath("trace.sqlite");
  qint64 calibration = 0;
  {
    // A calibration in use for the simulated device, known by the serial it announces.
    auto opened = Database::open(DatabaseConfig::sqlite(db));
    ASSERT_TRUE(opened);
    ClinicalRecords records(*opened);
    const WriteResult device = records.ensureDevice("SIMULATED-1");
    ASSERT_TRUE(device);
    Calibration c = calibrationRecord(device::defaultDeviceProfile());
    c.deviceId = device.id;
    c.calibratedAt = QDateTime::currentDateTimeUtc();
    calibration = records.addCalibration(c).id;
    ASSERT_GT(calibration, 0);
  }
  const CliResult r =
      runCli({"capture", "--simulate", "--database", db, "--patient", "Pau Riera", "--side", "left",
              "--trial", "neutral", "--seconds", "1", "--examiner", "Marta Puig"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = r.json();
  EXPECT_EQ(o.value("device").toString(), "SIMULATED-1");
  EXPECT_EQ(o.value("calibration").toInteger(), calibration);

  const CliResult check = runCli({"db", "check", "--database", db, "--json"});
  ASSERT_EQ(check.exitCode, 0) << check.errLine().toStdString();
  const QJsonArray sessions = check.json().value("sessions").toArray();
  ASSERT_EQ(sessions.size(), 1);
  const QJsonObject s = sessions.at(0).toObject();
  EXPECT_EQ(s.value("id").toInteger(), o.value("session").toInteger());
  EXPECT_EQ(s.value("side").toString(), "left");
  EXPECT_EQ(s.value("examiner").toString(), "Marta Puig");
  EXPECT_EQ(s.value("device").toString(), "SIMULATED-1");
  EXPECT_EQ(s.value("calibration").toInteger(), calibration);
  EXPECT_TRUE(s.value("registration").isNull());
  const CliResult text = runCli({"db", "check", "--database", db});
  EXPECT_TRUE(text.out.contains("examiner Marta Puig, device SIMULATED-1"))
      << text.out.toStdString();
}

TEST(CaptureCli, WithoutACalibrationInUseItSaysSoAndRecordsNone) {
  QTemporaryDir dir;
  const QString db = dir.filePath("uncalibrated.sqlite");
  const CliResult r = runCli({"capture", "--simulate", "--database", db, "--patient", "P",
                              "--trial", "neutral", "--seconds", "0.5"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  EXPECT_TRUE(r.errLine().contains("no calibration in use")) << r.errLine().toStdString();
  EXPECT_TRUE(r.json().value("calibration").isNull());
}

TEST(CaptureCli, TheAnalyticPoseCanBeChosenAndAnUnknownMethodIsNamed) {
  QTemporaryDir dir;
  const QString db = dir.filePath("capture.sqlite");
  const CliResult r = runCli({"capture", "--simulate", "--database", db, "--patient", "P",
                              "--trial", "neutral", "--seconds", "0.5", "--pose", "analytic"});
  EXPECT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const CliResult bad = runCli({"capture", "--simulate", "--database", db, "--patient", "P",
                                "--trial", "neutral", "--seconds", "1", "--pose", "magic"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(bad.errLine().contains("magic")) << bad.errLine().toStdString();
}

TEST(CaptureCli, UsageErrorsAreNamed) {
  EXPECT_EQ(runCli({"capture", "--patient", "x", "--trial", "flexion", "--seconds", "1"}).exitCode,
            2);
  const CliResult kind =
      runCli({"capture", "--simulate", "--patient", "x", "--trial", "jump", "--seconds", "1"});
  EXPECT_EQ(kind.exitCode, 2);
  EXPECT_TRUE(kind.errLine().contains("jump"));
  EXPECT_EQ(
      runCli({"capture", "--simulate", "--patient", "x", "--trial", "flexion", "--seconds", "-1"})
          .exitCode,
      2);
}

}  // namespace
}  // namespace turmell::test
