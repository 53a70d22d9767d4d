#pragma once

#include <QSqlDatabase>
#include <QString>
#include <functional>
#include <memory>
#include <vector>

#include "turmell/storage/DatabaseConfig.h"

// One connection to the clinical records database, opened only after the file (or server
// schema) has been recognised, checked and migrated to the current schema.
namespace turmell::storage {

// The schema this build writes. Older databases are migrated forward on open; newer ones are
// refused.
inline constexpr int kSchemaVersion = 11;

// SQLite `PRAGMA application_id` of a Turmell database ("TRML").
inline constexpr int kApplicationId = 0x54524D4C;

enum class OpenStatus {
  Ok,
  CannotOpen,       // the file or server could not be reached or created
  NotADatabase,     // not an SQLite file at all (text, random bytes, truncated header)
  ForeignDatabase,  // a database, but not one of Turmell's
  NewerSchema,      // made by a newer Turmell
  Damaged,          // corrupt pages, failed integrity check
  MigrationFailed,  // a forward migration failed (the database is left at its old version)
};

struct OpenOptions {
  bool migrate = true;                // migrate older schemas forward (else refuse them)
  bool recoverInterrupted = true;     // mark trials whose writer died as interrupted
  bool checkIntegrity = true;         // PRAGMA quick_check before use
  bool backupBeforeMigration = true;  // SQLite: "<file>.v<N>.bak" through the backup API
  // SQLite: open the file read-only and change nothing (db check, checking a backup): no file
  // or folder is created, nothing migrated or recovered, the journal mode left as it is; an
  // empty file or one without a Turmell schema is refused, an older schema is opened as it is
  // (schemaVersion() says which). Works on a file the user may only read. Implies !migrate,
  // !recoverInterrupted, !backupBeforeMigration.
  bool readOnly = false;

  // Reading as it is, on either backend (db check, a worker's reads, a sign-in before a backup):
  // readOnly, and — since readOnly applies to SQLite files only — no migration, recovery or
  // pre-migration backup on a PostgreSQL schema either. No quick_check: a caller that wants the
  // integrity runs its own (db check the full one).
  static OpenOptions asItIs() {
    OpenOptions o;
    o.readOnly = true;
    o.migrate = false;
    o.recoverInterrupted = false;
    o.checkIntegrity = false;
    o.backupBeforeMigration = false;
    return o;
  }
};

struct OpenReport {
  OpenStatus status = OpenStatus::CannotOpen;
  QString message;                      // one line, for the user, when status != Ok
  int foundVersion = 0;                 // schema version of the file before migration (0: new file)
  int version = 0;                      // schema version now
  QString migrationBackup;              // path of the pre-migration backup, if one was made
  std::vector<qint64> recoveredTrials;  // trials marked interrupted on this open
};

QString toString(OpenStatus status);

class Database {
 public:
  // Opens (creating if absent) the database of `config`. Returns nullptr and fills `report` when
  // the database is refused; never returns a half-opened database. The connection belongs to the
  // calling thread.
  static std::unique_ptr<Database> open(const DatabaseConfig& config, const OpenOptions& options,
                                        OpenReport* report = nullptr);
  static std::unique_ptr<Database> open(const DatabaseConfig& config,
                                        OpenReport* report = nullptr) {
    return open(config, OpenOptions{}, report);
  }

  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  QSqlDatabase& connection() { return m_db; }
  Backend backend() const { return m_config.backend; }
  const DatabaseConfig& config() const { return m_config; }
  int schemaVersion() const { return m_version; }

  // Runs `work` in one write transaction: the audit actor is set first, the audit log's hash
  // chain is extended over the new entries before COMMIT. `work` returns false (after setting
  // `error`) to roll back. Returns true when committed.
  bool write(const std::function<bool(QSqlDatabase&, QString* error)>& work,
             QString* error = nullptr);

  // Low-level transaction control for the capture writer: BEGIN (IMMEDIATE on SQLite); with
  // `audited`, the actor is set and commit() seals the audit chain.
  bool begin(bool audited, QString* error);
  bool commit(QString* error);
  void rollback();

  // The actor recorded in the audit log for writes through this connection:
  // "<actor> — account <name> (<role>), OS user <user> on <host> (Turmell <version>)", or
  // "… — no account, OS user …" before a sign-in (AuditLog.h, parseActor).
  QString actor() const;
  // The account that writes from now on (storage::actAs).
  void setAccount(const QString& name, const QString& role) {
    m_config.account = name;
    m_config.accountRole = role;
  }

  // Marks trials still "recording" whose writer is gone (dead process on this host, or no
  // heartbeat for `staleMs`) as interrupted, keeping their samples. Returns their ids.
  std::vector<qint64> recoverInterruptedTrials(qint64 staleMs = 10000, QString* error = nullptr);

 private:
  Database() = default;
  bool sealAuditChain(QString* error);

  QSqlDatabase m_db;
  QString m_connectionName;
  DatabaseConfig m_config;
  int m_version = 0;
  bool m_inTransaction = false;
  bool m_audited = false;
};

}  // namespace turmell::storage
