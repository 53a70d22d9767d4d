// storage_make_frozen OUTDIR: writes schema-v<N>.sqlite for every schema before the current one,
// each filled with the same small clinic (two patients, a calibration, sessions, a complete and
// a crashed trial with samples and poses) written with that version's own columns. The files
// are committed under tests/data/storage/ and never regenerated once a version is released: they
// stand for databases out in clinics. See tests/data/README.md.
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <cstdio>

#include "storage/Schema.h"
#include "turmell/storage/Accounts.h"
#include "turmell/storage/Database.h"

namespace {

bool run(QSqlDatabase& db, const QString& sql) {
  QSqlQuery q(db);
  if (q.exec(sql)) return true;
  std::fprintf(stderr, "failed: %s\n  %s\n", qPrintable(q.lastError().text()), qPrintable(sql));
  return false;
}

QString sampleRow(int trial, int seq, qint64 host) {
  QString v =
      QStringLiteral("%1, %2, %3, %4").arg(trial).arg(seq).arg(1000000 + seq * 5000).arg(host);
  for (int i = 0; i < 7; ++i) v += QStringLiteral(", %1").arg(100 * (i + 1) + seq);
  for (int i = 0; i < 12; ++i) v += QStringLiteral(", %1").arg(0.5 * i + seq);
  v += QStringLiteral(", X'%1'").arg(QString::number(0xC0FFEE00 + seq, 16).toUpper());
  return v;
}

bool fill(QSqlDatabase& db, int version) {
  QStringList s;
  if (version >= 2)
    s << "INSERT INTO patients (id, identifier, name, birth_date, sex, height_mm, weight_kg, "
         "created_at, notes) VALUES (1, 'H-0001', 'Núria Soler', '1975-02-03', 'female', 1650.0, "
         "58.5, '2025-01-01T08:00:00.000Z', 'frozen v2')";
  else
    s << "INSERT INTO patients (id, identifier, name, birth_date, sex, height_mm, weight_kg, "
         "created_at) VALUES (1, 'H-0001', 'Núria Soler', '1975-02-03', 'female', 1650.0, 58.5, "
         "'2025-01-01T08:00:00.000Z')";
  s << "INSERT INTO patients (id, identifier, name, sex, created_at) VALUES (2, 'H-0002', 'Marc "
       "Vidal', 'male', '2025-01-02T08:00:00.000Z')";
  s << "INSERT INTO examiners (id, name) VALUES (1, 'Dr. Puig')";
  s << "INSERT INTO devices (id, serial, profile) VALUES (1, 'TM-0001', '{\"design\": "
       "\"prototype\"}')";
  s << "INSERT INTO calibrations (id, device_id, examiner_id, calibrated_at, rms_residual_mm) "
       "VALUES (1, 1, 1, '2025-01-01T07:30:00.000Z', 0.35)";
  for (int i = 0; i < 7; ++i)
    s << QStringLiteral(
             "INSERT INTO calibration_sensors (calibration_id, sensor, offset_mm, "
             "scale_mm_per_count, residual_mm) VALUES (1, %1, %2, %3, %4)")
             .arg(i)
             .arg(50.0 + i)
             .arg(0.25 + 0.01 * i)
             .arg(0.05 * i);
  if (version >= 2)
    s << "INSERT INTO sessions (id, patient_id, side, started_at, examiner_id, device_id, notes, "
         "calibration_id) VALUES (1, 1, 'left', '2025-01-10T09:00:00.000Z', 1, 1, 'baseline', 1)";
  else
    s << "INSERT INTO sessions (id, patient_id, side, started_at, examiner_id, device_id, notes) "
         "VALUES (1, 1, 'left', '2025-01-10T09:00:00.000Z', 1, 1, 'baseline')";
  s << "INSERT INTO sessions (id, patient_id, side, started_at) VALUES (2, 1, 'right', "
       "'2025-02-10T09:00:00.000Z')";
  s << "INSERT INTO trials (id, session_id, kind, started_at_ms, ended_at_ms, status, "
       "sample_count) VALUES (1, 1, 'flexion', 1736499600000, 1736499600015, 'complete', 4)";
  // A capture that was killed: still "recording", two samples stored.
  s << "INSERT INTO trials (id, session_id, kind, started_at_ms, status) VALUES (2, 1, "
       "'inversion', 1736499700000, 'recording')";
  QString columns = "trial_id, device_seq, device_time_us, host_time_ms";
  for (int i = 0; i < 7; ++i) columns += QStringLiteral(", count_%1").arg(i);
  for (const char* imu : {"imu1", "imu2"})
    for (const char* q : {"a", "g"})
      for (const char* axis : {"x", "y", "z"})
        columns += QStringLiteral(", %1_%2%3_%4").arg(imu, q, axis, *q == 'a' ? "mps2" : "dps");
  columns += ", raw_frame";
  for (int seq = 0; seq < 4; ++seq)
    s << QStringLiteral("INSERT INTO samples (%1) VALUES (%2)")
             .arg(columns, sampleRow(1, seq, 1736499600000 + 5 * seq));
  for (int seq = 0; seq < 2; ++seq)
    s << QStringLiteral("INSERT INTO samples (%1) VALUES (%2)")
             .arg(columns, sampleRow(2, seq, 1736499700000 + 5 * seq));
  for (int seq = 0; seq < 4; ++seq)
    s << QStringLiteral(
             "INSERT INTO poses (trial_id, device_seq, host_time_ms, a_x_mm, a_y_mm, "
             "a_z_mm, b_x_mm, b_y_mm, b_z_mm, c_x_mm, c_y_mm, c_z_mm, frame, status, "
             "rms_mm) VALUES (1, %1, %2, %3, 10.0, -280.0, -30.0, 5.0, -282.0, 4.0, "
             "45.0, -281.0, 'base', 'ok', 0.02)")
             .arg(seq)
             .arg(1736499600000 + 5 * seq)
             .arg(1.5 * seq);
  if (version >= 2) {
    s << "INSERT INTO registrations (session_id, frame, mmp_x_mm, mmp_y_mm, mmp_z_mm, mlp_x_mm, "
         "mlp_y_mm, mlp_z_mm, registered_at) VALUES (1, 'base', 12.0, -41.0, -250.0, -9.0, 39.0, "
         "-262.0, '2025-01-10T09:05:00.000Z')";
    s << "INSERT INTO results (session_id, computed_at, method, software_version, parameters, "
         "frame, tc_point_x_mm, tc_point_y_mm, tc_point_z_mm, tc_dir_x, tc_dir_y, tc_dir_z, "
         "st_point_x_mm, st_point_y_mm, st_point_z_mm, st_dir_x, st_dir_y, st_dir_z, "
         "dorsiflexion_deg, plantarflexion_deg, rms_mm) VALUES (1, '2025-01-10T09:30:00.000Z', "
         "'poe', '0.0.9', '{}', 'base', 0, 0, -50, 0, 1, 0, 10, 0, -60, 0.6, 0.2, 0.77, 20.5, "
         "45.0, 0.7)";
  }
  if (version >= 4) {
    // The readings the calibration was fitted from, and the IMU rest check.
    for (int i = 0; i < 7; ++i)
      for (int k = 0; k < 2; ++k)
        s << QStringLiteral(
                 "INSERT INTO calibration_points (calibration_id, sensor, counts, length_mm, "
                 "residual_mm) VALUES (1, %1, %2, %3, %4)")
                 .arg(i)
                 .arg(100 + 300 * k)
                 .arg(50.0 + i + (0.25 + 0.01 * i) * (100 + 300 * k))
                 .arg(k == 0 ? 0.05 * i : -0.05 * i);
    s << "INSERT INTO calibration_imus (calibration_id, imu, gyro_bias_x_dps, gyro_bias_y_dps, "
         "gyro_bias_z_dps, gravity_g, tilt_deg) VALUES (1, 0, 0.5, -0.25, 0.125, 1.002, 1.5)";
    s << "INSERT INTO calibration_imus (calibration_id, imu, gyro_bias_x_dps, gyro_bias_y_dps, "
         "gyro_bias_z_dps, gravity_g, tilt_deg) VALUES (1, 1, -0.75, 0.0, 0.25, 0.998, 2.5)";
  }
  if (version >= 10) {
    // An administrator, password "frozen v10 password" (tests/data/README.md).
    const QString hash = turmell::storage::hashPassword(QByteArrayLiteral("frozen v10 password"));
    if (hash.isEmpty()) return false;
    s << QStringLiteral(
             "INSERT INTO accounts (id, name, full_name, role, password_hash, disabled, "
             "single_user, created_at, password_changed_at) VALUES (1, 'frozen.admin', 'Frozen "
             "Administrator', 'administrator', '%1', 0, 0, '2025-01-01T07:00:00.000Z', "
             "'2025-01-01T07:00:00.000Z')")
             .arg(hash);
  }
  for (const QString& sql : s)
    if (!run(db, sql)) return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: storage_make_frozen OUTDIR\n");
    return 2;
  }
  const QDir out(QString::fromLocal8Bit(argv[1]));
  for (int version = 1; version < turmell::storage::kSchemaVersion; ++version) {
    const QString path = out.filePath(QStringLiteral("schema-v%1.sqlite").arg(version));
    QFile::remove(path);
    {
      QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("gen"));
      db.setDatabaseName(path);
      if (!db.open()) return 1;
      QString error;
      if (!run(db, "PRAGMA journal_mode = DELETE") || !run(db, "PRAGMA foreign_keys = ON") ||
          !turmell::storage::schema::migrate(db, turmell::storage::Backend::Sqlite, 0, version,
                                             &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
      }
      if (!fill(db, version) || !run(db, "VACUUM")) return 1;
      db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("gen"));
    std::printf("wrote %s\n", qPrintable(path));
  }
  return 0;
}
