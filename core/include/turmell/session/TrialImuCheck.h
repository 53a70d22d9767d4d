#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "turmell/device/ImuCrossCheck.h"
#include "turmell/storage/ClinicalRecords.h"

// The IMU cross-check (device/ImuCrossCheck.h) of a stored trial, recomputed from what the
// capture stored, so that no schema change is needed and an older trial is checked the same
// way: per sample the IMUs (m/s² → g, °/s), the device clock, the stored pose (A, B, C → the
// rigid pose that fits them) and the filtered lengths it was solved from (the device EWMA's
// counts from the stored frame bytes when kept; otherwise the firmware's EWMA re-run over the
// stored raw counts from the trial's first sample), through the session's calibration applied
// to the device's stored profile (the prototype's when it has none), with that calibration's
// IMU rest-check gyro biases (a trial the trigger started has no leading rest of its own).
namespace turmell::session {

// A fault as the records show it: the wire by its profile id, the flagged run in seconds from
// the trial's first stored sample (device clock).
struct StoredFault {
  device::ImuFault fault;
  QString sensorId;  // empty for a base slip or an unnamed disagreement
  double first_s = 0.0;
  double last_s = 0.0;
};

struct StoredTrialCheck {
  bool available = false;
  QString reason;  // why not available: one line
  std::vector<device::ImuFault> faults;
  std::vector<StoredFault> storedFaults;  // the same faults, with sensor ids and times
  int samples = 0;
  int flaggedSamples = 0;
  device::DeviceProfile profile;  // the profile the check used (sensor ids for the faults)
  // device::excludedSamples of the check, mapped to the stored samples: the device sequences
  // (ascending) of the samples the axis fit leaves out. Empty when the check found no fault or
  // was not available. A pose record is left out when its deviceSequence is listed; a pose
  // without a device sequence cannot be matched to its sample and is kept.
  std::vector<qint64> excludedSequences;
  bool excludes(const storage::PoseRecord& pose) const;

  // A named wire fault repaired (device/WireRepair.h): the poses of the affected samples solved
  // again from the six other wires, by device sequence (ascending), base frame, mm. Empty when
  // nothing was re-solved. Those samples are not in excludedSequences.
  struct RepairedPose {
    qint64 deviceSequence = 0;
    Eigen::Vector3d A_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d B_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d C_mm = Eigen::Vector3d::Zero();
  };
  std::vector<RepairedPose> repairedPoses;
  int repairedWithout = -1;   // the wire left out (profile order), −1 for none
  QString repairedWithoutId;  // its sensor id
  // Samples of the named fault that stay out because the six wires do not fix their pose well
  // (device::WireRepair::illConditioned).
  int repairRefused = 0;
  // The re-solved pose of a stored pose, or null (no device sequence, or not re-solved).
  const RepairedPose* repairOf(const storage::PoseRecord& pose) const;

  // The IMUs' rotation fused into the pose (device/AnalysisUse.h, SampleCheck::T_fused): the
  // poses of the samples the check passed, as the seven wires and the IMUs' rotation give them
  // together, by device sequence (ascending). Empty unless the options fuse
  // (CrossCheckOptions::fuseImuRotation) and the check was available. A slip's fused samples are in
  // reframedPoses instead.
  using FusedPose = RepairedPose;
  std::vector<FusedPose> fusedPoses;
  const FusedPose* fusionOf(const storage::PoseRecord& pose) const;

  // A base slip re-expressed (device/SlipReframe.h): the poses of the trial's samples turned
  // back into the base frame of the trial's start by the base gyro's rotation, by device
  // sequence (ascending), with the slip's progress f of each: the vertices are known up to f·s,
  // s the slip's translation, which the axis fit estimates (one 3-vector per trial). Empty when
  // the trial has no slip or it could not be re-expressed (reframeRefused says why; its samples
  // are then left out as before). Those samples are not in excludedSequences.
  struct ReframedPose {
    qint64 deviceSequence = 0;
    Eigen::Vector3d A_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d B_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d C_mm = Eigen::Vector3d::Zero();
    double progress = 0.0;
    bool fused = false;  // turned back from the fused pose
  };
  std::vector<ReframedPose> reframedPoses;
  double slipRotation_deg = 0.0;  // the base's largest rotation (re-expressed slips)
  QString reframeRefused;
  const ReframedPose* reframeOf(const storage::PoseRecord& pose) const;
};

StoredTrialCheck checkStoredTrial(storage::ClinicalRecords& records, qint64 trialId,
                                  const device::CrossCheckOptions& options = {});

// The same from samples and poses already read (records.samples(trialId), records.poses(
// trialId)), so that a reader of both does not read them twice.
StoredTrialCheck checkStoredTrial(storage::ClinicalRecords& records, qint64 trialId,
                                  const std::vector<storage::RawSample>& samples,
                                  const std::vector<storage::PoseRecord>& poses,
                                  const device::CrossCheckOptions& options = {});

// One line for a person: "clean", "not checked (<reason>)" or the faults, e.g.
// "wire_slack on wire L3 (2.1–4.0 s)".
QString describeFaults(const std::vector<StoredFault>& faults);

}  // namespace turmell::session
