#include "Schema.h"

#include <QSqlQuery>
#include <QSqlRecord>
#include <algorithm>
#include <functional>
#include <vector>

#include "SchemaSteps.h"
#include "SqlUtil.h"
#include "turmell/storage/Database.h"

// The schema's forward steps, version by version. Each returns its statements (with dialect
// tokens, see dialect()); migrate() in Schema.cpp runs them, one transaction per step.
namespace turmell::storage::schema::detail {

// Version 1: patients, examiners, devices, calibrations, sessions, trials, raw samples, poses.
QStringList version1() {
  QString samples = QStringLiteral(
      "CREATE TABLE samples (id {PK}, trial_id BIGINT NOT NULL REFERENCES trials(id) ON DELETE "
      "CASCADE, device_seq BIGINT NOT NULL, device_time_us BIGINT, host_time_ms BIGINT NOT NULL");
  for (const QString& c : sampleCountColumns())
    samples += QStringLiteral(", %1 INTEGER NOT NULL").arg(c);
  for (const QString& c : sampleImuColumns()) samples += QStringLiteral(", %1 {REAL}").arg(c);
  samples += QStringLiteral(", raw_frame {BLOB})");

  return {
      QStringLiteral(
          "CREATE TABLE patients (id {PK}, identifier TEXT NOT NULL UNIQUE, name TEXT NOT NULL, "
          "birth_date TEXT, sex TEXT NOT NULL DEFAULT 'unknown' CHECK (sex IN ('unknown', "
          "'female', 'male', 'other')), height_mm {REAL} CHECK (height_mm IS NULL OR height_mm "
          "> 0), weight_kg {REAL} CHECK (weight_kg IS NULL OR weight_kg > 0), created_at TEXT "
          "NOT NULL DEFAULT ({NOW}))"),
      QStringLiteral("CREATE TABLE examiners (id {PK}, name TEXT NOT NULL UNIQUE)"),
      QStringLiteral("CREATE TABLE devices (id {PK}, serial TEXT NOT NULL UNIQUE, profile TEXT)"),
      QStringLiteral(
          "CREATE TABLE calibrations (id {PK}, device_id BIGINT NOT NULL REFERENCES devices(id) "
          "ON DELETE CASCADE, examiner_id BIGINT REFERENCES examiners(id) ON DELETE SET NULL, "
          "calibrated_at TEXT NOT NULL, rms_residual_mm {REAL})"),
      QStringLiteral(
          "CREATE TABLE calibration_sensors (id {PK}, calibration_id BIGINT NOT NULL REFERENCES "
          "calibrations(id) ON DELETE CASCADE, sensor INTEGER NOT NULL CHECK (sensor BETWEEN 0 "
          "AND 6), offset_mm {REAL} NOT NULL, scale_mm_per_count {REAL} NOT NULL, residual_mm "
          "{REAL}, UNIQUE (calibration_id, sensor))"),
      QStringLiteral(
          "CREATE TABLE sessions (id {PK}, patient_id BIGINT NOT NULL REFERENCES patients(id) ON "
          "DELETE CASCADE, side TEXT NOT NULL CHECK (side IN ('left', 'right')), started_at TEXT "
          "NOT NULL, examiner_id BIGINT REFERENCES examiners(id) ON DELETE SET NULL, device_id "
          "BIGINT REFERENCES devices(id) ON DELETE SET NULL, notes TEXT)"),
      QStringLiteral(
          "CREATE TABLE trials (id {PK}, session_id BIGINT NOT NULL REFERENCES sessions(id) ON "
          "DELETE CASCADE, kind TEXT NOT NULL CHECK (kind IN ('neutral', 'flexion', "
          "'inversion')), started_at_ms BIGINT NOT NULL, ended_at_ms BIGINT, status TEXT NOT NULL "
          "CHECK (status IN ('recording', 'complete', 'interrupted', 'rejected')), sample_count "
          "BIGINT NOT NULL DEFAULT 0)"),
      samples,
      QStringLiteral(
          "CREATE TABLE poses (id {PK}, trial_id BIGINT NOT NULL REFERENCES trials(id) ON DELETE "
          "CASCADE, device_seq BIGINT, host_time_ms BIGINT NOT NULL, ") +
          vectorColumns(QStringLiteral("a"), QStringLiteral("_mm")) + QStringLiteral(", ") +
          vectorColumns(QStringLiteral("b"), QStringLiteral("_mm")) + QStringLiteral(", ") +
          vectorColumns(QStringLiteral("c"), QStringLiteral("_mm")) +
          QStringLiteral(
              ", frame TEXT NOT NULL DEFAULT 'base', status TEXT NOT NULL CHECK (status IN ('ok', "
              "'degenerate', 'out_of_range', 'no_solution')), rms_mm {REAL})"),
      QStringLiteral("CREATE INDEX sessions_by_patient ON sessions(patient_id)"),
      QStringLiteral("CREATE INDEX trials_by_session ON trials(session_id)"),
      QStringLiteral("CREATE INDEX samples_by_trial ON samples(trial_id, device_seq)"),
      QStringLiteral("CREATE INDEX poses_by_trial ON poses(trial_id)"),
      QStringLiteral("CREATE INDEX calibrations_by_device ON calibrations(device_id)"),
  };
}

namespace {

struct UnitRow {
  QString table;
  QString column;
  QString unit;
};

std::vector<UnitRow> unitRows() {
  std::vector<UnitRow> rows{
      {"patients", "height_mm", "mm"},
      {"patients", "weight_kg", "kg"},
      {"patients", "birth_date", "ISO 8601 date"},
      {"patients", "created_at", "ISO 8601 UTC"},
      {"calibrations", "rms_residual_mm", "mm"},
      {"calibrations", "calibrated_at", "ISO 8601 UTC"},
      {"calibration_sensors", "offset_mm", "mm"},
      {"calibration_sensors", "scale_mm_per_count", "mm/count"},
      {"calibration_sensors", "residual_mm", "mm"},
      {"sessions", "started_at", "ISO 8601 UTC"},
      {"trials", "started_at_ms", "ms since 1970-01-01T00:00Z (host clock)"},
      {"trials", "ended_at_ms", "ms since 1970-01-01T00:00Z (host clock)"},
      {"samples", "device_time_us", "us since device boot"},
      {"samples", "host_time_ms", "ms since 1970-01-01T00:00Z (host clock)"},
      {"poses", "host_time_ms", "ms since 1970-01-01T00:00Z (host clock)"},
      {"poses", "rms_mm", "mm"},
      {"registrations", "registered_at", "ISO 8601 UTC"},
      {"results", "computed_at", "ISO 8601 UTC"},
      {"results", "rms_mm", "mm"},
  };
  for (const QString& c : sampleCountColumns()) rows.push_back({"samples", c, "ADC counts"});
  for (const QString& c : sampleImuColumns())
    rows.push_back({"samples", c, c.endsWith(QLatin1String("_mps2")) ? "m/s^2" : "deg/s"});
  for (const char* axis : {"x", "y", "z"}) {
    for (const char* v : {"a", "b", "c"})
      rows.push_back({"poses", QStringLiteral("%1_%2_mm").arg(v, axis), "mm"});
    for (const char* v : {"mmp", "mlp"})
      rows.push_back({"registrations", QStringLiteral("%1_%2_mm").arg(v, axis), "mm"});
    for (const char* v : {"tc", "st"}) {
      rows.push_back({"results", QStringLiteral("%1_point_%2_mm").arg(v, axis), "mm"});
      rows.push_back({"results", QStringLiteral("%1_dir_%2").arg(v, axis), "1 (unit vector)"});
    }
  }
  for (const char* v : {"tc", "st"}) {
    rows.push_back({"results", QStringLiteral("%1_direction_ci95_deg").arg(v), "deg"});
    rows.push_back({"results", QStringLiteral("%1_point_ci95_mm").arg(v), "mm"});
  }
  for (const char* rom :
       {"dorsiflexion_deg", "plantarflexion_deg", "inversion_deg", "eversion_deg"})
    rows.push_back({"results", QLatin1String(rom), "deg"});
  return rows;
}

}  // namespace

// Version 2: registrations, results, the units catalogue, capture leases, notes and the
// calibration a session used.
QStringList version2() {
  QString results = QStringLiteral(
      "CREATE TABLE results (id {PK}, session_id BIGINT NOT NULL REFERENCES sessions(id) ON "
      "DELETE CASCADE, computed_at TEXT NOT NULL, method TEXT NOT NULL, software_version TEXT "
      "NOT NULL, parameters TEXT, frame TEXT NOT NULL DEFAULT 'base'");
  for (const char* axis : {"tc", "st"}) {
    const QString a = QLatin1String(axis);
    results += QStringLiteral(", ") + vectorColumns(a + QStringLiteral("_point"), "_mm") +
               QStringLiteral(", ") + vectorColumns(a + QStringLiteral("_dir"), QString()) +
               QStringLiteral(", %1_direction_ci95_deg {REAL}, %1_point_ci95_mm {REAL}").arg(a);
  }
  results += QStringLiteral(
      ", dorsiflexion_deg {REAL}, plantarflexion_deg {REAL}, inversion_deg {REAL}, eversion_deg "
      "{REAL}, rms_mm {REAL})");

  QStringList s{
      QStringLiteral("ALTER TABLE patients ADD COLUMN notes TEXT"),
      QStringLiteral("ALTER TABLE trials ADD COLUMN notes TEXT"),
      QStringLiteral("ALTER TABLE sessions ADD COLUMN calibration_id BIGINT REFERENCES "
                     "calibrations(id) ON DELETE SET NULL"),
      QStringLiteral("CREATE TABLE registrations (id {PK}, session_id BIGINT NOT NULL REFERENCES "
                     "sessions(id) ON DELETE CASCADE, frame TEXT NOT NULL DEFAULT 'base', ") +
          vectorColumns(QStringLiteral("mmp"), QStringLiteral("_mm")) + QStringLiteral(", ") +
          vectorColumns(QStringLiteral("mlp"), QStringLiteral("_mm")) +
          QStringLiteral(", registered_at TEXT NOT NULL)"),
      results,
      QStringLiteral("CREATE INDEX registrations_by_session ON registrations(session_id)"),
      QStringLiteral("CREATE INDEX results_by_session ON results(session_id)"),
      QStringLiteral("CREATE TABLE units (table_name TEXT NOT NULL, column_name TEXT NOT NULL, "
                     "unit TEXT NOT NULL, PRIMARY KEY (table_name, column_name))"),
      QStringLiteral(
          "CREATE TABLE capture_leases (trial_id BIGINT PRIMARY KEY REFERENCES trials(id) ON "
          "DELETE CASCADE, host TEXT NOT NULL, pid BIGINT NOT NULL, heartbeat_ms BIGINT NOT "
          "NULL)"),
  };
  for (const UnitRow& u : unitRows())
    s << QStringLiteral(
             "INSERT INTO units (table_name, column_name, unit) VALUES ('%1', '%2', "
             "'%3')")
             .arg(u.table, u.column, u.unit);
  return s;
}

// Version 3: the audit log, its triggers and its append-only guard.
QStringList version3(QSqlDatabase& db, Backend backend) {
  QStringList s{
      QStringLiteral(
          "CREATE TABLE audit_log (id {PK}, chain_seq BIGINT UNIQUE, at TEXT NOT NULL, who TEXT "
          "NOT NULL, table_name TEXT NOT NULL, row_id BIGINT NOT NULL, operation TEXT NOT NULL, "
          "old_values TEXT, new_values TEXT, prev_hash TEXT, hash TEXT)"),
      QStringLiteral("CREATE INDEX audit_unsealed ON audit_log(id) WHERE chain_seq IS NULL"),
      QStringLiteral("CREATE INDEX audit_by_row ON audit_log(table_name, row_id)"),
  };
  const QString changed =
      QStringLiteral(
          "OLD.chain_seq IS NOT NULL OR NEW.chain_seq IS NULL OR NEW.hash IS NULL OR NEW.id %1 "
          "OLD.id OR NEW.at %1 OLD.at OR NEW.who %1 OLD.who OR NEW.table_name %1 OLD.table_name "
          "OR NEW.row_id %1 OLD.row_id OR NEW.operation %1 OLD.operation OR NEW.old_values %1 "
          "OLD.old_values OR NEW.new_values %1 OLD.new_values")
          .arg(backend == Backend::Postgres ? QStringLiteral("IS DISTINCT FROM")
                                            : QStringLiteral("IS NOT"));
  if (backend == Backend::Sqlite) {
    s << QStringLiteral(
        "CREATE TABLE audit_actor (id INTEGER PRIMARY KEY CHECK (id = 1), who TEXT)");
    s << QStringLiteral("INSERT INTO audit_actor (id, who) VALUES (1, NULL)");
    s << QStringLiteral(
        "CREATE TRIGGER audit_log_no_delete BEFORE DELETE ON audit_log BEGIN SELECT "
        "RAISE(ABORT, 'the audit log is append-only'); END");
    s << QStringLiteral(
             "CREATE TRIGGER audit_log_seal_only BEFORE UPDATE ON audit_log WHEN %1 BEGIN SELECT "
             "RAISE(ABORT, 'the audit log is append-only'); END")
             .arg(changed);
    s << sqliteAuditTriggers(db);
  } else {
    s << QStringLiteral(
             "CREATE OR REPLACE FUNCTION turmell_audit_guard() RETURNS trigger LANGUAGE plpgsql "
             "AS $$ BEGIN IF TG_OP = 'UPDATE' THEN IF NOT (%1) THEN RETURN NEW; END IF; END IF; "
             "RAISE EXCEPTION 'the audit log is append-only'; END $$")
             .arg(changed);
    s << QStringLiteral(
        "CREATE TRIGGER audit_log_guard BEFORE UPDATE OR DELETE ON audit_log FOR EACH ROW "
        "EXECUTE FUNCTION turmell_audit_guard()");
    s << QStringLiteral(
        "CREATE TRIGGER audit_log_no_truncate BEFORE TRUNCATE ON audit_log FOR EACH STATEMENT "
        "EXECUTE FUNCTION turmell_audit_guard()");
    s << postgresAuditTriggers();
  }
  return s;
}

namespace {

// Version 4: calibration audit data (issue 8): every reading a calibration was fitted from, with
// its residual, and the IMU rest check (gyro bias, |g|, tilt) per IMU. The examiner and the
// device (serial) were already there. Both new tables are clinical: every change is audited.
struct NewTable {
  QString name;
  QString create;
  QStringList columns;  // for the SQLite audit triggers (the table does not exist yet)
};

std::vector<NewTable> version4Tables() {
  return {
      {QStringLiteral("calibration_points"),
       QStringLiteral(
           "CREATE TABLE calibration_points (id {PK}, calibration_id BIGINT NOT NULL REFERENCES "
           "calibrations(id) ON DELETE CASCADE, sensor INTEGER NOT NULL CHECK (sensor BETWEEN 0 "
           "AND 6), counts {REAL} NOT NULL, length_mm {REAL} NOT NULL, residual_mm {REAL})"),
       {"id", "calibration_id", "sensor", "counts", "length_mm", "residual_mm"}},
      {QStringLiteral("calibration_imus"),
       QStringLiteral("CREATE TABLE calibration_imus (id {PK}, calibration_id BIGINT NOT NULL "
                      "REFERENCES calibrations(id) ON DELETE CASCADE, imu INTEGER NOT NULL CHECK "
                      "(imu BETWEEN 0 AND 1), ") +
           vectorColumns(QStringLiteral("gyro_bias"), QStringLiteral("_dps")) +
           QStringLiteral(", gravity_g {REAL}, tilt_deg {REAL}, UNIQUE (calibration_id, imu))"),
       {"id", "calibration_id", "imu", "gyro_bias_x_dps", "gyro_bias_y_dps", "gyro_bias_z_dps",
        "gravity_g", "tilt_deg"}},
  };
}

// A new clinical table: its CREATE and its audit triggers (SQLite's name every column, so they
// are made from the columns listed with it).
QStringList createAuditedTable(const NewTable& t, Backend backend) {
  QStringList s{t.create};
  if (backend == Backend::Sqlite) {
    std::vector<Column> cols;
    for (const QString& c : t.columns) cols.push_back({c, false});
    for (const char* op : {"INSERT", "UPDATE", "DELETE"})
      s << sqliteAuditTrigger(t.name, QLatin1String(op), cols);
  } else {
    s << QStringLiteral(
             "CREATE TRIGGER audit_%1 AFTER INSERT OR UPDATE OR DELETE ON %1 FOR EACH ROW "
             "EXECUTE FUNCTION turmell_audit()")
             .arg(t.name);
  }
  return s;
}

}  // namespace

QStringList version4(Backend backend) {
  QStringList s;
  for (const NewTable& t : version4Tables()) s << createAuditedTable(t, backend);
  s << QStringLiteral(
      "CREATE INDEX calibration_points_by_calibration ON calibration_points(calibration_id)");
  std::vector<UnitRow> units{
      {"calibration_points", "counts", "ADC counts"},
      {"calibration_points", "length_mm", "mm"},
      {"calibration_points", "residual_mm", "mm"},
      {"calibration_imus", "gravity_g", "g (standard gravity)"},
      {"calibration_imus", "tilt_deg", "deg"},
  };
  for (const char* axis : {"x", "y", "z"})
    units.push_back({"calibration_imus", QStringLiteral("gyro_bias_%1_dps").arg(axis), "deg/s"});
  for (const UnitRow& u : units)
    s << QStringLiteral(
             "INSERT INTO units (table_name, column_name, unit) VALUES ('%1', '%2', "
             "'%3')")
             .arg(u.table, u.column, u.unit);
  return s;
}

namespace {

// Version 5: everything a result's report prints. Per axis: the Plücker moment (the direction is
// tc_dir_*/st_dir_*), whether the sagittal point exists, identifiability with its reason and
// the range of motion about the axis; the 95 % half-widths of the ROM values, the noise σ, the
// solver summary, the samples per trial kind the fit used, and the registration and calibration
// the session used. Booleans are INTEGER 0/1 in both dialects.
struct NewColumn {
  QString name;
  QString type;  // dialect tokens allowed
  QString unit;  // for the units catalogue; empty: none
};

std::vector<NewColumn> version5ResultColumns() {
  std::vector<NewColumn> c;
  for (const char* axis : {"tc", "st"}) {
    const QString a = QLatin1String(axis);
    for (const char* v : {"x", "y", "z"})
      c.push_back({QStringLiteral("%1_moment_%2_mm").arg(a, v), QStringLiteral("{REAL}"),
                   QStringLiteral("mm (Plücker moment, point × direction)")});
    c.push_back({a + QStringLiteral("_sagittal_point_valid"),
                 QStringLiteral("INTEGER CHECK (%1_sagittal_point_valid IN (0, 1))").arg(a),
                 {}});
    c.push_back({a + QStringLiteral("_identifiable"),
                 QStringLiteral("INTEGER CHECK (%1_identifiable IN (0, 1))").arg(a),
                 {}});
    c.push_back({a + QStringLiteral("_reason"), QStringLiteral("TEXT"), {}});
    c.push_back(
        {a + QStringLiteral("_range_deg"), QStringLiteral("{REAL}"), QStringLiteral("deg")});
  }
  for (const char* rom : {"dorsiflexion", "plantarflexion", "inversion", "eversion"})
    c.push_back({QStringLiteral("%1_ci95_deg").arg(QLatin1String(rom)), QStringLiteral("{REAL}"),
                 QStringLiteral("deg (± half-width)")});
  c.push_back({QStringLiteral("sigma_mm"), QStringLiteral("{REAL}"), QStringLiteral("mm")});
  c.push_back({QStringLiteral("solver_converged"),
               QStringLiteral("INTEGER CHECK (solver_converged IN (0, 1))"),
               {}});
  c.push_back({QStringLiteral("solver_iterations"), QStringLiteral("INTEGER"), {}});
  c.push_back({QStringLiteral("solver_starts"), QStringLiteral("INTEGER"), {}});
  c.push_back({QStringLiteral("solver_best_start"), QStringLiteral("INTEGER"), {}});
  c.push_back({QStringLiteral("solver_final_cost_mm2"), QStringLiteral("{REAL}"),
               QStringLiteral("mm^2 (1/2 sum of squared residuals)")});
  c.push_back({QStringLiteral("solver_covariance_ok"),
               QStringLiteral("INTEGER CHECK (solver_covariance_ok IN (0, 1))"),
               {}});
  c.push_back({QStringLiteral("solver_termination"), QStringLiteral("TEXT"), {}});
  for (const char* kind : {"neutral", "flexion", "inversion"})
    c.push_back({QStringLiteral("%1_samples").arg(QLatin1String(kind)), QStringLiteral("BIGINT"),
                 QStringLiteral("poses")});
  c.push_back({QStringLiteral("registration_id"),
               QStringLiteral("BIGINT REFERENCES registrations(id) ON DELETE SET NULL"),
               {}});
  c.push_back({QStringLiteral("calibration_id"),
               QStringLiteral("BIGINT REFERENCES calibrations(id) ON DELETE SET NULL"),
               {}});
  return c;
}

}  // namespace

QStringList version5(QSqlDatabase& db, Backend backend) {
  QStringList s;
  const auto added = version5ResultColumns();
  for (const NewColumn& c : added)
    s << QStringLiteral("ALTER TABLE results ADD COLUMN %1 %2").arg(c.name, c.type);
  if (backend == Backend::Sqlite) {
    // The audit triggers name every column: rebuild the results triggers with the new ones.
    // (PostgreSQL's row_to_json picks them up by itself.)
    std::vector<Column> cols = columnsOf(db, QStringLiteral("results"));
    for (const NewColumn& c : added) cols.push_back({c.name, false});
    for (const char* op : {"INSERT", "UPDATE", "DELETE"}) {
      s << QStringLiteral("DROP TRIGGER audit_results_%1").arg(QString::fromLatin1(op).toLower());
      s << sqliteAuditTrigger(QStringLiteral("results"), QLatin1String(op), cols);
    }
  }
  s << QStringLiteral("CREATE INDEX results_by_registration ON results(registration_id)");
  s << QStringLiteral("CREATE INDEX results_by_calibration ON results(calibration_id)");
  for (const NewColumn& c : added)
    if (!c.unit.isEmpty())
      s << QStringLiteral(
               "INSERT INTO units (table_name, column_name, unit) VALUES ('results', '%1', "
               "'%2')")
               .arg(c.name, c.unit);
  return s;
}

// Version 6: the patient record and the trial decisions of issue 15. A patient gains a
// diagnosis, the involved side (for the limb symmetry index: involved / uninvolved) and an
// archive date (a patient with sessions is archived, never deleted); a trial gains the
// examiner's decision to leave it out of the analysis, with the reason (both audited).
QStringList version6(QSqlDatabase& db, Backend backend) {
  const std::vector<std::pair<QString, std::vector<NewColumn>>> added{
      {QStringLiteral("patients"),
       {{QStringLiteral("diagnosis"), QStringLiteral("TEXT"), {}},
        {QStringLiteral("involved_side"),
         QStringLiteral("TEXT CHECK (involved_side IN ('left', 'right'))"),
         {}},
        {QStringLiteral("archived_at"), QStringLiteral("TEXT"), {}}}},
      {QStringLiteral("trials"),
       {{QStringLiteral("excluded"),
         QStringLiteral("INTEGER NOT NULL DEFAULT 0 CHECK (excluded IN (0, 1))"),
         {}},
        {QStringLiteral("exclusion_reason"), QStringLiteral("TEXT"), {}}}},
  };
  QStringList s{QStringLiteral(
      "INSERT INTO units (table_name, column_name, unit) VALUES ('patients', 'archived_at', "
      "'ISO 8601 UTC')")};
  for (const auto& [table, columns] : added) {
    for (const NewColumn& c : columns)
      s << QStringLiteral("ALTER TABLE %1 ADD COLUMN %2 %3").arg(table, c.name, c.type);
    if (backend == Backend::Sqlite) {
      // The audit triggers name every column: rebuild them with the new ones.
      std::vector<Column> cols = columnsOf(db, table);
      for (const NewColumn& c : columns) cols.push_back({c.name, false});
      for (const char* op : {"INSERT", "UPDATE", "DELETE"}) {
        s << QStringLiteral("DROP TRIGGER audit_%1_%2")
                 .arg(table, QString::fromLatin1(op).toLower());
        s << sqliteAuditTrigger(table, QLatin1String(op), cols);
      }
    }
  }
  return s;
}

namespace {

// Version 7: the direction covariance of each axis, so that the axis angles' intervals can be
// recomputed from a stored result (progress over visits, left against right): the 3 × 3
// base-frame covariance of the unit direction, rad², as the angles' intervals use it (widened
// where the fit's bootstrap widened the direction interval); six columns per axis (xx, xy, xz,
// yy, yz, zz), all NULL when the fit had no covariance. Audited like every result column.
std::vector<NewColumn> version7ResultColumns() {
  std::vector<NewColumn> c;
  for (const char* axis : {"tc", "st"})
    for (const char* e : {"xx", "xy", "xz", "yy", "yz", "zz"})
      c.push_back({QStringLiteral("%1_dir_cov_%2_rad2").arg(QLatin1String(axis), QLatin1String(e)),
                   QStringLiteral("{REAL}"),
                   QStringLiteral("rad^2 (covariance of the unit direction, base frame)")});
  return c;
}

}  // namespace

QStringList version7(QSqlDatabase& db, Backend backend) {
  QStringList s;
  const auto added = version7ResultColumns();
  for (const NewColumn& c : added)
    s << QStringLiteral("ALTER TABLE results ADD COLUMN %1 %2").arg(c.name, c.type);
  if (backend == Backend::Sqlite) {
    // The audit triggers name every column: rebuild the results triggers with the new ones.
    std::vector<Column> cols = columnsOf(db, QStringLiteral("results"));
    for (const NewColumn& c : added) cols.push_back({c.name, false});
    for (const char* op : {"INSERT", "UPDATE", "DELETE"}) {
      s << QStringLiteral("DROP TRIGGER audit_results_%1").arg(QString::fromLatin1(op).toLower());
      s << sqliteAuditTrigger(QStringLiteral("results"), QLatin1String(op), cols);
    }
  }
  for (const NewColumn& c : added)
    s << QStringLiteral(
             "INSERT INTO units (table_name, column_name, unit) VALUES ('results', '%1', '%2')")
             .arg(c.name, c.unit);
  return s;
}

// Version 8: per-database secrets, created with the database and never exported or audited (the
// audit log would copy them). pseudonym_key: 32 random bytes, hex, the HMAC-SHA256 key of the
// patients' pseudonyms (storage/Pseudonym.h); SQLite's randomblob and PostgreSQL's
// gen_random_uuid both draw from the operating system's random source.
QStringList version8(Backend backend) {
  const QString key =
      backend == Backend::Sqlite
          ? QStringLiteral("lower(hex(randomblob(32)))")
          : QStringLiteral("replace(gen_random_uuid()::text || gen_random_uuid()::text, '-', '')");
  return {
      QStringLiteral("CREATE TABLE secrets (name TEXT PRIMARY KEY, value TEXT NOT NULL)"),
      QStringLiteral("INSERT INTO secrets (name, value) VALUES ('pseudonym_key', %1)").arg(key)};
}

// Version 9: content sealed in the audit chain (issue 18, storage/ContentCheck.h). A trial
// gains samples_sha256, the digest of its samples and poses written when its capture ends (so
// the audit entry of that update carries it); then every audited row is snapshotted as a
// BASELINE entry, so that from here on each row's latest entry holds all its current columns
// (migrations 5–7 added columns to rows whose entries predate them) and `db check` can compare
// every row with it. What was changed behind the application's back before this migration is
// blessed by the baseline: content sealing starts at schema 9.
QStringList version9(QSqlDatabase& db, Backend backend) {
  QStringList s{QStringLiteral("ALTER TABLE trials ADD COLUMN samples_sha256 TEXT")};
  if (backend == Backend::Sqlite) {
    std::vector<Column> cols = columnsOf(db, QStringLiteral("trials"));
    cols.push_back({QStringLiteral("samples_sha256"), false});
    for (const char* op : {"INSERT", "UPDATE", "DELETE"}) {
      s << QStringLiteral("DROP TRIGGER audit_trials_%1").arg(QString::fromLatin1(op).toLower());
      s << sqliteAuditTrigger(QStringLiteral("trials"), QLatin1String(op), cols);
    }
  }
  for (const QString& t : contentTables(9)) {
    QString json;
    if (backend == Backend::Sqlite) {
      std::vector<Column> cols = columnsOf(db, t);
      if (t == QLatin1String("trials")) cols.push_back({QStringLiteral("samples_sha256"), false});
      json = sqliteJson(cols, QString());
    } else {
      json = QStringLiteral("row_to_json(%1)::text").arg(t);
    }
    s << QStringLiteral(
             "INSERT INTO audit_log (at, who, table_name, row_id, operation, old_values, "
             "new_values) SELECT {NOW}, 'schema migration', '%1', id, 'BASELINE', NULL, %2 FROM "
             "%1 ORDER BY id")
             .arg(t, json);
  }
  return s;
}

// Version 10: the accounts of the people who use Turmell (issue 18, storage/Accounts.h). A
// clinical table: every change is audited and content-checked, so that a password hash or a role
// swapped behind the application's back shows in `db check`. password_hash is libsodium's
// Argon2id string (crypto_pwhash_str), which carries its own salt and cost settings.
// single_user marks the one account of a simulated demo database (`turmell-cli demo`), which
// commands use without a login while it is the only account.
QStringList version10(Backend backend) {
  const NewTable t{
      QStringLiteral("accounts"),
      QStringLiteral(
          "CREATE TABLE accounts (id {PK}, name TEXT NOT NULL UNIQUE, full_name TEXT NOT NULL "
          "DEFAULT '', role TEXT NOT NULL CHECK (role IN ('clinician', 'administrator', "
          "'researcher')), password_hash TEXT NOT NULL, disabled INTEGER NOT NULL DEFAULT 0 "
          "CHECK (disabled IN (0, 1)), single_user INTEGER NOT NULL DEFAULT 0 CHECK (single_user "
          "IN (0, 1)), created_at TEXT NOT NULL, password_changed_at TEXT NOT NULL)"),
      {"id", "name", "full_name", "role", "password_hash", "disabled", "single_user", "created_at",
       "password_changed_at"}};
  QStringList s = createAuditedTable(t, backend);
  for (const char* column : {"created_at", "password_changed_at"})
    s << QStringLiteral(
             "INSERT INTO units (table_name, column_name, unit) VALUES ('accounts', '%1', "
             "'ISO 8601 UTC')")
             .arg(QLatin1String(column));
  return s;
}

// Version 11: limits on failed sign-ins (storage/Accounts.h, authenticate). One row per account
// that has failed since its last sign-in: how many wrong passwords in a row, and until when the
// account is locked. A working table like capture_leases, not audited row by row (it changes on
// every attempt); each failed sign-in and each lock is an audit event instead (SIGNIN_FAILED,
// SIGNIN_LOCKED), with who tried from which OS user and host.
QStringList version11() {
  return {QStringLiteral(
              "CREATE TABLE signin_guard (account_id BIGINT PRIMARY KEY REFERENCES accounts(id) "
              "ON DELETE CASCADE, failures INTEGER NOT NULL DEFAULT 0 CHECK (failures >= 0), "
              "locked_until TEXT)"),
          QStringLiteral("INSERT INTO units (table_name, column_name, unit) VALUES "
                         "('signin_guard', 'locked_until', 'ISO 8601 UTC')")};
}

}  // namespace turmell::storage::schema::detail
