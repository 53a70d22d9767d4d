#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlError>
#include <QSqlQuery>

#include <QLoggingCategory>
#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include <QFileInfo>

#include "CliCommon.h"
#include "Commands.h"
#include "SignIn.h"
#include "turmell/session/TrialImuCheck.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/Backup.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/ServerRoles.h"

namespace turmell::cli {
namespace {

QCommandLineOption databaseOptionWithDefault() {
  return QCommandLineOption(
      QStringLiteral("database"),
      QStringLiteral("SQLite file, or \"postgresql:host=H port=P dbname=D user=U password=W\" "
                     "(default: %1).")
          .arg(storage::DatabaseConfig::defaultSqlitePath()),
      QStringLiteral("DB"));
}

// Who measured each session with which device, calibration and registration (traceability).
struct SessionTrace {
  qint64 id = 0;
  qint64 patient = 0;
  QString side;
  QString examiner;
  QString device;
  std::optional<qint64> calibration;
  std::optional<qint64> registration;
};

std::vector<SessionTrace> sessionTraces(storage::ClinicalRecords& records) {
  std::map<qint64, QString> examiners, devices;
  for (const storage::Examiner& e : records.examiners()) examiners[e.id] = e.name;
  for (const storage::Device& d : records.devices()) devices[d.id] = d.serial;
  std::vector<SessionTrace> out;
  for (const storage::Patient& p : records.patients()) {
    for (const storage::Session& s : records.sessionsOfPatient(p.id)) {
      SessionTrace t;
      t.id = s.id;
      t.patient = p.id;
      t.side = storage::toString(s.side);
      if (s.examinerId) t.examiner = examiners[*s.examinerId];
      if (s.deviceId) t.device = devices[*s.deviceId];
      t.calibration = s.calibrationId;
      const auto registrations = records.registrationsOfSession(s.id);
      if (!registrations.empty()) t.registration = registrations.back().id;
      out.push_back(t);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const SessionTrace& a, const SessionTrace& b) { return a.id < b.id; });
  return out;
}

QJsonArray sessionsJson(const std::vector<SessionTrace>& sessions) {
  auto orNull = [](const QString& s) { return s.isEmpty() ? QJsonValue() : QJsonValue(s); };
  auto idOrNull = [](std::optional<qint64> id) { return id ? QJsonValue(*id) : QJsonValue(); };
  QJsonArray list;
  for (const SessionTrace& t : sessions)
    list.append(QJsonObject{{QStringLiteral("id"), t.id},
                            {QStringLiteral("patient"), t.patient},
                            {QStringLiteral("side"), t.side},
                            {QStringLiteral("examiner"), orNull(t.examiner)},
                            {QStringLiteral("device"), orNull(t.device)},
                            {QStringLiteral("calibration"), idOrNull(t.calibration)},
                            {QStringLiteral("registration"), idOrNull(t.registration)}});
  return list;
}

int runCheck(const QStringList& arguments) {
  const QString command = QStringLiteral("db check");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Checks a Turmell database without changing it: SQLite integrity, schema version, the "
      "audit log's hash chain, every audited row's content against its latest audit entry and "
      "every sealed trial's samples against their digest (schema 9 on), and every trial with "
      "its stored samples. Exit 1 if the file is refused, damaged, its audit chain is broken, a "
      "row or a trial's samples were changed behind the application's back, or a change "
      "bypassed the application (direct SQL)."));
  const QCommandLineOption database = databaseOptionWithDefault();
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  parser.addOptions({database, json});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOrExit(parser, arguments, command)) return *exit;
  if (!parser.positionalArguments().isEmpty()) {
    printError(
        command,
        QStringLiteral("unexpected argument \"%1\"").arg(parser.positionalArguments().first()));
    return kExitUsage;
  }
  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MustExist, &config))
    return *exit;

  // Read-only: the file is never created, migrated or recovered; a file the user may only read
  // is checked as well.
  // (No quick_check: the full integrity check below reports instead.)
  storage::OpenReport report;
  auto db = storage::Database::open(config, storage::OpenOptions::asItIs(), &report);
  if (!db) {
    printError(command, report.message);
    return kExitDataError;
  }
  storage::AccessMode access = storage::AccessMode::Unprotected;
  if (auto exit =
          signIn(parser, signInOptions, *db, command, storage::Permission::Administer, &access))
    return *exit;

  QString integrity = QStringLiteral("ok");
  if (db->backend() == storage::Backend::Sqlite) {
    QSqlQuery q(db->connection());
    if (!q.exec(QStringLiteral("PRAGMA integrity_check(20)"))) {
      integrity = q.lastError().text();
    } else {
      QStringList problems;
      while (q.next()) problems << q.value(0).toString();
      integrity = problems.join(QStringLiteral("; "));
    }
  }
  const storage::ChainReport chain = storage::verifyAuditChain(*db);
  storage::ClinicalRecords records(*db);
  const auto trials = records.trialSummaries();
  const std::vector<SessionTrace> sessions = sessionTraces(records);
  // The content against the log (storage/ContentCheck.h): from schema 9, which seals it.
  constexpr int kSealedFromSchema = 9;
  const bool contentCheckable = db->schemaVersion() >= kSealedFromSchema;
  storage::ContentReport content;
  if (contentCheckable) content = storage::checkContent(*db);
  const bool contentOk = !contentCheckable || content.ok;
  const bool healthy = integrity == QLatin1String("ok") && chain.ok && contentOk;
  QJsonObject contentJson{{QStringLiteral("checked"), contentCheckable && content.error.isEmpty()}};
  if (!contentCheckable) {
    contentJson.insert(QStringLiteral("reason"),
                       QStringLiteral("schema %1 predates content sealing (schema %2): open the "
                                      "database with Turmell once to migrate it")
                           .arg(db->schemaVersion())
                           .arg(kSealedFromSchema));
  } else if (!content.error.isEmpty()) {
    contentJson.insert(QStringLiteral("reason"), content.error);
  } else {
    QJsonArray mismatches, direct;
    for (const storage::ContentMismatch& m : content.mismatches)
      mismatches.append(QJsonObject{{QStringLiteral("table"), m.table},
                                    {QStringLiteral("id"), m.id},
                                    {QStringLiteral("reason"), m.reason},
                                    {QStringLiteral("detail"), m.detail}});
    for (const storage::DirectSqlChange& d : content.directSql)
      direct.append(QJsonObject{{QStringLiteral("entry"), d.entryId},
                                {QStringLiteral("at"), d.at},
                                {QStringLiteral("who"), d.who},
                                {QStringLiteral("table"), d.table},
                                {QStringLiteral("id"), d.rowId},
                                {QStringLiteral("operation"), d.operation}});
    contentJson.insert(QStringLiteral("rows_checked"), content.rowsChecked);
    contentJson.insert(QStringLiteral("trials_sealed"), content.trialsSealed);
    contentJson.insert(QStringLiteral("trials_unsealed"), content.trialsUnsealed);
    contentJson.insert(QStringLiteral("mismatches"), mismatches);
    contentJson.insert(QStringLiteral("direct_sql"), direct);
  }

  if (parser.isSet(json)) {
    QJsonArray list;
    for (const storage::TrialSummary& t : trials) {
      // The IMU cross-check, recomputed from the stored samples (session/TrialImuCheck.h).
      const session::StoredTrialCheck imu = session::checkStoredTrial(records, t.trial.id);
      QJsonArray faults;
      for (const device::ImuFault& f : imu.faults) {
        faults.append(QJsonObject{
            {QStringLiteral("kind"), QString::fromLatin1(device::faultKindWord(f.kind))},
            {QStringLiteral("sensor"),
             f.sensor >= 0 ? QJsonValue(imu.profile.sensors[static_cast<std::size_t>(f.sensor)].id)
                           : QJsonValue(QJsonValue::Null)}});
      }
      list.append(QJsonObject{
          {QStringLiteral("id"), t.trial.id},
          {QStringLiteral("faults"), faults},
          {QStringLiteral("imu_checked"), imu.available},
          {QStringLiteral("imu_check"), imu.available ? QStringLiteral("done") : imu.reason},
          {QStringLiteral("session"), t.trial.sessionId},
          {QStringLiteral("kind"), storage::toString(t.trial.kind)},
          {QStringLiteral("status"), storage::toString(t.trial.status)},
          {QStringLiteral("samples"), t.storedSamples},
          {QStringLiteral("last_host_time_ms"),
           t.lastHostTime_ms ? QJsonValue(*t.lastHostTime_ms) : QJsonValue()}});
    }
    const QJsonObject out{
        {QStringLiteral("integrity"), integrity},
        {QStringLiteral("schema_version"), db->schemaVersion()},
        {QStringLiteral("audit_chain"), chain.ok ? QStringLiteral("ok") : chain.message},
        {QStringLiteral("audit_entries"), chain.sealed},
        {QStringLiteral("audit_unsealed"), chain.unsealed},
        {QStringLiteral("audit_head"), chain.headHash},
        {QStringLiteral("content"), contentJson},
        {QStringLiteral("access"), storage::toString(access)},
        {QStringLiteral("trials"), list},
        {QStringLiteral("sessions"), sessionsJson(sessions)}};
    printOut(QJsonDocument(out).toJson(QJsonDocument::Indented));
  } else {
    QString text =
        QStringLiteral(
            "database: %1\naccess: %8\nschema version: %2\nintegrity: %3\naudit "
            "chain: %4 (%5 entries, %6 not yet sealed, head %7)\n")
            .arg(config.describe())
            .arg(db->schemaVersion())
            .arg(integrity, chain.ok ? QStringLiteral("ok") : chain.message)
            .arg(chain.sealed)
            .arg(chain.unsealed)
            .arg(chain.headHash.left(16))
            .arg(access == storage::AccessMode::Unprotected
                     ? QStringLiteral("unprotected (no accounts: anyone who can open it can read "
                                      "and change it)")
                 : access == storage::AccessMode::SingleUser
                     ? QStringLiteral("single-user (a demo database)")
                     : QStringLiteral("accounts"));
    if (!contentCheckable || !content.error.isEmpty()) {
      text += QStringLiteral("content: not checked (%1)\n")
                  .arg(contentJson.value(QStringLiteral("reason")).toString());
    } else {
      text += QStringLiteral("content: %1 (%2 rows, %3 trials' samples sealed, %4 not sealed)\n")
                  .arg(content.ok ? QStringLiteral("ok")
                                  : QStringLiteral("%1 mismatch(es), %2 change(s) by direct SQL")
                                        .arg(content.mismatches.size())
                                        .arg(content.directSql.size()))
                  .arg(content.rowsChecked)
                  .arg(content.trialsSealed)
                  .arg(content.trialsUnsealed);
      for (const storage::ContentMismatch& m : content.mismatches)
        text += QStringLiteral("  %1 %2: %3 — %4\n").arg(m.table).arg(m.id).arg(m.reason, m.detail);
      for (const storage::DirectSqlChange& d : content.directSql)
        text += QStringLiteral("  audit entry %1 (%2): %3 of %4 %5 by %6\n")
                    .arg(d.entryId)
                    .arg(d.at, d.operation, d.table)
                    .arg(d.rowId)
                    .arg(d.who);
    }
    text += QStringLiteral("trials: %1\n").arg(trials.size());
    for (const storage::TrialSummary& t : trials)
      text += QStringLiteral("  trial %1 (session %2): %3, %4, %5 samples\n")
                  .arg(t.trial.id)
                  .arg(t.trial.sessionId)
                  .arg(storage::toString(t.trial.kind), storage::toString(t.trial.status))
                  .arg(t.storedSamples);
    text += QStringLiteral("sessions: %1\n").arg(sessions.size());
    for (const SessionTrace& t : sessions)
      text += QStringLiteral(
                  "  session %1 (patient %2, %3): examiner %4, device %5, calibration "
                  "%6, registration %7\n")
                  .arg(t.id)
                  .arg(t.patient)
                  .arg(t.side, t.examiner.isEmpty() ? QStringLiteral("none") : t.examiner,
                       t.device.isEmpty() ? QStringLiteral("none") : t.device,
                       t.calibration ? QString::number(*t.calibration) : QStringLiteral("none"),
                       t.registration ? QString::number(*t.registration) : QStringLiteral("none"));
    printOut(text);
  }
  if (!healthy) {
    QString why;
    if (integrity != QLatin1String("ok"))
      why = QStringLiteral("%1 is damaged: %2").arg(config.describe(), integrity);
    else if (!chain.ok)
      why = chain.message;
    else if (!content.error.isEmpty())
      why = content.error;
    else
      why = QStringLiteral(
                "%1: %2 row(s) do not match the audit log and %3 change(s) bypassed the "
                "application (direct SQL)")
                .arg(config.describe())
                .arg(content.mismatches.size())
                .arg(content.directSql.size());
    printError(command, why);
    return kExitDataError;
  }
  return kExitOk;
}

