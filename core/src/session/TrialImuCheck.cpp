#include "turmell/session/TrialImuCheck.h"

#include <QCryptographicHash>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <mutex>
#include <span>
#include <type_traits>

#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/device/AnalysisUse.h"
#include "turmell/device/PoseEstimator.h"
#include "turmell/protocol/Decoder.h"
#include "turmell/session/DeviceCalibration.h"

namespace turmell::session {
namespace {

constexpr double kStandardGravity_mps2 = 9.80665;

// The device EWMA's counts of a stored frame, when its bytes were kept and decode as a sample.
std::optional<std::array<double, device::kSensorCount>> ewmaCountsOf(const QByteArray& frame) {
  if (frame.isEmpty()) return std::nullopt;
  const auto frames = protocol::decodeAll(
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(frame.constData()),
                                    static_cast<std::size_t>(frame.size())));
  for (const protocol::DecodedFrame& f : frames) {
    if (const protocol::SamplePayload* s = f.ok() ? f.sample() : nullptr) {
      std::array<double, device::kSensorCount> out{};
      for (std::size_t k = 0; k < out.size(); ++k) out[k] = protocol::ewmaCounts(s->ewma_q6[k]);
      return out;
    }
  }
  return std::nullopt;
}

}  // namespace

bool StoredTrialCheck::excludes(const storage::PoseRecord& pose) const {
  return pose.deviceSequence && std::binary_search(excludedSequences.begin(),
                                                   excludedSequences.end(), *pose.deviceSequence);
}

namespace {

// The entry of `sorted` (ascending by deviceSequence) for the pose's sample, or null.
template <typename Entry>
const Entry* bySequence(const std::vector<Entry>& sorted, const storage::PoseRecord& pose) {
  if (!pose.deviceSequence) return nullptr;
  const auto it =
      std::lower_bound(sorted.begin(), sorted.end(), *pose.deviceSequence,
                       [](const Entry& r, qint64 sequence) { return r.deviceSequence < sequence; });
  return it != sorted.end() && it->deviceSequence == *pose.deviceSequence ? &*it : nullptr;
}

}  // namespace

const StoredTrialCheck::RepairedPose* StoredTrialCheck::repairOf(
    const storage::PoseRecord& pose) const {
  return bySequence(repairedPoses, pose);
}

const StoredTrialCheck::FusedPose* StoredTrialCheck::fusionOf(
    const storage::PoseRecord& pose) const {
  return bySequence(fusedPoses, pose);
}

const StoredTrialCheck::ReframedPose* StoredTrialCheck::reframeOf(
    const storage::PoseRecord& pose) const {
  return bySequence(reframedPoses, pose);
}

StoredTrialCheck checkStoredTrial(storage::ClinicalRecords& records, qint64 trialId,
                                  const device::CrossCheckOptions& options) {
  return checkStoredTrial(records, trialId, records.samples(trialId), records.poses(trialId),
                          options);
}

QString describeFaults(const std::vector<StoredFault>& faults) {
  QStringList words;
  for (const StoredFault& f : faults) {
    QString w = QString::fromLatin1(device::faultKindWord(f.fault.kind));
    if (!f.sensorId.isEmpty()) w += QStringLiteral(" on wire %1").arg(f.sensorId);
    w += QStringLiteral(" (%1–%2 s)").arg(f.first_s, 0, 'f', 1).arg(f.last_s, 0, 'f', 1);
    words << w;
  }
  return words.isEmpty() ? QStringLiteral("clean") : words.join(QStringLiteral(", "));
}

namespace {

// What a stored trial's check depends on besides its samples and poses: the profile (the
// device's, calibrated) and the options (with the calibration's gyro biases). Empty reason:
// ready.
struct CheckSetup {
  device::DeviceProfile profile;
  device::CrossCheckOptions options;
  QString reason;
};

CheckSetup setupFor(storage::ClinicalRecords& records, qint64 trialId,
                    const device::CrossCheckOptions& givenOptions) {
  CheckSetup out;
  out.options = givenOptions;
  out.profile = device::defaultDeviceProfile();
  const auto trial = records.trial(trialId);
  if (!trial) {
    out.reason = QStringLiteral("trial %1 cannot be read").arg(trialId);
    return out;
  }
  const auto session = records.session(trial->sessionId);
  if (session && session->deviceId) {
    for (const storage::Device& d : records.devices()) {
      if (d.id != *session->deviceId || d.profile.isEmpty()) continue;
      auto parsed = device::parseDeviceProfile(d.profile.toUtf8());
      if (auto* p = std::get_if<device::DeviceProfile>(&parsed)) out.profile = *p;
    }
  }
  if (session && session->calibrationId) {
    CalibrationChoice choice;
    choice.calibration = records.calibration(*session->calibrationId);
    QString problem;
    if (choice.calibration) {
      const auto calibrated = profileForChoice(out.profile, choice, &problem);
      if (!calibrated) {
        out.reason = QStringLiteral("the session's calibration cannot be applied: %1").arg(problem);
        return out;
      }
      out.profile = *calibrated;
      // Its IMU rest check: the gyro biases. A trial the trigger started has no leading rest
      // to measure them from, and an uncorrected bias reads as a base that turns.
      for (std::size_t k = 0; k < choice.calibration->imus.size(); ++k) {
        if (choice.calibration->imus[k])
          out.options.imu.gyroBias_dps[k] = choice.calibration->imus[k]->gyroBias_dps;
      }
    }
  }
  return out;
}

template <typename T>
void addPlain(QCryptographicHash& h, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  h.addData(QByteArrayView(reinterpret_cast<const char*>(&value), sizeof value));
}

void addVector(QCryptographicHash& h, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) addPlain(h, v[i]);
}

