#include "turmell/storage/ClinicalRecords.h"

#include <QSqlQuery>
#include <QSysInfo>

#include "CaptureLease.h"
#include "RecordRows.h"
#include "Schema.h"
#include "SqlUtil.h"
#include "turmell/io/Text.h"

// The trials of a session, their exclusion, and the samples and poses they hold.
namespace turmell::storage {

namespace {

const char* kTrialColumns =
    "id, session_id, kind, started_at_ms, ended_at_ms, status, sample_count, notes, excluded, "
    "exclusion_reason";

Trial trialFrom(const QSqlQuery& q) {
  Trial t;
  t.id = q.value(0).toLongLong();
  t.sessionId = q.value(1).toLongLong();
  t.kind = trialKindFromString(q.value(2).toString()).value_or(TrialKind::Neutral);
  t.startedAt_ms = q.value(3).toLongLong();
  t.endedAt_ms = sql::optInt(q.value(4));
  t.status = trialStatusFromString(q.value(5).toString()).value_or(TrialStatus::Recording);
  t.sampleCount = q.value(6).toLongLong();
  t.notes = q.value(7).toString();
  t.excluded = q.value(8).toInt() != 0;
  t.exclusionReason = q.value(9).toString();
  return t;
}

}  // namespace

WriteResult ClinicalRecords::beginTrial(qint64 sessionId, TrialKind kind, qint64 startedAt_ms) {
  WriteResult r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO trials (session_id, kind, started_at_ms, status) VALUES (?, ?, ?, "
            "'recording') RETURNING id"));
        q.addBindValue(sessionId);
        q.addBindValue(toString(kind));
        q.addBindValue(startedAt_ms);
        if (!rows::insertReturningId(q, &r.id, error)) {
          *error = rows::explain(*error, QStringLiteral("the trial"));
          return false;
        }
        QSqlQuery lease(db);
        lease.prepare(QStringLiteral(
            "INSERT INTO capture_leases (trial_id, host, pid, heartbeat_ms) VALUES (?, ?, ?, ?)"));
        lease.addBindValue(r.id);
        lease.addBindValue(QSysInfo::machineHostName());
        lease.addBindValue(currentProcessId());
        lease.addBindValue(QDateTime::currentMSecsSinceEpoch());
        return sql::execPrepared(lease, error);
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::updateTrial(const Trial& t) {
  WriteResult r{t.id, validate(t)};
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("UPDATE trials SET status = ?, notes = ? WHERE id = ?"));
        q.addBindValue(toString(t.status));
        q.addBindValue(sql::textOrNull(t.notes));
        q.addBindValue(t.id);
        return sql::execOneRow(q, QStringLiteral("trial %1").arg(t.id), error);
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::setTrialExclusion(qint64 trialId, bool excluded,
                                               const QString& reason) {
  WriteResult r{trialId, {}};
  const QString why = reason.trimmed();
  if (excluded && why.isEmpty()) {
    r.error = QStringLiteral("a trial is excluded only with a reason");
    return r;
  }
  if (auto problem = io::checkSingleLine(why)) {
    r.error = QStringLiteral("the reason ") + *problem;
    return r;
  }
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(
            QStringLiteral("UPDATE trials SET excluded = ?, exclusion_reason = ? WHERE id = ?"));
        q.addBindValue(excluded ? 1 : 0);
        q.addBindValue(excluded ? QVariant(why) : QVariant());
        q.addBindValue(trialId);
        return sql::execOneRow(q, QStringLiteral("trial %1").arg(trialId), error);
      },
      &r.error);
  return r;
}

std::optional<Trial> ClinicalRecords::trial(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1 FROM trials WHERE id = ?").arg(QLatin1String(kTrialColumns)));
  q.addBindValue(id);
  if (!readQuery(q) || !q.next()) return std::nullopt;
  return trialFrom(q);
}

std::vector<Trial> ClinicalRecords::trialsOfSession(qint64 sessionId) {
  m_lastReadError.clear();
  std::vector<Trial> out;
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1 FROM trials WHERE session_id = ? ORDER BY started_at_ms, id")
                .arg(QLatin1String(kTrialColumns)));
  q.addBindValue(sessionId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) out.push_back(trialFrom(q));
  return out;
}

std::vector<TrialSummary> ClinicalRecords::trialSummaries() {
  m_lastReadError.clear();
  std::vector<TrialSummary> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  if (!readQuery(
          q,
          QStringLiteral(
              "SELECT t.id, t.session_id, t.kind, t.started_at_ms, t.ended_at_ms, t.status, "
              "t.sample_count, t.notes, (SELECT COUNT(*) FROM samples s WHERE s.trial_id = t.id), "
              "(SELECT MAX(s.host_time_ms) FROM samples s WHERE s.trial_id = t.id) FROM trials t "
              "ORDER BY t.id"))) {
    return out;
  }
  while (q.next()) {
    TrialSummary s;
    s.trial = trialFrom(q);
    s.storedSamples = q.value(8).toLongLong();
    s.lastHostTime_ms = sql::optInt(q.value(9));
    out.push_back(s);
  }
  return out;
}

std::vector<RawSample> ClinicalRecords::samples(qint64 trialId) {
  m_lastReadError.clear();
  std::vector<RawSample> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  q.prepare(QStringLiteral("SELECT device_seq, device_time_us, host_time_ms, %1, %2, raw_frame "
                           "FROM samples WHERE trial_id = ? ORDER BY device_seq, id")
                .arg(schema::sampleCountColumns().join(QStringLiteral(", ")),
                     schema::sampleImuColumns().join(QStringLiteral(", "))));
  q.addBindValue(trialId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) {
    RawSample s;
    s.deviceSequence = q.value(0).toLongLong();
    s.deviceTime_us = q.value(1).toLongLong();
    s.hostTime_ms = q.value(2).toLongLong();
    for (int i = 0; i < 7; ++i) s.counts[static_cast<std::size_t>(i)] = q.value(3 + i).toInt();
    s.imu1Accel_mps2 = rows::vectorAt(q, 10);
    s.imu1Gyro_dps = rows::vectorAt(q, 13);
    s.imu2Accel_mps2 = rows::vectorAt(q, 16);
    s.imu2Gyro_dps = rows::vectorAt(q, 19);
    s.rawFrame = q.value(22).toByteArray();
    out.push_back(s);
  }
  return out;
}

std::vector<PoseRecord> ClinicalRecords::poses(qint64 trialId) {
  m_lastReadError.clear();
  std::vector<PoseRecord> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  q.prepare(QStringLiteral(
      "SELECT device_seq, host_time_ms, a_x_mm, a_y_mm, a_z_mm, b_x_mm, b_y_mm, b_z_mm, c_x_mm, "
      "c_y_mm, c_z_mm, frame, status, rms_mm FROM poses WHERE trial_id = ? ORDER BY id"));
  q.addBindValue(trialId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) {
    PoseRecord p;
    p.deviceSequence = sql::optInt(q.value(0));
    p.hostTime_ms = q.value(1).toLongLong();
    p.A_mm = rows::vectorAt(q, 2);
    p.B_mm = rows::vectorAt(q, 5);
    p.C_mm = rows::vectorAt(q, 8);
    p.frame = q.value(11).toString();
    p.status = poseStatusFromString(q.value(12).toString()).value_or(PoseStatus::NoSolution);
    p.rms_mm = sql::optDouble(q.value(13));
    out.push_back(p);
  }
  return out;
}

}  // namespace turmell::storage
