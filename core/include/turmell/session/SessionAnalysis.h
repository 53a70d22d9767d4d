#pragma once

#include <QJsonObject>
#include <QString>
#include <optional>
#include <vector>

#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/PoseGates.h"
#include "turmell/analysis/Poses.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Records.h"

// The analysis of a stored session: which stored poses go into the axis fit, and how its result
// is stored so that it can be reproduced. Base frame of the device, mm and degrees.
//
// The poses of a session are those of its accepted trials (status complete; recording,
// interrupted and rejected trials are left out) with pose status ok, in trial start order and
// sample order within a trial. `turmell-cli export --poses` writes exactly these, to full
// precision, so `turmell-cli fit` of the export reproduces the stored result digit for digit.
namespace turmell::session {

// What the analysis of a session reads from the records.
struct SessionInput {
  qint64 sessionId = 0;
  std::vector<analysis::LabelledPose> poses;
  std::vector<qint64> trialIds;          // the accepted trials, in start order
  std::optional<qint64> registrationId;  // the session's latest registration, if any
  std::optional<qint64> calibrationId;   // the calibration the session used, if recorded
  QString error;  // empty when the session could be read (it may still have too few poses)
  bool ok() const { return error.isEmpty(); }
};

// Whether a stored trial is accepted (complete and not excluded) and whether a stored pose of it
// is used (status ok): the selection above, shared by every reader of a session's poses.
bool isAcceptedTrial(const storage::Trial& trial);
bool isUsedPose(const storage::PoseRecord& pose);

// Reads the session's poses and the ids the result refers to. Reads on `records`' connection,
// so call it on the thread that owns it.
SessionInput readSessionInput(storage::ClinicalRecords& records, qint64 sessionId);

// The poses of the accepted trials (see above). On an unknown session or a read error: empty,
// and *error (if given) says why; a session without accepted trials gives an empty list and no
// error.
std::vector<analysis::LabelledPose> sessionPoses(storage::ClinicalRecords& records,
                                                 qint64 sessionId, QString* error = nullptr);

// The fit options as stored in a result's parameters: every option that changes the numbers
// (method, circle method, robust loss and scale, starts, seed, multi-start subsample, maximum
// iterations, covariance, circle bootstrap, noise, the sign references, the identifiability
// and residual limits, the PoE bootstrap's trigger and replicates, the registration start or
// null).
QJsonObject fitOptionsToJson(const analysis::FitOptions& options);
// The options back from fitOptionsToJson's object (missing keys keep their defaults); no value
// and *error naming the key when a value has the wrong type or is out of range.
std::optional<analysis::FitOptions> fitOptionsFromJson(const QJsonObject& json,
                                                       QString* error = nullptr);

// The storable result of a successful fit of `input`: axes with Plücker coordinates,
// confidences, identifiability and range; ROM with confidences; σ; the solver summary; the
// samples per trial kind; the registration and calibration ids; the parameters JSON
// ({"fit": fitOptionsToJson(options), "trials": [ids], "poses": n}). computedAt: now (UTC);
// softwareVersion: this build's.
storage::Result makeResult(const SessionInput& input, const analysis::FitResult& fit,
                           const analysis::FitOptions& options);

struct AnalysisOutcome {
  analysis::PoseGateReport gate;  // the plausibility gates on the session's poses
  analysis::FitResult fit;
  qint64 resultId = 0;  // the stored result; 0 when not stored
  QString error;        // one line: why the session could not be analysed or stored
  bool ok() const { return error.isEmpty(); }
};

// The plausibility gates (analysis::gatePoses) for the session's poses: its device's platform
// when the device record carries a profile (the simulated device: the prototype's).
analysis::PoseGateOptions sessionGateOptions(storage::ClinicalRecords& records, qint64 sessionId);

// Fits the session's poses that pass the plausibility gates (analysis::gatePoses; a session
// whose poses are refused gives an error naming the gate) with `options` and, when `store` and the
// fit succeeded, stores the result. A session that cannot be read, has too few poses of a trial
// kind (e.g. no flexion trial), or whose fit fails gives an error and stores nothing. Runs on the
// calling thread and uses `records`' connection for the reads and the write. The progress callback
// of `options` is not stored.
AnalysisOutcome analyseSession(storage::ClinicalRecords& records, qint64 sessionId,
                               const analysis::FitOptions& options, bool store = true);

}  // namespace turmell::session
