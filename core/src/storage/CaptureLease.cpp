#include "CaptureLease.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QSqlQuery>
#include <QSysInfo>

#include "SqlUtil.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/Database.h"

#ifdef Q_OS_UNIX
#include <signal.h>

#include <cerrno>
#endif

namespace turmell::storage {

qint64 currentProcessId() { return QCoreApplication::applicationPid(); }

bool processAlive(qint64 pid) {
#ifdef Q_OS_UNIX
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) == 0) return true;
  return errno == EPERM;
#else
  Q_UNUSED(pid);
  return true;  // rely on the heartbeat elsewhere
#endif
}

std::vector<qint64> Database::recoverInterruptedTrials(qint64 staleMs, QString* error) {
  std::vector<qint64> dead;
  QSqlQuery q(m_db);
  if (!q.exec(QStringLiteral(
          "SELECT t.id, l.host, l.pid, l.heartbeat_ms FROM trials t LEFT JOIN capture_leases l "
          "ON l.trial_id = t.id WHERE t.status = 'recording' ORDER BY t.id"))) {
    if (error) *error = sql::errorText(q);
    return dead;
  }
  const QString host = QSysInfo::machineHostName();
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  while (q.next()) {
    const qint64 id = q.value(0).toLongLong();
    const bool hasLease = !q.value(1).isNull();
    const QString leaseHost = q.value(1).toString();
    const qint64 pid = q.value(2).toLongLong();
    const qint64 heartbeat = q.value(3).toLongLong();
    bool gone = !hasLease || now - heartbeat > staleMs;
    if (hasLease && leaseHost == host)
      gone = gone || (pid != currentProcessId() && !processAlive(pid));
    if (gone) dead.push_back(id);
  }
  q.finish();
  std::vector<qint64> recovered;
  for (qint64 id : dead) {
    const bool ok = write(
        [id](QSqlDatabase& db, QString* err) {
          // Sealed as it was left (storage/ContentCheck.h).
          const QString digest = trialSamplesDigest(db, id, err);
          if (digest.isEmpty()) return false;
          QSqlQuery u(db);
          u.prepare(QStringLiteral(
              "UPDATE trials SET status = 'interrupted', ended_at_ms = COALESCE((SELECT "
              "MAX(host_time_ms) FROM samples WHERE trial_id = ?), started_at_ms), sample_count = "
              "(SELECT COUNT(*) FROM samples WHERE trial_id = ?), samples_sha256 = ? WHERE id = ? "
              "AND status = 'recording'"));
          u.addBindValue(id);
          u.addBindValue(id);
          u.addBindValue(digest);
          u.addBindValue(id);
          if (!sql::execPrepared(u, err)) return false;
          QSqlQuery d(db);
          d.prepare(QStringLiteral("DELETE FROM capture_leases WHERE trial_id = ?"));
          d.addBindValue(id);
          return sql::execPrepared(d, err);
        },
        error);
    if (ok) {
      recovered.push_back(id);
      qCInfo(lcStorage) << "trial" << id << "was interrupted; marked so and kept";
    }
  }
  return recovered;
}

}  // namespace turmell::storage
