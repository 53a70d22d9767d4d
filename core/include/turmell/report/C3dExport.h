#pragma once

#include <QString>
#include <optional>

#include "turmell/io/C3dWriter.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

// A stored session as a C3D file (docs/interoperability.md): one frame per pose that the
// session's analysis uses (session::sessionPoses: accepted trials in start order, poses with
// status ok in sample order, less the samples the IMU check leaves out), points A, B, C and PM in
// mm in the device base frame, both IMUs as twelve analog channels, an event at each trial's first
// and last frame, the patient's identifier (never the name) as the subject.
namespace turmell::report {

// The C3D content of session `sessionId`, or of its trial `trialId` alone. No value, and
// *error (if given) with a one-line reason, for an unknown session, a trial that is not in it
// or not accepted, or a session without an accepted trial with poses.
std::optional<io::C3dContent> sessionC3d(storage::ClinicalRecords& records, qint64 sessionId,
                                         std::optional<qint64> trialId, QString* error = nullptr);

struct C3dExportOutcome {
  bool ok = false;
  QString message;  // one line naming the problem; empty on success
  int frames = 0;
  qint64 bytes = 0;
  QString sha256;  // of the file written, hex
};

// Writes sessionC3d() to `path` and records the export in the audit log (event "c3d exported":
// table "sessions", the session's row, operation "EXPORT", with file, bytes, sha256, trials,
// frames, pseudonymised), in one transaction: no file without its audit entry and no entry
// without the file. `pseudonymise`: the subject is the patient's stable pseudonym
// (storage::patientPseudonym, as the pseudonymised FHIR bundle's) instead of the clinic's
// identifier; the file then names nobody (the C3D never carries the name). Refused without a
// pseudonym key.
C3dExportOutcome exportSessionC3d(storage::Database& db, qint64 sessionId,
                                  std::optional<qint64> trialId, const QString& path,
                                  bool pseudonymise = false);

}  // namespace turmell::report
