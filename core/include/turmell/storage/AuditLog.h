#pragma once

#include <QJsonObject>
#include <QSqlDatabase>
#include <QString>
#include <optional>
#include <vector>

#include "turmell/storage/Database.h"

// The append-only audit log. Database triggers write one entry for every insert, update and
// delete of clinical data (also by direct SQL); each committed entry is sealed into a SHA-256
// hash chain: hash_n = SHA-256(canonical(entry_n) ‖ hash_{n−1}).
namespace turmell::storage {

struct AuditEntry {
  qint64 id = 0;
  std::optional<qint64> chainSeq;  // position in the chain; none until sealed
  QString at;                      // UTC, ISO 8601
  QString who;
  QString table;
  qint64 rowId = 0;
  QString operation;  // INSERT, UPDATE, DELETE, BASELINE
  QString oldValues;  // JSON object text, empty for INSERT
  QString newValues;  // JSON object text, empty for DELETE
  QString prevHash;
  QString hash;
};

struct ChainReport {
  bool ok = false;
  QString message;      // "ok" or what is wrong, naming the first bad entry
  qint64 sealed = 0;    // entries in the chain
  qint64 unsealed = 0;  // entries written outside Turmell, not yet sealed
  QString headHash;     // hash of the last sealed entry (record it elsewhere to detect truncation)
};

// An event that no table trigger sees (a report exported): who did what to which row.
struct AuditEvent {
  QString who;
  QString table;
  qint64 rowId = 0;
  QString operation;      // e.g. EXPORT
  QJsonObject newValues;  // what the event produced
};

// Appends `event` to the log, at the current UTC time in the triggers' format, on `connection`
// inside a transaction of Database::write (or an audited Database::begin), whose commit seals it
// into the hash chain. False, and *error (if given) with the database's message, on failure.
bool appendAuditEvent(QSqlDatabase& connection, const AuditEvent& event, QString* error = nullptr);

// The parts of an audit entry's `who` written by Database::actor. A `who` in another form
// ("direct SQL", "schema migration", entries before schema 10) gives `context` alone.
struct ActorParts {
  QString context;  // "turmell-cli capture", the examiner's name
  QString account;  // empty: no account signed in
  QString role;
  QString osUser;
  QString host;
  QString version;  // Turmell's
};
ActorParts parseActor(const QString& who);

// The SHA-256 (hex) sealing `e` after `prevHash`.
QString chainHash(const AuditEntry& e, const QString& prevHash);

// Verifies the whole chain in order.
ChainReport verifyAuditChain(Database& db);

// Entries of one table row (or of a whole table with rowId = 0), oldest first.
std::vector<AuditEntry> auditEntries(Database& db, const QString& table = {}, qint64 rowId = 0);

}  // namespace turmell::storage
