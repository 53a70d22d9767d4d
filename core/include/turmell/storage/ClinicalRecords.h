#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "turmell/storage/Database.h"
#include "turmell/storage/Records.h"

// The repository of the clinical records over one Database connection. Every write runs in its
// own audited transaction (see Database::write). Reads return empty results on a database error
// and log it (category turmell.storage); writes return the error message.
class QSqlQuery;

namespace turmell::storage {

// The outcome of a write: the new or changed row's id, or a one-line message.
struct WriteResult {
  qint64 id = 0;
  QString error;
  bool ok() const { return error.isEmpty(); }
  explicit operator bool() const { return ok(); }
};

struct TrialSummary {
  Trial trial;
  qint64 storedSamples = 0;               // rows in samples
  std::optional<qint64> lastHostTime_ms;  // host time of the last stored sample
};

class ClinicalRecords {
 public:
  explicit ClinicalRecords(Database& db) : m_db(db) {}

  Database& database() { return m_db; }

  // Patients. `search` matches name or identifier, accent- and case-insensitively, anywhere.
  // updatePatient() writes every field but the archive date (archivePatient()). A patient is
  // removed only while they have no session; one with sessions is archived instead, keeping
  // every record (removePatient() refuses and says so). Both are audited.
  WriteResult addPatient(const Patient& p);
  WriteResult updatePatient(const Patient& p);
  WriteResult removePatient(qint64 id);
  WriteResult archivePatient(qint64 id, bool archived);
  std::optional<Patient> patient(qint64 id);
  std::optional<Patient> patientByIdentifier(const QString& identifier);
  std::vector<Patient> patients(const QString& search = {});

  // Examiners and devices; find-or-create by their unique name / serial.
  WriteResult addExaminer(const Examiner& e);
  WriteResult ensureExaminer(const QString& name);
  std::vector<Examiner> examiners();
  WriteResult addDevice(const Device& d);
  WriteResult ensureDevice(const QString& serial, const QString& profile = {});
  std::vector<Device> devices();

  WriteResult addCalibration(const Calibration& c);
  // A new calibration of the device `serial` (added, with `profile`, when the records do not
  // know it) by `examiner` (added when new), in one transaction: the device, the examiner and
  // the calibration with its readings are stored together or not at all. `c`'s deviceId and
  // examinerId are set from them.
  WriteResult addCalibrationOf(const QString& serial, const QString& profile,
                               const QString& examiner, Calibration c);
  std::optional<Calibration> calibration(qint64 id);
  std::vector<Calibration> calibrationsOfDevice(qint64 deviceId);
  // The calibration in use for a device: its newest (latest calibratedAt, then highest id).
  std::optional<Calibration> calibrationInUse(qint64 deviceId);

  // Sessions of a patient, newest first.
  WriteResult addSession(const Session& s);
  WriteResult updateSession(const Session& s);
  WriteResult removeSession(qint64 id);
  std::optional<Session> session(qint64 id);
  std::vector<Session> sessionsOfPatient(qint64 patientId);

  WriteResult addRegistration(const Registration& r);
  std::vector<Registration> registrationsOfSession(qint64 sessionId);

  // Trials of a session in start order. beginTrial() creates a "recording" trial with a capture
  // lease held by this process; CaptureWriter fills it and ends it.
  WriteResult beginTrial(qint64 sessionId, TrialKind kind, qint64 startedAt_ms);
  WriteResult updateTrial(const Trial& t);  // status (e.g. rejected) and notes
  // Leaves a trial out of the analysis (with a reason, required) or takes it back in (audited).
  WriteResult setTrialExclusion(qint64 trialId, bool excluded, const QString& reason);
  std::optional<Trial> trial(qint64 id);
  std::vector<Trial> trialsOfSession(qint64 sessionId);
  std::vector<TrialSummary> trialSummaries();  // every trial, with stored sample counts

  std::vector<RawSample> samples(qint64 trialId);
  std::vector<PoseRecord> poses(qint64 trialId);

  WriteResult addResult(const Result& r);
  std::optional<Result> result(qint64 id);
  std::vector<Result> resultsOfSession(qint64 sessionId);  // oldest first

  // Why the last read (any function above that returns std::optional or std::vector) failed;
  // empty when it succeeded, so "no such record" (nullopt, empty error) and "could not read"
  // (nullopt, the database's message) are told apart.
  QString lastReadError() const { return m_lastReadError; }

 private:
  // Executes a read query, recording its error in m_lastReadError when it fails.
  bool readQuery(QSqlQuery& q);
  bool readQuery(QSqlQuery& q, const QString& statement);

  Database& m_db;
  QString m_lastReadError;
};

}  // namespace turmell::storage