// Every input of the check but the options, hashed: the samples and poses as read, and the
// calibrated profile. The options are compared as they are.
QByteArray checkKey(const device::DeviceProfile& profile,
                    const std::vector<storage::RawSample>& raw,
                    const std::vector<storage::PoseRecord>& poses) {
  QCryptographicHash h(QCryptographicHash::Sha256);
  h.addData(device::toJson(profile));
  addPlain(h, raw.size());
  for (const storage::RawSample& r : raw) {
    addPlain(h, r.deviceSequence);
    addPlain(h, r.deviceTime_us);
    addPlain(h, r.counts);
    addVector(h, r.imu1Accel_mps2);
    addVector(h, r.imu1Gyro_dps);
    addVector(h, r.imu2Accel_mps2);
    addVector(h, r.imu2Gyro_dps);
    addPlain(h, r.rawFrame.size());
    h.addData(r.rawFrame);
  }
  addPlain(h, poses.size());
  for (const storage::PoseRecord& p : poses) {
    addPlain(h, p.deviceSequence.value_or(-1));
    addPlain(h, p.deviceSequence.has_value());
    addPlain(h, p.status);
    addVector(h, p.A_mm);
    addVector(h, p.B_mm);
    addVector(h, p.C_mm);
  }
  return h.result();
}

// The checks already made in this process. A trial is read again and again (showing its
// result, re-analysing, exporting, the report), and the check is the costly part of reading
// it; keyed by every input, so an edited sample, pose, calibration or device is a new entry.
class CheckCache {
 public:
  std::optional<StoredTrialCheck> find(const QByteArray& key,
                                       const device::CrossCheckOptions& options) {
    const std::lock_guard lock(m_mutex);
    for (auto it = m_entries.begin(); it != m_entries.end(); ++it) {
      if (it->key != key || !(it->options == options)) continue;
      m_entries.splice(m_entries.begin(), m_entries, it);  // most recently used first
      return m_entries.front().check;
    }
    return std::nullopt;
  }
  void insert(QByteArray key, const device::CrossCheckOptions& options,
              const StoredTrialCheck& check) {
    const std::lock_guard lock(m_mutex);
    m_entries.push_front({std::move(key), options, check});
    if (m_entries.size() > kCapacity) m_entries.pop_back();
  }

 private:
  // A session has a handful of trials; a batch over many sessions only needs the ones in hand.
  static constexpr std::size_t kCapacity = 64;
  struct Entry {
    QByteArray key;
    device::CrossCheckOptions options;
    StoredTrialCheck check;
  };
  std::mutex m_mutex;
  std::list<Entry> m_entries;
};

CheckCache& checkCache() {
  static CheckCache cache;
  return cache;
}

StoredTrialCheck computeCheck(const CheckSetup& setup, const std::vector<storage::RawSample>& raw,
                              const std::vector<storage::PoseRecord>& poses);

}  // namespace

StoredTrialCheck checkStoredTrial(storage::ClinicalRecords& records, qint64 trialId,
                                  const std::vector<storage::RawSample>& raw,
                                  const std::vector<storage::PoseRecord>& poses,
                                  const device::CrossCheckOptions& givenOptions) {
  const CheckSetup setup = setupFor(records, trialId, givenOptions);
  if (!setup.reason.isEmpty()) {
    StoredTrialCheck out;
    out.profile = setup.profile;
    out.reason = setup.reason;
    return out;
  }
  QByteArray key = checkKey(setup.profile, raw, poses);
  if (auto cached = checkCache().find(key, setup.options)) return std::move(*cached);
  StoredTrialCheck out = computeCheck(setup, raw, poses);
  checkCache().insert(std::move(key), setup.options, out);
  return out;
}

