#pragma once

#include <QByteArray>
#include <QString>
#include <optional>

#include "turmell/storage/AuditLog.h"
#include "turmell/storage/Database.h"

// How every report export is written: the audit entry and the file in one transaction.
namespace turmell::report {

QString sha256(const QByteArray& bytes);  // hex

// Appends `event` and writes `bytes` to `path` through QSaveFile in one database transaction:
// the file is committed only when the entry could be written, and the entry is rolled back when
// the file cannot be written. Error message or nothing.
std::optional<QString> writeAudited(storage::Database& db, const storage::AuditEvent& event,
                                    const QString& path, const QByteArray& bytes);

}  // namespace turmell::report