int runBackupOrRestore(const QStringList& arguments, bool restore) {
  const QString command = restore ? QStringLiteral("db restore") : QStringLiteral("db backup");
  QCommandLineParser parser;
  parser.setApplicationDescription(
      restore ? QStringLiteral("Restores an SQLite backup over the database (the replaced file is "
                               "kept as <DB>.before-restore). Close Turmell first.")
              : QStringLiteral("Writes a consistent copy of the SQLite database through SQLite's "
                               "backup API, also while a capture is running."));
  const QCommandLineOption database = databaseOptionWithDefault();
  const QCommandLineOption file(restore ? QStringLiteral("from") : QStringLiteral("to"),
                                QStringLiteral("The backup file."), QStringLiteral("FILE"));
  parser.addOptions({database, file});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOrExit(parser, arguments, command)) return *exit;
  if (!parser.isSet(file)) {
    printError(command, QStringLiteral("--%1 FILE is required").arg(file.names().first()));
    return kExitUsage;
  }
  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MayBeCreated, &config))
    return *exit;
  if (config.backend != storage::Backend::Sqlite) {
    printError(command, QStringLiteral("PostgreSQL databases are backed up with pg_dump"));
    return kExitUsage;
  }
  // An administrator's: of the database backed up or restored over, else (a database that is
  // gone or cannot be opened: what a restore is for) of the backup restored. A file that opens
  // as neither is left to the backup's own checks, which refuse it.
  {
    QStringList candidates{config.sqlitePath};
    if (restore) candidates << parser.value(file);
    for (const QString& path : candidates) {
      if (!QFileInfo(path).isFile()) continue;
      auto db = storage::Database::open(storage::DatabaseConfig::sqlite(path),
                                        storage::OpenOptions::asItIs());
      if (!db) continue;
      if (auto exit = signIn(parser, signInOptions, *db, command, storage::Permission::Administer))
        return *exit;
      break;
    }
  }
  const storage::BackupReport r =
      restore ? storage::restoreDatabase(parser.value(file), config.sqlitePath)
              : storage::backupFile(config.sqlitePath, parser.value(file));
  if (!r.ok) {
    printError(command, r.message);
    return kExitDataError;
  }
  return kExitOk;
}

