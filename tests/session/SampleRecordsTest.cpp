#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "turmell/device/PoseEstimator.h"
#include "turmell/device/Trilateration.h"
#include "turmell/session/SampleRecords.h"

namespace turmell::session {
namespace {

acquisition::Sample failedSample(const char* status) {
  acquisition::Sample s;
  s.poseOk = false;
  s.poseStatus = status;
  return s;
}

TEST(SampleRecords, StoresASolvedPoseAsOk) {
  acquisition::Sample s;
  s.poseOk = true;
  s.poseStatus = device::statusWord(device::PoseStatus::Ok);
  EXPECT_EQ(toRecords(s).pose.status, storage::PoseStatus::Ok);
}

TEST(SampleRecords, MapsEachFailureOfBothSolversToItsStoredStatus) {
  using storage::PoseStatus;
  const std::vector<std::pair<const char*, PoseStatus>> cases{
      {device::statusWord(device::TrilaterationStatus::NonFiniteLength), PoseStatus::NoSolution},
      {device::statusWord(device::TrilaterationStatus::LengthOutOfRange), PoseStatus::OutOfRange},
      {device::statusWord(device::TrilaterationStatus::SpheresDoNotMeet), PoseStatus::NoSolution},
      {device::statusWord(device::TrilaterationStatus::Degenerate), PoseStatus::Degenerate},
      {device::statusWord(device::TrilaterationStatus::AboveBase), PoseStatus::NoSolution},
      {device::statusWord(device::PoseStatus::NonFiniteLength), PoseStatus::NoSolution},
      {device::statusWord(device::PoseStatus::LengthOutOfRange), PoseStatus::OutOfRange},
      {device::statusWord(device::PoseStatus::NoConvergence), PoseStatus::NoSolution},
      {device::statusWord(device::PoseStatus::AboveBase), PoseStatus::NoSolution},
      {"not_computed", PoseStatus::NoSolution},
  };
  for (const auto& [word, expected] : cases) {
    const SampleRecords r = toRecords(failedSample(word));
    EXPECT_EQ(r.pose.status, expected) << word;
    EXPECT_FALSE(r.pose.rms_mm.has_value()) << word;
  }
  EXPECT_STREQ(device::statusWord(device::PoseStatus::LengthOutOfRange), "out_of_range");
}

TEST(SampleRecords, CopiesTheSampleIntoTheRawAndPoseRecords) {
  acquisition::Sample s;
  s.hostTime_us = 1'700'000'000'123'456;
  s.frameNumber = 70'000;
  s.deviceTime_us = 350'000'000;
  for (std::size_t i = 0; i < s.rawCounts.size(); ++i)
    s.rawCounts[i] = static_cast<std::uint16_t>(100 + 10 * i);
  s.accel_g = {Eigen::Vector3d(0.0, 0.0, -1.0), Eigen::Vector3d(0.5, -0.25, 1.0)};
  s.gyro_dps = {Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(-4.0, 5.0, -6.0)};
  s.rawFrame = {0x01, 0x02, 0x00, 0xff};
  s.poseOk = true;
  s.poseStatus = device::statusWord(device::PoseStatus::Ok);
  s.vertices_base.A = Eigen::Vector3d(10.0, 20.0, -300.0);
  s.vertices_base.B = Eigen::Vector3d(-40.0, 50.0, -310.0);
  s.vertices_base.C = Eigen::Vector3d(70.0, -80.0, -320.0);
  s.fit_mm = 0.42;

  const SampleRecords r = toRecords(s);
  EXPECT_EQ(r.raw.deviceSequence, 70'000);
  EXPECT_EQ(r.raw.deviceTime_us, 350'000'000);
  EXPECT_EQ(r.raw.hostTime_ms, 1'700'000'000'123);
  for (std::size_t i = 0; i < r.raw.counts.size(); ++i)
    EXPECT_EQ(r.raw.counts[i], static_cast<qint32>(100 + 10 * i)) << i;
  EXPECT_EQ(r.raw.imu1Accel_mps2, Eigen::Vector3d(0.0, 0.0, -9.80665));
  EXPECT_EQ(r.raw.imu2Accel_mps2, Eigen::Vector3d(0.5, -0.25, 1.0) * 9.80665);
  EXPECT_EQ(r.raw.imu1Gyro_dps, s.gyro_dps[0]);
  EXPECT_EQ(r.raw.imu2Gyro_dps, s.gyro_dps[1]);
  EXPECT_EQ(r.raw.rawFrame, QByteArray("\x01\x02\x00\xff", 4));

  EXPECT_EQ(r.pose.deviceSequence, 70'000);
  EXPECT_EQ(r.pose.hostTime_ms, 1'700'000'000'123);
  EXPECT_EQ(r.pose.A_mm, s.vertices_base.A);
  EXPECT_EQ(r.pose.B_mm, s.vertices_base.B);
  EXPECT_EQ(r.pose.C_mm, s.vertices_base.C);
  EXPECT_EQ(r.pose.frame, QStringLiteral("base"));
  EXPECT_EQ(r.pose.status, storage::PoseStatus::Ok);
  ASSERT_TRUE(r.pose.rms_mm.has_value());
  EXPECT_EQ(*r.pose.rms_mm, 0.42);
}

}  // namespace
}  // namespace turmell::session
