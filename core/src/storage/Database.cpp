#include "turmell/storage/Database.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDriver>
#include <QSqlQuery>
#include <QSysInfo>
#include <QUrl>
#include <atomic>

#include "Schema.h"
#include "SqlUtil.h"
#include "turmell/Version.h"
#include "turmell/io/SafeFile.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/Backup.h"

#ifdef Q_OS_UNIX
#include <pwd.h>
#include <unistd.h>
#endif

Q_LOGGING_CATEGORY(lcStorage, "turmell.storage", QtInfoMsg)

namespace turmell::storage {
namespace {

std::atomic<int> g_connectionCounter{0};

// Why the role connected to a PostgreSQL schema at `found` (0: no tables yet) cannot migrate it,
// or empty when it can: it must own the schema's tables, or for a new schema be allowed to
// create in it. The application's least-privilege role never can (ServerRoles.h). found < 0:
// the schema itself is missing and the caller knows the role may not create it.
QString postgresMigrationRefusal(QSqlDatabase& db, int found) {
  if (found >= 0) {
    const QString query =
        found == 0 ? QStringLiteral("SELECT has_schema_privilege(current_schema(), 'CREATE')")
                   : QStringLiteral(
                         "SELECT pg_get_userbyid(relowner) = current_user FROM pg_class "
                         "WHERE oid = to_regclass('turmell_schema')");
    const auto allowed = sql::scalar(db, query);
    if (!allowed || allowed->isNull() || allowed->toBool()) return {};
  }
  const QString role =
      sql::scalar(db, QStringLiteral("SELECT current_user")).value_or(QVariant()).toString();
  return QStringLiteral(
             "the role %1 may not change the schema (it is the application's role, which owns "
             "nothing): the tables' owner migrates it and grants the role its privileges with "
             "'turmell-cli db grant --database <the owner's settings> --role %1'")
      .arg(role);
}

// What to do about a TLS failure, appended to libpq's message; empty for any other failure.
QString tlsHint(const DatabaseConfig& config, const QString& message) {
  const QString m = message.toLower();
  const QString authority =
      config.pgSslRootCert.isEmpty()
          ? QStringLiteral("libpq's default ~/.postgresql/root.crt, as no sslrootcert= is set")
          : config.pgSslRootCert;
  if (m.contains(QLatin1String("root certificate file")))
    return QStringLiteral(" (sslmode=%1 needs the clinic's certificate authority: %2)")
        .arg(config.pgSslMode, authority);
  if (m.contains(QLatin1String("certificate verify failed")))
    return QStringLiteral(
               " (the server's certificate is not signed by the certificate authority in %1; "
               "sslmode=%2)")
        .arg(authority, config.pgSslMode);
  if (m.contains(QLatin1String("does not match host name")) ||
      m.contains(QLatin1String("server certificate for")))
    return QStringLiteral(
               " (the server's certificate is for another host name than %1; "
               "sslmode=verify-full checks it)")
        .arg(config.pgHost);
  if (m.contains(QLatin1String("no encryption")))
    return QStringLiteral(" (the server accepts this account over TLS only; sslmode=%1)")
        .arg(config.pgSslMode);
  if (m.contains(QLatin1String("server does not support ssl")))
    return QStringLiteral(" (the server has no TLS; sslmode=%1 requires it)").arg(config.pgSslMode);
  return {};
}

bool looksDamaged(const QString& message) {
  const QString m = message.toLower();
  return m.contains(QLatin1String("malformed")) || m.contains(QLatin1String("not a database")) ||
         m.contains(QLatin1String("corrupt")) || m.contains(QLatin1String("disk i/o"));
}

// The operating-system user running Turmell: the password database's name of the effective
// user (not $USER, which any caller can set), else the environment's.
QString osUser() {
#ifdef Q_OS_UNIX
  if (const passwd* pw = ::getpwuid(::geteuid()); pw && pw->pw_name && *pw->pw_name)
    return QString::fromLocal8Bit(pw->pw_name);
#endif
  QString user = qEnvironmentVariable("USER");
  if (user.isEmpty()) user = qEnvironmentVariable("USERNAME");
  if (user.isEmpty()) user = QStringLiteral("unknown user");
  return user;
}

struct Refusal {
  OpenStatus status;
  QString message;
};

// Reads the first 100 bytes of an existing SQLite file and recognises its header.
std::optional<Refusal> checkSqliteHeader(const QString& path) {
  QFileInfo info(path);
  if (!info.exists() || info.size() == 0) return std::nullopt;
  if (info.isDir())
    return Refusal{OpenStatus::CannotOpen, QStringLiteral("%1 is a directory").arg(path)};
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    return Refusal{OpenStatus::CannotOpen,
                   QStringLiteral("cannot read %1: %2").arg(path, f.errorString())};
  const QByteArray header = f.read(100);
  static const QByteArray magic("SQLite format 3\0", 16);
  if (header.size() < 100 || !header.startsWith(magic))
    return Refusal{OpenStatus::NotADatabase,
                   QStringLiteral("%1 is not a Turmell database (not an SQLite file)").arg(path)};
  return std::nullopt;
}

}  // namespace

QString toString(OpenStatus status) {
  switch (status) {
    case OpenStatus::Ok:
      return QStringLiteral("ok");
    case OpenStatus::CannotOpen:
      return QStringLiteral("cannot open");
    case OpenStatus::NotADatabase:
      return QStringLiteral("not a database");
    case OpenStatus::ForeignDatabase:
      return QStringLiteral("foreign database");
    case OpenStatus::NewerSchema:
      return QStringLiteral("newer schema");
    case OpenStatus::Damaged:
      return QStringLiteral("damaged");
    case OpenStatus::MigrationFailed:
      return QStringLiteral("migration failed");
  }
  return {};
}

std::unique_ptr<Database> Database::open(const DatabaseConfig& config, const OpenOptions& options,
                                         OpenReport* reportOut) {
  OpenReport localReport;
  OpenReport& report = reportOut ? *reportOut : localReport;
  report = OpenReport{};
  auto refuse = [&](OpenStatus status, const QString& message) -> std::unique_ptr<Database> {
    report.status = status;
    report.message = message.simplified();
    qCWarning(lcStorage).noquote() << "database refused:" << message;
    return nullptr;
  };

  std::unique_ptr<Database> self(new Database);
  self->m_config = config;
  self->m_connectionName =
      QStringLiteral("turmell-storage-%1").arg(g_connectionCounter.fetch_add(1));
  const bool sqlite = config.backend == Backend::Sqlite;
  const QString where = config.describe();

  const bool readOnly = sqlite && options.readOnly;
  if (sqlite) {
    if (config.sqlitePath.isEmpty())
      return refuse(OpenStatus::CannotOpen, QStringLiteral("no database file given"));
    if (auto r = checkSqliteHeader(config.sqlitePath)) return refuse(r->status, r->message);
    const QFileInfo info(config.sqlitePath);
    if (readOnly) {
      if (!info.exists())
        return refuse(OpenStatus::CannotOpen,
                      QStringLiteral("%1 does not exist").arg(config.sqlitePath));
      if (!info.isFile())
        return refuse(OpenStatus::CannotOpen,
                      QStringLiteral("%1 is not a regular file").arg(config.sqlitePath));
      if (info.size() == 0)
        return refuse(
            OpenStatus::NotADatabase,
            QStringLiteral("%1 is an empty file, not a Turmell database").arg(config.sqlitePath));
    } else if (!info.exists() && config.sqlitePath != QLatin1String(":memory:")) {
      // A new database: its folder 0700, the file 0600 (SQLite's journals take its mode).
      if (auto error = io::makePrivateFolder(info.absolutePath()))
        return refuse(OpenStatus::CannotOpen, *error);
      if (auto error = io::createPrivateFile(config.sqlitePath))
        return refuse(OpenStatus::CannotOpen, *error);
    } else if (auto refused = io::checkOutputPath(config.sqlitePath)) {
      return refuse(OpenStatus::CannotOpen, *refused);
    }
    self->m_db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), self->m_connectionName);
    self->m_db.setDatabaseName(config.sqlitePath);
    self->m_db.setConnectOptions(
        readOnly ? QStringLiteral("QSQLITE_BUSY_TIMEOUT=10000;QSQLITE_OPEN_READONLY")
                 : QStringLiteral("QSQLITE_BUSY_TIMEOUT=10000"));
  } else {
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QPSQL")))
      return refuse(OpenStatus::CannotOpen,
                    QStringLiteral("the PostgreSQL driver (QPSQL) is not installed"));
    self->m_db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), self->m_connectionName);
    self->m_db.setHostName(config.pgHost);
    self->m_db.setPort(config.pgPort);
    self->m_db.setDatabaseName(config.pgDatabase);
    self->m_db.setUserName(config.pgUser);
    self->m_db.setPassword(config.pgPassword);
    self->m_db.setConnectOptions(config.postgresConnectOptions());
  }
  if (!self->m_db.open()) {
    QString message =
        QStringLiteral("cannot open %1: %2").arg(where, sql::errorText(self->m_db.lastError()));
    if (!sqlite) message += tlsHint(config, message);
    return refuse(OpenStatus::CannotOpen, message);
  }

  QString error;
  QSqlDatabase& db = self->m_db;
  if (sqlite) {
    // Recognise the file before changing anything in it.
    auto appId = sql::scalar(db, QStringLiteral("PRAGMA application_id"), &error);
    if (!appId && readOnly) {
      // A WAL database in a folder the user cannot write: SQLite cannot make its shared-memory
      // file, so read the file as immutable (nothing else may write it meanwhile; a check).
      self->m_db.close();
      self->m_db.setDatabaseName(QStringLiteral("file:%1?immutable=1")
                                     .arg(QString::fromUtf8(QUrl::toPercentEncoding(
                                         QFileInfo(config.sqlitePath).absoluteFilePath(), "/"))));
      self->m_db.setConnectOptions(
          QStringLiteral("QSQLITE_BUSY_TIMEOUT=10000;QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI"));
      if (self->m_db.open())
        appId = sql::scalar(db, QStringLiteral("PRAGMA application_id"), &error);
    }
    if (!appId) {
      return refuse(looksDamaged(error) ? OpenStatus::Damaged : OpenStatus::CannotOpen,
                    QStringLiteral("%1 cannot be read: %2").arg(where, error));
    }
    const QStringList tables = schema::existingTables(db, Backend::Sqlite);
    const int version = schema::storedVersion(db, Backend::Sqlite, &error);
    if (appId->toInt() != kApplicationId && !(tables.isEmpty() && version == 0))
      return refuse(OpenStatus::ForeignDatabase,
                    QStringLiteral("%1 is not a Turmell database (another application's SQLite "
                                   "file)")
                        .arg(where));
    if (options.checkIntegrity && !tables.isEmpty()) {
      QSqlQuery q(db);
      if (!q.exec(QStringLiteral("PRAGMA quick_check(5)")))
        return refuse(OpenStatus::Damaged,
                      QStringLiteral("%1 is damaged: %2").arg(where, sql::errorText(q)));
      QStringList problems;
      while (q.next()) problems << q.value(0).toString();
      if (problems != QStringList{QStringLiteral("ok")})
        return refuse(
            OpenStatus::Damaged,
            QStringLiteral("%1 is damaged: %2").arg(where, problems.join(QStringLiteral("; "))));
    }
    if (readOnly && tables.isEmpty() && version == 0)
      return refuse(OpenStatus::NotADatabase,
                    QStringLiteral("%1 holds no Turmell schema (an empty SQLite file)").arg(where));
    if (readOnly && version <= 0)
      return refuse(OpenStatus::Damaged,
                    QStringLiteral("%1 has Turmell tables but schema version %2: damaged")
                        .arg(where)
                        .arg(version));
  }
  if (sqlite && !readOnly) {
    for (const char* pragma : {"PRAGMA foreign_keys = ON", "PRAGMA synchronous = FULL"}) {
      if (!sql::exec(db, QLatin1String(pragma), &error))
        return refuse(OpenStatus::CannotOpen, QStringLiteral("%1: %2").arg(where, error));
    }
    const auto mode = sql::scalar(db, QStringLiteral("PRAGMA journal_mode = WAL"), &error);
    if (!mode)
      return refuse(looksDamaged(error) ? OpenStatus::Damaged : OpenStatus::CannotOpen,
                    QStringLiteral("%1: %2").arg(where, error));
    if (mode->toString().toLower() != QLatin1String("wal"))
      qCWarning(lcStorage) << "journal mode is" << mode->toString() << "not WAL for" << where;
  } else if (!sqlite) {
    if (!config.pgSchema.isEmpty()) {
      // Created only when absent: the application's least-privilege role (ServerRoles.h) may
      // use the schema but not create one, and PostgreSQL checks that before IF NOT EXISTS.
      QSqlQuery exists(db);
      exists.prepare(QStringLiteral("SELECT 1 FROM pg_namespace WHERE nspname = ?"));
      exists.addBindValue(config.pgSchema);
      if (!sql::execPrepared(exists, &error))
        return refuse(OpenStatus::CannotOpen, QStringLiteral("%1: %2").arg(where, error));
      if (!exists.next()) {
        const auto mayCreate = sql::scalar(
            db, QStringLiteral("SELECT has_database_privilege(current_database(), 'CREATE')"));
        if (mayCreate && !mayCreate->isNull() && !mayCreate->toBool())
          return refuse(OpenStatus::MigrationFailed,
                        QStringLiteral("%1 holds no Turmell schema yet, and %2")
                            .arg(where, postgresMigrationRefusal(db, -1)));
        if (!sql::exec(db, QStringLiteral("CREATE SCHEMA %1").arg(config.pgSchema), &error))
          return refuse(OpenStatus::CannotOpen, QStringLiteral("%1: %2").arg(where, error));
      }
      if (!sql::exec(db, QStringLiteral("SET search_path TO %1").arg(config.pgSchema), &error))
        return refuse(OpenStatus::CannotOpen, QStringLiteral("%1: %2").arg(where, error));
    }
    sql::exec(db, QStringLiteral("SET client_min_messages TO warning"), nullptr);
    const QStringList tables = schema::existingTables(db, Backend::Postgres);
    const int version = schema::storedVersion(db, Backend::Postgres, &error);
    if (version < 0)
      return refuse(OpenStatus::CannotOpen, QStringLiteral("%1: %2").arg(where, error));
    if (version == 0 && !tables.isEmpty())
      return refuse(OpenStatus::ForeignDatabase,
                    QStringLiteral("%1 holds tables that are not Turmell's").arg(where));
  }

  const int found = schema::storedVersion(db, config.backend, &error);
  if (found < 0)
    return refuse(OpenStatus::Damaged,
                  QStringLiteral("%1: cannot read the schema version: %2").arg(where, error));
  report.foundVersion = found;
  if (found > kSchemaVersion)
    return refuse(OpenStatus::NewerSchema,
                  QStringLiteral("%1 was written by a newer Turmell (schema %2; this version "
                                 "reads up to %3)")
                      .arg(where)
                      .arg(found)
                      .arg(kSchemaVersion));
  if (found > 0) {
    const QStringList tables = schema::existingTables(db, config.backend);
    for (const QString& t : schema::requiredTables(found)) {
      if (!tables.contains(t))
        return refuse(OpenStatus::Damaged,
                      QStringLiteral("%1 is damaged: table %2 is missing").arg(where, t));
    }
  }
  if (readOnly) {
    // Opened as it is: an older schema is reported, never migrated.
    self->m_version = found;
    report.version = found;
    report.status = OpenStatus::Ok;
    report.message.clear();
    return self;
  }
  if (found < kSchemaVersion) {
    if (found > 0 && !options.migrate)
      return refuse(OpenStatus::MigrationFailed,
                    QStringLiteral("%1 has the older schema %2 and must be migrated to %3")
                        .arg(where)
                        .arg(found)
                        .arg(kSchemaVersion));
    if (found > 0 && sqlite && options.backupBeforeMigration) {
      report.migrationBackup = config.sqlitePath + QStringLiteral(".v%1.bak").arg(found);
      const BackupReport b = backupDatabase(*self, report.migrationBackup);
      if (!b.ok)
        return refuse(OpenStatus::MigrationFailed,
                      QStringLiteral("%1: no backup before migration: %2").arg(where, b.message));
    }
    // A clinic server's application role owns nothing and may not change the schema: say so,
    // and who can, rather than fail on the migration's first statement.
    if (!sqlite) {
      const QString who = postgresMigrationRefusal(db, found);
      if (!who.isEmpty())
        return refuse(OpenStatus::MigrationFailed,
                      found == 0
                          ? QStringLiteral("%1 holds no Turmell schema yet, and %2").arg(where, who)
                          : QStringLiteral("%1 has schema %2 and this version needs %3, "
                                           "but %4")
                                .arg(where)
                                .arg(found)
                                .arg(kSchemaVersion)
                                .arg(who));
    }
    // SQLite: create or migrate under one exclusive transaction, reading the version again
    // inside it: of two processes opening a new file at once, the second waits and then finds
    // the schema made.
    if (sqlite && !sql::exec(db, QStringLiteral("BEGIN EXCLUSIVE"), &error))
      return refuse(OpenStatus::MigrationFailed, QStringLiteral("%1: %2").arg(where, error));
    const int current = sqlite ? schema::storedVersion(db, config.backend, &error) : found;
    bool migrated = current >= 0;
    if (migrated && current < kSchemaVersion)
      migrated = schema::migrate(db, config.backend, current, kSchemaVersion, &error);
    if (sqlite) {
      if (migrated && !sql::exec(db, QStringLiteral("COMMIT"), &error)) migrated = false;
      if (!migrated) sql::exec(db, QStringLiteral("ROLLBACK"), nullptr);
    }
    if (!migrated)
      return refuse(OpenStatus::MigrationFailed, QStringLiteral("%1: %2").arg(where, error));
  }
  self->m_version = kSchemaVersion;
  report.version = kSchemaVersion;

  if (options.recoverInterrupted) {
    report.recoveredTrials = self->recoverInterruptedTrials(10000, &error);
    if (!error.isEmpty()) qCWarning(lcStorage) << "interrupted-trial recovery:" << error;
  }
  report.status = OpenStatus::Ok;
  report.message.clear();
  return self;
}

