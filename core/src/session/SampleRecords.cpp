#include "turmell/session/SampleRecords.h"

#include <QLatin1String>

namespace turmell::session {
namespace {

constexpr double kStandardGravity_mps2 = 9.80665;

storage::PoseStatus poseStatusOf(const acquisition::Sample& s) {
  if (s.poseOk) return storage::PoseStatus::Ok;
  const QLatin1String word(s.poseStatus);
  if (word == QLatin1String("out_of_range")) return storage::PoseStatus::OutOfRange;
  if (word == QLatin1String("degenerate")) return storage::PoseStatus::Degenerate;
  return storage::PoseStatus::NoSolution;
}

}  // namespace

SampleRecords toRecords(const acquisition::Sample& s) {
  SampleRecords out;
  storage::RawSample& r = out.raw;
  r.deviceSequence = static_cast<qint64>(s.frameNumber);
  r.deviceTime_us = static_cast<qint64>(s.deviceTime_us);
  r.hostTime_ms = s.hostTime_us / 1000;
  for (std::size_t i = 0; i < r.counts.size() && i < s.rawCounts.size(); ++i)
    r.counts[i] = s.rawCounts[i];
  r.imu1Accel_mps2 = s.accel_g[0] * kStandardGravity_mps2;
  r.imu2Accel_mps2 = s.accel_g[1] * kStandardGravity_mps2;
  r.imu1Gyro_dps = s.gyro_dps[0];
  r.imu2Gyro_dps = s.gyro_dps[1];
  r.rawFrame = QByteArray(reinterpret_cast<const char*>(s.rawFrame.data()),
                          static_cast<qsizetype>(s.rawFrame.size()));

  storage::PoseRecord& p = out.pose;
  p.deviceSequence = r.deviceSequence;
  p.hostTime_ms = r.hostTime_ms;
  p.A_mm = s.vertices_base.A;
  p.B_mm = s.vertices_base.B;
  p.C_mm = s.vertices_base.C;
  p.frame = QStringLiteral("base");
  p.status = poseStatusOf(s);
  if (s.poseOk) p.rms_mm = s.fit_mm;
  return out;
}

}  // namespace turmell::session
