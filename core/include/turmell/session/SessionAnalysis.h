#pragma once

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/PoseGates.h"
#include "turmell/analysis/Poses.h"
#include "turmell/session/TrialImuCheck.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Records.h"

// The analysis of a stored session: which stored poses go into the axis fit, and how its result
// is stored so that it can be reproduced. Base frame of the device, mm and degrees.
//
// The poses of a session are those of its accepted trials (status complete; recording,
// interrupted and rejected trials are left out) with pose status ok, in trial start order and
// sample order within a trial, as the IMU cross-check of their trial (session/TrialImuCheck.h)
// says to use them:
// - a clean trial, or one the check cannot check (no IMU data, too short, old data; SessionInput
//   says so), whole;
// - a named wire fault (slack, snag): its samples' poses solved again from the six other wires
//   where they fix the pose (device/WireRepair.h), the rest of what the check flagged left out;
// - a base slip: every pose turned back into the trial's starting base frame by the base gyro
//   (device/SlipReframe.h), with one offset group per trial for the slip's translation, which
//   the fit estimates; the samples the wire test flagged left out;
// - anything else the check flagged (device::excludedSamples), left out.
// `turmell-cli export --poses` writes exactly these, to full precision, so `turmell-cli fit` of
// the export reproduces the stored result digit for digit; the C3D export's frames are the same
// (without a slip's fitted translation).
namespace turmell::session {

// The IMU cross-check of one accepted trial as the analysis used it.
struct TrialImuSummary {
  qint64 trialId = 0;
  bool checked = false;
  QString reason;  // why not checked: one line
  std::vector<StoredFault> faults;
  int okPoses = 0;          // poses of the trial with status ok
  int excludedSamples = 0;  // of those, left out of the fit
  // Of those, used with their pose solved again without the named wire (repairedWithout, its
  // sensor id; empty when none was re-solved).
  int repairedSamples = 0;
  QString repairedWithout;
  // Samples of the named fault left out because the six other wires do not fix their pose well.
  int repairRefused = 0;
  // Of the ok poses, used re-expressed in the trial's starting base frame after a base slip
  // (StoredTrialCheck::reframedPoses), and the base's largest rotation; or why a slip could not
  // be re-expressed (its samples are then left out).
  int reframedSamples = 0;
  double slipRotation_deg = 0.0;
  QString reframeRefused;
  // The slip's translation the fit estimated for this trial (base frame, mm; makeResult sets it
  // from analysis::FitResult::offsets_mm); none before the fit or without a re-expressed slip.
  std::optional<Eigen::Vector3d> slipOffset_mm;
  // Per pose usedTrialPoses returned, in its order: the slip's progress f of a re-expressed pose
  // (analysis::LabelledPose::offsetScale), none for a pose in the base frame as stored. Empty
  // when nothing was re-expressed. Not stored with the result.
  std::vector<std::optional<double>> slipProgress;
  // Of the ok poses, used with the IMUs' rotation fused into them (StoredTrialCheck::fusedPoses,
  // and the fused ones among the re-expressed): none unless the analysis fuses
  // (ImuExclusion::ApplyAndFuse).
  int fusedSamples = 0;
};

// One line for a person about a trial's check: "IMU check clean", "not checked by the IMUs
// (<reason>): used whole", or its faults, "re-solved without wire X for n samples" when a named
// wire fault was repaired, and "n of m samples left out".
QString describeImuCheck(const TrialImuSummary& check);

// Whether the analysis applies the IMU cross-check (the default: re-solves the poses of a named
// wire fault without that wire and leaves out the rest of what the check flags), or uses every
// ok pose of the accepted trials as stored (for comparison only).
// ApplyAndFuse applies the check and fuses the IMUs' rotation into the pose of every sample it
// passed (device/AnalysisUse.h): measured, not the default (docs/device.md, "Fusing the IMU
// rotation into the pose").
enum class ImuExclusion : std::uint8_t { Apply, Ignore, ApplyAndFuse };

// What the analysis of a session reads from the records.
struct SessionInput {
  qint64 sessionId = 0;
  std::vector<analysis::LabelledPose> poses;
  std::vector<qint64> trialIds;            // the accepted trials, in start order
  std::vector<TrialImuSummary> imuChecks;  // one per accepted trial, in the same order
  std::optional<qint64> registrationId;    // the session's latest registration, if any
  std::optional<qint64> calibrationId;     // the calibration the session used, if recorded
  QString error;  // empty when the session could be read (it may still have too few poses)
  bool ok() const { return error.isEmpty(); }
};

// Whether a stored trial is accepted (complete and not excluded) and whether a stored pose of it
// is used (status ok): the selection above, shared by every reader of a session's poses.
bool isAcceptedTrial(const storage::Trial& trial);
bool isUsedPose(const storage::PoseRecord& pose);

// Reads the session's poses and the ids the result refers to. Reads on `records`' connection,
// so call it on the thread that owns it.
SessionInput readSessionInput(storage::ClinicalRecords& records, qint64 sessionId,
                              ImuExclusion imu = ImuExclusion::Apply);

// The pose records of one stored trial that its analysis uses: status ok and not left out by
// the trial's IMU cross-check (recomputed here, see above), in sample order, with A, B, C of
// the re-solved ones replaced; *summary (if given) says what the check found and how many ok
// poses it left out and re-solved.
std::vector<storage::PoseRecord> usedTrialPoses(storage::ClinicalRecords& records, qint64 trialId,
                                                TrialImuSummary* summary = nullptr,
                                                ImuExclusion imu = ImuExclusion::Apply);
// The same from the trial's samples and poses already read (records.samples(trialId),
// records.poses(trialId)), so that a reader of both does not read them twice.
std::vector<storage::PoseRecord> usedTrialPoses(storage::ClinicalRecords& records, qint64 trialId,
                                                const std::vector<storage::RawSample>& samples,
                                                std::vector<storage::PoseRecord> poses,
                                                TrialImuSummary* summary = nullptr,
                                                ImuExclusion imu = ImuExclusion::Apply);

// The vertices of the used poses where the fit saw them: usedTrialPoses' poses, with a
// re-expressed slip's fitted translation (`summary.slipOffset_mm` times each pose's progress)
// added, for comparing them with the fitted model (the report's model residual and angles).
// `summary` is the one usedTrialPoses filled, with the offset of the stored result.
std::vector<storage::PoseRecord> fittedTrialPoses(std::vector<storage::PoseRecord> used,
                                                  const TrialImuSummary& summary);

// The IMU check of a session's analysis for its stored result: {"trials": [{"trial",
// "checked", "reason" (when not checked), "faults": [{"kind", "sensor", "first_s", "last_s"}],
// "excluded_samples", "repaired_samples", "repaired_without" (sensor id or null),
// "repair_refused", "reframed_samples", "slip_rotation_deg", "slip_offset_mm" ([x, y, z], when
// fitted), "reframe_refused" (when a slip could not be re-expressed), "fused_samples"}],
// "excluded_samples": total, "repaired_samples": total, "reframed_samples": total,
// "fused_samples": total, "unchecked_trials": n}; and back (trials
// whose entry is missing or malformed are left out; an old result without the key gives none).
QJsonObject imuCheckToJson(const std::vector<TrialImuSummary>& checks);
std::vector<TrialImuSummary> imuCheckFromJson(const QJsonObject& imuCheck);
// The "imu_check" of a stored result's parameters JSON; empty when it has none.
std::vector<TrialImuSummary> imuCheckOfResult(const storage::Result& result);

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
// ({"fit": fitOptionsToJson(options), "trials": [ids], "poses": n,
// "imu_check": imuCheckToJson(input.imuChecks)}). computedAt: now (UTC);
// softwareVersion: this build's.
storage::Result makeResult(const SessionInput& input, const analysis::FitResult& fit,
                           const analysis::FitOptions& options);

struct AnalysisOutcome {
  analysis::PoseGateReport gate;  // the plausibility gates on the session's poses
  analysis::FitResult fit;
  std::vector<TrialImuSummary> imuChecks;  // the accepted trials' IMU checks (SessionInput's)
  qint64 resultId = 0;                     // the stored result; 0 when not stored
  QString error;  // one line: why the session could not be analysed or stored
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
                               const analysis::FitOptions& options, bool store = true,
                               ImuExclusion imu = ImuExclusion::Apply);

}  // namespace turmell::session
