#include "turmell/storage/ClinicalRecords.h"

#include <QSqlQuery>

#include "SqlUtil.h"

// The read plumbing shared by every entity. The entities themselves are in Records<Entity>.cpp:
// patients, devices (examiners, devices, calibrations), sessions (with their registrations),
// trials (with their samples and poses) and results.
namespace turmell::storage {

bool ClinicalRecords::readQuery(QSqlQuery& q) {
  if (q.exec()) return true;
  m_lastReadError = sql::errorText(q);
  return false;
}

bool ClinicalRecords::readQuery(QSqlQuery& q, const QString& statement) {
  if (q.exec(statement)) return true;
  m_lastReadError = sql::errorText(q);
  return false;
}

}  // namespace turmell::storage