Database::~Database() {
  if (m_inTransaction) rollback();
  m_db.close();
  m_db = QSqlDatabase();
  QSqlDatabase::removeDatabase(m_connectionName);
}

QString Database::actor() const {
  const QString user = osUser();
  const QString context = m_config.actor.isEmpty() ? user : m_config.actor;
  const QString account =
      m_config.account.isEmpty()
          ? QStringLiteral("no account")
          : QStringLiteral("account %1 (%2)").arg(m_config.account, m_config.accountRole);
  return QStringLiteral("%1 — %2, OS user %3 on %4 (Turmell %5)")
      .arg(context, account, user, QSysInfo::machineHostName(), QLatin1String(kVersion));
}

bool Database::begin(bool audited, QString* error) {
  Q_ASSERT(!m_inTransaction);
  const bool sqlite = m_config.backend == Backend::Sqlite;
  if (!sql::exec(m_db, sqlite ? QStringLiteral("BEGIN IMMEDIATE") : QStringLiteral("BEGIN"), error))
    return false;
  m_inTransaction = true;
  m_audited = audited;
  if (audited) {
    QSqlQuery q(m_db);
    q.prepare(sqlite ? QStringLiteral("UPDATE audit_actor SET who = ? WHERE id = 1")
                     : QStringLiteral("SELECT set_config('turmell.actor', ?, true)"));
    q.addBindValue(actor());
    if (!sql::execPrepared(q, error)) {
      rollback();
      return false;
    }
  }
  return true;
}