namespace {

StoredTrialCheck computeCheck(const CheckSetup& setup, const std::vector<storage::RawSample>& raw,
                              const std::vector<storage::PoseRecord>& poses) {
  StoredTrialCheck out;
  out.profile = setup.profile;
  const device::CrossCheckOptions& options = setup.options;
  std::map<qint64, const storage::PoseRecord*> poseOf;
  for (const storage::PoseRecord& p : poses)
    if (p.deviceSequence) poseOf[*p.deviceSequence] = &p;

  const auto alphaQ8 =
      static_cast<std::uint16_t>(std::clamp(std::lround(options.ewmaAlpha * 256.0), 1L, 256L));
  std::array<std::int32_t, device::kSensorCount> ewmaState{};
  std::vector<device::CrossCheckSample> samples;
  samples.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const storage::RawSample& r = raw[i];
    device::CrossCheckSample c;
    c.imu.time_s = static_cast<double>(r.deviceTime_us) * 1e-6;
    c.imu.accel_g = {r.imu1Accel_mps2 / kStandardGravity_mps2,
                     r.imu2Accel_mps2 / kStandardGravity_mps2};
    c.imu.gyro_dps = {r.imu1Gyro_dps, r.imu2Gyro_dps};
    std::array<double, device::kSensorCount> counts{};
    const auto fromFrame = ewmaCountsOf(r.rawFrame);
    for (std::size_t k = 0; k < counts.size(); ++k) {
      const auto x = static_cast<std::uint16_t>(std::clamp(r.counts[k], 0, 65535));
      const std::uint16_t q6 =
          acquisition::SimulatedDevice::ewmaUpdate(ewmaState[k], i == 0, x, alphaQ8);
      counts[k] = fromFrame ? (*fromFrame)[k] : protocol::ewmaCounts(q6);
      c.lengths_mm[k] = out.profile.sensors[k].calibration.lengthFromCounts_mm(counts[k]);
    }
    const auto p = poseOf.find(r.deviceSequence);
    if (p != poseOf.end() && p->second->status == storage::PoseStatus::Ok) {
      kinematics::PlatformPoints v;
      v.A = p->second->A_mm;
      v.B = p->second->B_mm;
      v.C = p->second->C_mm;
      v.PM = (v.A + v.B + v.C) / 3.0;
      c.T_base_platform = device::bestRigidPose(out.profile, v);
      c.poseOk = true;
    }
    samples.push_back(c);
  }
  const device::ImuCrossCheck check = device::crossCheckTrial(out.profile, samples, options);
  out.available = check.available;
  out.reason = check.reason;
  out.faults = check.faults;
  out.samples = check.samples;
  out.flaggedSamples = check.flaggedSamples();
  // The check's samples are the stored samples, one for one and in the same order.
  const auto secondsOf = [&](int i) {
    const std::size_t k =
        static_cast<std::size_t>(std::clamp(i, 0, static_cast<int>(raw.size()) - 1));
    return static_cast<double>(raw[k].deviceTime_us - raw.front().deviceTime_us) * 1e-6;
  };
  for (const device::ImuFault& f : check.faults) {
    StoredFault s;
    s.fault = f;
    if (f.sensor >= 0 && f.sensor < static_cast<int>(out.profile.sensors.size()))
      s.sensorId = out.profile.sensors[static_cast<std::size_t>(f.sensor)].id;
    s.first_s = secondsOf(f.firstSample);
    s.last_s = secondsOf(f.lastSample);
    out.storedFaults.push_back(s);
  }
  // What the fit uses (device/AnalysisUse.h), by device sequence.
  const device::AnalysisUse use = device::analysisUse(out.profile, samples, check, options);
  for (std::size_t i = 0; i < use.use.size() && i < raw.size(); ++i) {
    const qint64 sequence = raw[i].deviceSequence;
    if (use.use[i] == device::SampleUse::LeftOut) {
      out.excludedSequences.push_back(sequence);
      continue;
    }
    if (!poseOf.contains(sequence)) continue;
    const kinematics::PlatformPoints v = out.profile.verticesAt(use.T_base_platform[i]);
    if (use.slipProgress[i]) {
      out.reframedPoses.push_back(
          {sequence, v.A, v.B, v.C, *use.slipProgress[i], use.use[i] == device::SampleUse::Fused});
    } else if (use.use[i] == device::SampleUse::Repaired) {
      out.repairedPoses.push_back({sequence, v.A, v.B, v.C});
    } else if (use.use[i] == device::SampleUse::Fused) {
      out.fusedPoses.push_back({sequence, v.A, v.B, v.C});
    }
  }
  // Device sequences increase within a trial, but a stored trial is not trusted to be sorted.
  const auto bySequenceOrder = [](const auto& a, const auto& b) {
    return a.deviceSequence < b.deviceSequence;
  };
  std::sort(out.excludedSequences.begin(), out.excludedSequences.end());
  std::sort(out.repairedPoses.begin(), out.repairedPoses.end(), bySequenceOrder);
  std::sort(out.fusedPoses.begin(), out.fusedPoses.end(), bySequenceOrder);
  std::sort(out.reframedPoses.begin(), out.reframedPoses.end(), bySequenceOrder);
  out.repairRefused = use.repair.illConditioned;
  if (use.repair.wire >= 0) {
    out.repairedWithout = use.repair.wire;
    out.repairedWithoutId = out.profile.sensors[static_cast<std::size_t>(use.repair.wire)].id;
  }
  if (use.reframe.applied) {
    out.slipRotation_deg = use.reframe.rotation_deg;
  } else if (std::any_of(check.faults.begin(), check.faults.end(), [](const device::ImuFault& f) {
               return f.kind == device::ImuFaultKind::BaseSlip;
             })) {
    out.reframeRefused = use.reframe.reason;
  }
  return out;
}

}  // namespace

}  // namespace turmell::session
