#include "turmell/storage/CaptureWriter.h"

#include <QDateTime>
#include <QSqlQuery>

#include "Schema.h"
#include "SqlUtil.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/Database.h"

namespace turmell::storage {
namespace {

// The insert of one sample, its values bound in bindSample's order.
QString sampleInsertSql() {
  const QStringList columns =
      QStringList{QStringLiteral("trial_id"), QStringLiteral("device_seq"),
                  QStringLiteral("device_time_us"), QStringLiteral("host_time_ms")} +
      schema::sampleCountColumns() + schema::sampleImuColumns() +
      QStringList{QStringLiteral("raw_frame")};
  QStringList marks;
  for (qsizetype i = 0; i < columns.size(); ++i) marks << QStringLiteral("?");
  return QStringLiteral("INSERT INTO samples (%1) VALUES (%2)")
      .arg(columns.join(QStringLiteral(", ")), marks.join(QStringLiteral(", ")));
}

void bindSample(QSqlQuery& q, qint64 trialId, const RawSample& s) {
  q.addBindValue(trialId);
  q.addBindValue(s.deviceSequence);
  q.addBindValue(s.deviceTime_us);
  q.addBindValue(s.hostTime_ms);
  for (qint32 c : s.counts) q.addBindValue(c);
  for (const Eigen::Vector3d* v :
       {&s.imu1Accel_mps2, &s.imu1Gyro_dps, &s.imu2Accel_mps2, &s.imu2Gyro_dps})
    for (int i = 0; i < 3; ++i) q.addBindValue((*v)[i]);
  q.addBindValue(s.rawFrame.isNull() ? QVariant(QByteArray("")) : QVariant(s.rawFrame));
}

void bindPose(QSqlQuery& q, qint64 trialId, const PoseRecord& p) {
  q.addBindValue(trialId);
  q.addBindValue(p.deviceSequence ? QVariant(*p.deviceSequence) : QVariant());
  q.addBindValue(p.hostTime_ms);
  for (const Eigen::Vector3d* v : {&p.A_mm, &p.B_mm, &p.C_mm})
    for (int i = 0; i < 3; ++i) q.addBindValue((*v)[i]);
  q.addBindValue(p.frame);
  q.addBindValue(toString(p.status));
  q.addBindValue(p.rms_mm ? QVariant(*p.rms_mm) : QVariant());
}

}  // namespace

CaptureWriter::CaptureWriter(const DatabaseConfig& config, qint64 trialId,
                             CaptureWriterOptions options, QObject* parent)
    : QObject(parent), m_config(config), m_trialId(trialId), m_options(options) {
  Q_ASSERT(m_options.batchInterval_ms > 0);
  m_thread = std::thread([this] { run(); });
}

CaptureWriter::~CaptureWriter() {
  if (!m_finished) finish(TrialStatus::Interrupted);
}

void CaptureWriter::setErrorCallback(ErrorCallback callback) {
  std::lock_guard lock(m_mutex);
  m_errorCallback = std::move(callback);
}

void CaptureWriter::push(const RawSample& sample) {
  {
    std::lock_guard lock(m_mutex);
    if (m_stop) return;
    m_samples.push_back(sample);
  }
}

void CaptureWriter::push(const PoseRecord& pose) {
  std::lock_guard lock(m_mutex);
  if (m_stop) return;
  m_poses.push_back(pose);
}

CaptureSummary CaptureWriter::finish(TrialStatus status) {
  if (!m_finished) {
    {
      std::lock_guard lock(m_mutex);
      m_stop = true;
      m_finalStatus = status;
    }
    m_wake.notify_all();
    if (m_thread.joinable()) m_thread.join();
    m_finished = true;
  }
  CaptureSummary s;
  s.samplesStored = m_samplesStored.load();
  s.posesStored = m_posesStored.load();
  s.samplesLost = m_samplesLost.load();
  s.finalStatus = m_endedWith;
  s.error = m_error;
  return s;
}

void CaptureWriter::reportFailure(const QString& message) {
  if (m_failed.exchange(true)) return;
  m_error = message;
  qCCritical(lcStorage).noquote() << "capture of trial" << m_trialId << "stopped:" << message;
  ErrorCallback callback;
  {
    std::lock_guard lock(m_mutex);
    callback = m_errorCallback;
  }
  if (callback) callback(message);
  emit failed(message);
}

void CaptureWriter::run() {
  OpenOptions options;
  options.migrate = false;
  options.recoverInterrupted = false;
  options.checkIntegrity = false;
  options.backupBeforeMigration = false;
  OpenReport report;
  std::unique_ptr<Database> db = Database::open(m_config, options, &report);
  if (!db) reportFailure(QStringLiteral("cannot store the trial: %1").arg(report.message));

  std::unique_ptr<QSqlQuery> insertSample;
  std::unique_ptr<QSqlQuery> insertPose;
  std::unique_ptr<QSqlQuery> heartbeat;
  if (db) {
    if (m_config.backend == Backend::Sqlite && m_options.sqliteMaxPageCount > 0)
      sql::exec(db->connection(),
                QStringLiteral("PRAGMA max_page_count = %1").arg(m_options.sqliteMaxPageCount),
                nullptr);
    insertSample = std::make_unique<QSqlQuery>(db->connection());
    insertPose = std::make_unique<QSqlQuery>(db->connection());
    heartbeat = std::make_unique<QSqlQuery>(db->connection());
    bool ok = insertSample->prepare(sampleInsertSql());
    ok = ok && insertPose->prepare(QStringLiteral(
                   "INSERT INTO poses (trial_id, device_seq, host_time_ms, a_x_mm, a_y_mm, "
                   "a_z_mm, b_x_mm, b_y_mm, b_z_mm, c_x_mm, c_y_mm, c_z_mm, frame, status, "
                   "rms_mm) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    ok = ok && heartbeat->prepare(
                   QStringLiteral("UPDATE capture_leases SET heartbeat_ms = ? WHERE trial_id = ?"));
    if (!ok)
      reportFailure(
          QStringLiteral("cannot prepare the capture: %1").arg(sql::errorText(*insertSample)));
  }

  qint64 lastHeartbeat = 0;
  std::deque<RawSample> samples;
  std::deque<PoseRecord> poses;
  bool stopping = false;
  while (!stopping) {
    {
      std::unique_lock lock(m_mutex);
      m_wake.wait_for(lock, std::chrono::milliseconds(m_options.batchInterval_ms),
                      [this] { return m_stop; });
      samples.swap(m_samples);
      poses.swap(m_poses);
      stopping = m_stop;
    }
    if (samples.empty() && poses.empty()) continue;
    if (m_failed.load()) {
      m_samplesLost += static_cast<qint64>(samples.size());
      samples.clear();
      poses.clear();
      continue;
    }
    QString error;
    bool ok = db->begin(false, &error);
    for (const RawSample& s : samples) {
      if (!ok) break;
      bindSample(*insertSample, m_trialId, s);
      ok = sql::execPrepared(*insertSample, &error);
    }
    for (const PoseRecord& p : poses) {
      if (!ok) break;
      bindPose(*insertPose, m_trialId, p);
      ok = sql::execPrepared(*insertPose, &error);
    }
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    if (ok && now - lastHeartbeat >= m_options.heartbeatInterval_ms) {
      heartbeat->addBindValue(now);
      heartbeat->addBindValue(m_trialId);
      ok = sql::execPrepared(*heartbeat, &error);
      lastHeartbeat = now;
    }
    if (ok) ok = db->commit(&error);
    if (!ok) {
      db->rollback();
      m_samplesLost += static_cast<qint64>(samples.size());
      reportFailure(QStringLiteral("samples can no longer be stored: %1").arg(error));
    } else {
      m_samplesStored += static_cast<qint64>(samples.size());
      m_posesStored += static_cast<qint64>(poses.size());
      emit committed(m_samplesStored.load());
    }
    samples.clear();
    poses.clear();
  }

  if (!db) return;
  insertSample.reset();
  insertPose.reset();
  heartbeat.reset();
  const TrialStatus status = m_failed.load() ? TrialStatus::Interrupted : m_finalStatus;
  QString error;
  const bool ended = db->write(
      [&](QSqlDatabase& c, QString* err) {
        // The samples are sealed with the trial's end: the digest goes into the trial's row, so
        // the audit entry of this update carries it (storage/ContentCheck.h).
        const QString digest = trialSamplesDigest(c, m_trialId, err);
        if (digest.isEmpty()) return false;
        QSqlQuery u(c);
        u.prepare(QStringLiteral(
            "UPDATE trials SET status = ?, ended_at_ms = COALESCE((SELECT MAX(host_time_ms) FROM "
            "samples WHERE trial_id = ?), ?), sample_count = (SELECT COUNT(*) FROM samples WHERE "
            "trial_id = ?), samples_sha256 = ? WHERE id = ?"));
        u.addBindValue(toString(status));
        u.addBindValue(m_trialId);
        u.addBindValue(QDateTime::currentMSecsSinceEpoch());
        u.addBindValue(m_trialId);
        u.addBindValue(digest);
        u.addBindValue(m_trialId);
        if (!sql::execPrepared(u, err)) return false;
        QSqlQuery d(c);
        d.prepare(QStringLiteral("DELETE FROM capture_leases WHERE trial_id = ?"));
        d.addBindValue(m_trialId);
        return sql::execPrepared(d, err);
      },
      &error);
  if (ended) {
    m_endedWith = status;
  } else {
    // The trial stays "recording"; the next open marks it interrupted.
    if (m_error.isEmpty()) m_error = QStringLiteral("cannot end the trial: %1").arg(error);
    qCWarning(lcStorage) << "cannot end trial" << m_trialId << ":" << error;
  }
}

}  // namespace turmell::storage
