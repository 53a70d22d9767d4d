#include "turmell/storage/ClinicalRecords.h"

#include <QSqlQuery>

#include "RecordRows.h"
#include "SqlUtil.h"
#include "turmell/storage/SearchText.h"

// The patients: added, corrected, archived, deleted while they have no session, searched.
namespace turmell::storage {

namespace {

const char* kPatientColumns =
    "id, identifier, name, birth_date, sex, height_mm, weight_kg, notes, diagnosis, "
    "involved_side, archived_at";

Patient patientFrom(const QSqlQuery& q) {
  Patient p;
  p.id = q.value(0).toLongLong();
  p.identifier = q.value(1).toString();
  p.name = q.value(2).toString();
  if (!q.value(3).isNull()) p.birthDate = QDate::fromString(q.value(3).toString(), Qt::ISODate);
  p.sex = sexFromString(q.value(4).toString()).value_or(Sex::Unknown);
  p.height_mm = sql::optDouble(q.value(5));
  p.weight_kg = sql::optDouble(q.value(6));
  p.notes = q.value(7).toString();
  p.diagnosis = q.value(8).toString();
  if (!q.value(9).isNull()) p.involvedSide = sideFromString(q.value(9).toString());
  if (!q.value(10).isNull()) p.archivedAt = rows::fromIso(q.value(10));
  return p;
}

void bindPatient(QSqlQuery& q, const Patient& p) {
  q.addBindValue(p.identifier);
  q.addBindValue(p.name.trimmed());
  q.addBindValue(rows::isoDate(p.birthDate));
  q.addBindValue(toString(p.sex));
  q.addBindValue(sql::opt(p.height_mm));
  q.addBindValue(sql::opt(p.weight_kg));
  q.addBindValue(sql::textOrNull(p.notes));
  q.addBindValue(sql::textOrNull(p.diagnosis));
  q.addBindValue(p.involvedSide ? QVariant(toString(*p.involvedSide)) : QVariant());
}

}  // namespace

WriteResult ClinicalRecords::addPatient(const Patient& p) {
  WriteResult r;
  r.error = validate(p);
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO patients (identifier, name, birth_date, sex, height_mm, weight_kg, "
            "notes, diagnosis, involved_side) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id"));
        bindPatient(q, p);
        if (rows::insertReturningId(q, &r.id, error)) return true;
        *error = rows::explain(
            *error, QStringLiteral("a patient with identifier \"%1\"").arg(p.identifier));
        return false;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::updatePatient(const Patient& p) {
  WriteResult r{p.id, validate(p)};
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "UPDATE patients SET identifier = ?, name = ?, birth_date = ?, sex = ?, height_mm = "
            "?, weight_kg = ?, notes = ?, diagnosis = ?, involved_side = ? WHERE id = ?"));
        bindPatient(q, p);
        q.addBindValue(p.id);
        if (!sql::execPrepared(q, error)) {
          *error = rows::explain(
              *error, QStringLiteral("a patient with identifier \"%1\"").arg(p.identifier));
          return false;
        }
        return sql::oneRowAffected(q, QStringLiteral("patient %1").arg(p.id), error);
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::removePatient(qint64 id) {
  WriteResult r{id, {}};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        // Counted in the same transaction as the delete: a session added meanwhile by another
        // process cannot be deleted with the patient.
        QSqlQuery count(db);
        count.prepare(QStringLiteral("SELECT COUNT(*) FROM sessions WHERE patient_id = ?"));
        count.addBindValue(id);
        if (!sql::execPrepared(count, error) || !count.next()) return false;
        if (const qint64 n = count.value(0).toLongLong(); n > 0) {
          *error = QStringLiteral(
                       "patient %1 has %2 session(s) and is not deleted: archive the patient "
                       "instead (their records are kept)")
                       .arg(id)
                       .arg(n);
          return false;
        }
        QSqlQuery q(db);
        q.prepare(QStringLiteral("DELETE FROM patients WHERE id = ?"));
        q.addBindValue(id);
        return sql::execOneRow(q, QStringLiteral("patient %1").arg(id), error);
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::archivePatient(qint64 id, bool archived) {
  WriteResult r{id, {}};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("UPDATE patients SET archived_at = ? WHERE id = ?"));
        q.addBindValue(archived ? rows::isoDateTime(QDateTime::currentDateTimeUtc()) : QVariant());
        q.addBindValue(id);
        return sql::execOneRow(q, QStringLiteral("patient %1").arg(id), error);
      },
      &r.error);
  return r;
}

std::optional<Patient> ClinicalRecords::patient(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(
      QStringLiteral("SELECT %1 FROM patients WHERE id = ?").arg(QLatin1String(kPatientColumns)));
  q.addBindValue(id);
  if (!readQuery(q)) {
    return std::nullopt;
  }
  if (!q.next()) return std::nullopt;
  return patientFrom(q);
}

std::optional<Patient> ClinicalRecords::patientByIdentifier(const QString& identifier) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1 FROM patients WHERE identifier = ?")
                .arg(QLatin1String(kPatientColumns)));
  q.addBindValue(identifier);
  if (!readQuery(q)) {
    return std::nullopt;
  }
  if (!q.next()) return std::nullopt;
  return patientFrom(q);
}

std::vector<Patient> ClinicalRecords::patients(const QString& search) {
  m_lastReadError.clear();
  std::vector<Patient> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  q.prepare(QStringLiteral("SELECT %1 FROM patients ORDER BY name, id")
                .arg(QLatin1String(kPatientColumns)));
  if (!readQuery(q)) {
    qCWarning(lcStorage) << "patients:" << m_lastReadError;
    return out;
  }
  // Matched here, not by SQL LIKE: accent- and case-insensitively, '%' and '_' literally, the
  // same on SQLite and PostgreSQL (matchesSearch).
  while (q.next()) {
    Patient p = patientFrom(q);
    if (matchesSearch(p.name, search) || matchesSearch(p.identifier, search))
      out.push_back(std::move(p));
  }
  return out;
}

}  // namespace turmell::storage
