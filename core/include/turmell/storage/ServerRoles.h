#pragma once

#include <QString>
#include <QStringList>

#include "turmell/storage/Database.h"

// A clinic server's roles (docs/security.md, "The clinic server"): the application connects as a
// role that owns nothing and holds only the privileges the application needs, so that neither a
// bug nor someone holding that role's password can change the schema, switch off the audit
// triggers or rewrite the audit log. The tables' owner (an administrator's role) runs the
// migrations and gives the grants.
namespace turmell::storage {

struct ServerGrantReport {
  bool ok = false;
  QString message;        // one line when !ok
  QStringList readWrite;  // tables the role may read, add to, change and delete from
  QStringList readOnly;   // tables it may only read
  QString auditLog;       // the audit log: read, append, seal (its three seal columns)
  int sequences = 0;      // identity sequences it may draw from
};

// Grants `role` exactly what the application needs in `db`'s schema, after revoking whatever it
// held there: SELECT, INSERT, UPDATE, DELETE on the clinical and working tables; SELECT on the
// schema version, the units and the secrets; SELECT and INSERT on the audit log and UPDATE of
// only its seal columns (chain_seq, prev_hash, hash), which the log's guard lets change once,
// from unsealed to sealed. No DDL: the role owns no table and may not create in the schema.
// `db` must be open on PostgreSQL as the tables' owner (its open migrated the schema). Refused,
// with the reason, for SQLite, a role that does not exist, the owner itself or a superuser.
ServerGrantReport grantApplicationRole(Database& db, const QString& role);

}  // namespace turmell::storage