bool Database::commit(QString* error) {
  Q_ASSERT(m_inTransaction);
  if (m_audited) {
    if (!sealAuditChain(error)) {
      rollback();
      return false;
    }
    if (m_config.backend == Backend::Sqlite &&
        !sql::exec(m_db, QStringLiteral("UPDATE audit_actor SET who = NULL WHERE id = 1"), error)) {
      rollback();
      return false;
    }
  }
  if (!sql::exec(m_db, QStringLiteral("COMMIT"), error)) {
    rollback();
    return false;
  }
  m_inTransaction = false;
  return true;
}

void Database::rollback() {
  if (!m_inTransaction) return;
  sql::exec(m_db, QStringLiteral("ROLLBACK"), nullptr);
  m_inTransaction = false;
}

bool Database::write(const std::function<bool(QSqlDatabase&, QString*)>& work, QString* error) {
  QString message;
  if (!begin(true, &message)) {
    if (error) *error = message;
    return false;
  }
  if (!work(m_db, &message)) {
    rollback();
    if (error) *error = message.isEmpty() ? QStringLiteral("write failed") : message;
    return false;
  }
  if (!commit(&message)) {
    if (error) *error = message;
    return false;
  }
  return true;
}

bool Database::sealAuditChain(QString* error) {
  if (m_config.backend == Backend::Postgres &&
      !sql::exec(m_db,
                 QStringLiteral("SELECT pg_advisory_xact_lock(hashtext('turmell.audit.' || "
                                "current_schema()))"),
                 error))
    return false;
  QSqlQuery head(m_db);
  if (!head.exec(QStringLiteral(
          "SELECT chain_seq, hash FROM audit_log WHERE chain_seq IS NOT NULL ORDER BY chain_seq "
          "DESC LIMIT 1"))) {
    if (error) *error = sql::errorText(head);
    return false;
  }
  qint64 seq = 0;
  QString prev;
  if (head.next()) {
    seq = head.value(0).toLongLong();
    prev = head.value(1).toString();
  }
  QSqlQuery pending(m_db);
  if (!pending.exec(QStringLiteral(
          "SELECT id, at, who, table_name, row_id, operation, old_values, new_values FROM "
          "audit_log WHERE chain_seq IS NULL ORDER BY id"))) {
    if (error) *error = sql::errorText(pending);
    return false;
  }
  std::vector<AuditEntry> entries;
  while (pending.next()) {
    AuditEntry e;
    e.id = pending.value(0).toLongLong();
    e.at = pending.value(1).toString();
    e.who = pending.value(2).toString();
    e.table = pending.value(3).toString();
    e.rowId = pending.value(4).toLongLong();
    e.operation = pending.value(5).toString();
    e.oldValues = pending.value(6).toString();
    e.newValues = pending.value(7).toString();
    entries.push_back(std::move(e));
  }
  if (entries.empty()) return true;
  QSqlQuery seal(m_db);
  seal.prepare(
      QStringLiteral("UPDATE audit_log SET chain_seq = ?, prev_hash = ?, hash = ? WHERE id = ?"));
  for (AuditEntry& e : entries) {
    e.chainSeq = ++seq;
    const QString hash = chainHash(e, prev);
    seal.addBindValue(seq);
    seal.addBindValue(prev.isEmpty() ? QVariant() : QVariant(prev));
    seal.addBindValue(hash);
    seal.addBindValue(e.id);
    if (!sql::execPrepared(seal, error)) return false;
    prev = hash;
  }
  return true;
}

}  // namespace turmell::storage
