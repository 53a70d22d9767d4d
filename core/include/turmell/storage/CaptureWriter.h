#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "turmell/storage/DatabaseConfig.h"
#include "turmell/storage/Records.h"

// Stores a trial's samples and poses as they arrive, from any source. push() only queues (it
// never touches the database, so the GUI thread never waits on disk); a thread of its own opens
// its own connection and commits what is queued every `batchInterval_ms`. A SIGKILL therefore
// loses at most the last batch interval of data plus one commit, and never the file (WAL,
// synchronous=FULL). On a write error (disk full, I/O error) the writer stops storing, keeps
// what was committed and reports once through failed() and the error callback.
namespace turmell::storage {

struct CaptureWriterOptions {
  int batchInterval_ms = 50;  // longest a sample waits in the queue
  int heartbeatInterval_ms = 1000;
  // SQLite only, for tests: limit the file to this many pages (simulates a full disk).
  int sqliteMaxPageCount = 0;
};

struct CaptureSummary {
  qint64 samplesStored = 0;
  qint64 posesStored = 0;
  qint64 samplesLost = 0;  // queued but not stored (after a write error)
  TrialStatus finalStatus = TrialStatus::Recording;
  QString error;  // the first write error, empty if none
};

class CaptureWriter : public QObject {
  Q_OBJECT

 public:
  using ErrorCallback = std::function<void(const QString& message)>;

  // Starts storing into trial `trialId` (created with ClinicalRecords::beginTrial). The writer
  // thread opens `config` itself; if that fails, failed() is reported from the thread.
  CaptureWriter(const DatabaseConfig& config, qint64 trialId, CaptureWriterOptions options = {},
                QObject* parent = nullptr);
  ~CaptureWriter() override;  // finish(Interrupted) if still running

  // Called from the writer thread, before failed() is emitted; may be set before the first push.
  void setErrorCallback(ErrorCallback callback);

  // Thread-safe; cheap; never blocks on the database.
  void push(const RawSample& sample);
  void push(const PoseRecord& pose);

  // Stops after storing everything queued, ends the trial with `status` (Complete or Rejected;
  // Interrupted after a write error) and waits for the thread. Idempotent.
  CaptureSummary finish(TrialStatus status = TrialStatus::Complete);

  bool hasFailed() const { return m_failed.load(); }
  qint64 samplesStored() const { return m_samplesStored.load(); }
  qint64 trialId() const { return m_trialId; }

 signals:
  // Emitted from the writer thread (queued to receivers in other threads).
  void failed(const QString& message);
  void committed(qint64 samplesStored);

 private:
  void run();
  void reportFailure(const QString& message);

  DatabaseConfig m_config;
  qint64 m_trialId;
  CaptureWriterOptions m_options;

  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::deque<RawSample> m_samples;
  std::deque<PoseRecord> m_poses;
  bool m_stop = false;
  TrialStatus m_finalStatus = TrialStatus::Complete;
  ErrorCallback m_errorCallback;

  std::atomic<bool> m_failed{false};
  std::atomic<qint64> m_samplesStored{0};
  std::atomic<qint64> m_posesStored{0};
  std::atomic<qint64> m_samplesLost{0};
  QString m_error;
  TrialStatus m_endedWith = TrialStatus::Recording;
  std::thread m_thread;
  bool m_finished = false;
};

}  // namespace turmell::storage