int runGrant(const QStringList& arguments) {
  const QString command = QStringLiteral("db grant");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Sets up a clinic server (PostgreSQL) for the application's own role. Connects as the "
      "tables' owner, which brings the schema up to this version, then gives ROLE exactly what "
      "the application needs and nothing more: read and write the records, read the schema "
      "version, units and secrets, append to the audit log and seal its entries; no DDL, so the "
      "role can neither change the schema, switch off the audit triggers nor rewrite the log. "
      "Run it after creating the role and after every upgrade; the application then connects "
      "as ROLE. See docs/security.md, \"The clinic server\"."));
  const QCommandLineOption database(
      QStringLiteral("database"),
      QStringLiteral("The owner's settings: \"postgresql:host=H port=P dbname=D user=OWNER "
                     "password=W [schema=S]\"."),
      QStringLiteral("DB"));
  const QCommandLineOption role(QStringLiteral("role"),
                                QStringLiteral("The role the application connects as (it must "
                                               "exist, own nothing and not be a superuser)."),
                                QStringLiteral("ROLE"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  parser.addOptions({database, role, json});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOrExit(parser, arguments, command)) return *exit;
  if (!parser.isSet(database) || !parser.isSet(role)) {
    printError(command, QStringLiteral("--database DB and --role ROLE are required"));
    return kExitUsage;
  }
  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MayBeCreated, &config))
    return *exit;
  if (config.backend != storage::Backend::Postgres) {
    printError(command, QStringLiteral("roles are a PostgreSQL server's; an SQLite file is "
                                       "protected by its file permissions"));
    return kExitUsage;
  }
  storage::OpenReport report;
  auto db = storage::Database::open(config, &report);
  if (!db) {
    printError(command, report.message);
    return kExitDataError;
  }
  if (auto exit = signIn(parser, signInOptions, *db, command, storage::Permission::Administer))
    return *exit;
  const storage::ServerGrantReport grant = storage::grantApplicationRole(*db, parser.value(role));
  if (!grant.ok) {
    printError(command, grant.message);
    return kExitDataError;
  }
  if (parser.isSet(json)) {
    printOut(
        QJsonDocument(
            QJsonObject{{QStringLiteral("role"), parser.value(role)},
                        {QStringLiteral("schema_version"), db->schemaVersion()},
                        {QStringLiteral("migrated_from"), report.foundVersion},
                        {QStringLiteral("read_write"), QJsonArray::fromStringList(grant.readWrite)},
                        {QStringLiteral("read_only"), QJsonArray::fromStringList(grant.readOnly)},
                        {QStringLiteral("append_and_seal"), grant.auditLog},
                        {QStringLiteral("sequences"), grant.sequences}})
            .toJson(QJsonDocument::Indented));
  } else {
    printOut(QStringLiteral("%1: schema %2%3; role %4 may read and write %5 tables, read %6 (%7) "
                            "and append to and seal %8; it owns nothing and may not change the "
                            "schema\n")
                 .arg(config.describe())
                 .arg(db->schemaVersion())
                 .arg(report.foundVersion > 0 && report.foundVersion < db->schemaVersion()
                          ? QStringLiteral(" (migrated from %1)").arg(report.foundVersion)
                          : QString())
                 .arg(parser.value(role))
                 .arg(grant.readWrite.size())
                 .arg(grant.readOnly.size())
                 .arg(grant.readOnly.join(QStringLiteral(", ")))
                 .arg(grant.auditLog));
  }
  return kExitOk;
}

}  // namespace

