#pragma once

#include <QString>

#include "turmell/storage/Database.h"

// Online backups of an SQLite database through SQLite's backup API: a consistent snapshot even
// while other connections write (never a file copy during a transaction). PostgreSQL databases
// are backed up with pg_dump (docs/storage.md).
namespace turmell::storage {

struct BackupReport {
  bool ok = false;
  QString message;  // empty when ok
};

// Copies the open database `db` into `destinationPath` (replaced if present).
BackupReport backupDatabase(Database& db, const QString& destinationPath);

// Copies the SQLite file `sourcePath` into `destinationPath` via the backup API.
BackupReport backupFile(const QString& sourcePath, const QString& destinationPath);

// Restores the backup `backupPath` over `targetPath` after checking that the backup is an intact
// Turmell database (application id, schema version not newer, integrity check). The target must
// not be open elsewhere. The previous target is kept as "<target>.before-restore".
BackupReport restoreDatabase(const QString& backupPath, const QString& targetPath);

}  // namespace turmell::storage