int runDb(const QStringList& arguments) {
  // The one-line error on stderr says what the storage log would; QT_LOGGING_RULES still wins.
  QLoggingCategory::setFilterRules(
      QStringLiteral("turmell.storage.info=false\nturmell.storage.warning=false"));
  const QString sub = arguments.value(1);
  QStringList rest = arguments.mid(2);
  rest.prepend(QStringLiteral("db ") + sub);
  if (sub == QLatin1String("check")) return runCheck(rest);
  if (sub == QLatin1String("backup")) return runBackupOrRestore(rest, false);
  if (sub == QLatin1String("restore")) return runBackupOrRestore(rest, true);
  if (sub == QLatin1String("grant")) return runGrant(rest);
  if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
    printOut(
        QStringLiteral("Usage: turmell-cli db check|backup|restore|grant [options]\n"
                       "  check    verify integrity, schema, audit chain; list trials\n"
                       "  backup   --to FILE: online backup through SQLite's backup API\n"
                       "  restore  --from FILE: restore a checked backup\n"
                       "  grant    --role ROLE: a clinic server's least-privilege role\n"));
    return kExitOk;
  }
  printError(QStringLiteral("db"),
             sub.isEmpty() ? QStringLiteral("no subcommand given (check, backup, restore, grant)")
                           : QStringLiteral("unknown subcommand \"%1\" (check, backup, "
                                            "restore, grant)")
                                 .arg(sub));
  return kExitUsage;
}

}  // namespace turmell::cli
