#include "turmell/acquisition/SimulatedDevice.h"

#include <gtest/gtest.h>

#include <cmath>

#include "AcquisitionTestUtil.h"
#include "turmell/device/Ewma.h"
#include "turmell/geometry/Units.h"
#include "turmell/protocol/Decoder.h"
#include "turmell/protocol/Encoder.h"

namespace turmell::acquisition {
namespace {

using test::Bytes;

SimulatorOptions quietOptions(TrialKind trial) {
  SimulatorOptions o;
  o.trial = trial;
  o.wireNoise_mm = 0.0;
  o.accelNoise_g = 0.0;
  o.gyroNoise_dps = 0.0;
  return o;
}

std::vector<protocol::DecodedFrame> okFrames(const Bytes& bytes) {
  std::vector<protocol::DecodedFrame> out;
  for (auto& f : protocol::decodeAll(bytes)) {
    if (f.ok()) out.push_back(std::move(f));
  }
  return out;
}

Bytes command(protocol::Command c, std::uint8_t token, std::uint16_t value = 0) {
  return protocol::encodeCommand(protocol::makeCommand(c, token, value));
}

TEST(SimulatedDevice, StreamDecodesCleanlyWithOneSamplePerTick) {
  SimulatorOptions o;
  o.trial = TrialKind::Session;
  const SimulatedRecording r = simulateRecording(o, 6.0);
  protocol::DecoderCounters c;
  protocol::decodeAll(r.bytes, &c);
  EXPECT_EQ(c.framesBad(), 0u);
  EXPECT_EQ(c.bytesSkipped, 1u);  // the 0x00 the firmware sends first at boot
  EXPECT_EQ(c.seqGaps, 0u);
  EXPECT_EQ(c.samples, 6u * protocol::kDefaultRate_hz);
  EXPECT_EQ(c.statusFrames, 1u + 6u);  // at boot and every second
  EXPECT_EQ(c.identifyFrames, 2u);     // the boot announcement and the host's request
  EXPECT_EQ(c.replies, 1u);            // StartStreaming
  EXPECT_EQ(r.truth.size(), c.samples);
}

TEST(SimulatedDevice, BytesAreExactlyTheEncoderBytesOfTheDecodedFrames) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  const SimulatedRecording r = simulateRecording(o, 3.0);
  Bytes rebuilt{protocol::kDelimiter};  // the firmware's boot flush
  for (const auto& f : okFrames(r.bytes)) {
    const Bytes wire = std::visit(
        [&](const auto& p) -> Bytes {
          if constexpr (std::is_same_v<std::decay_t<decltype(p)>, std::monostate>) {
            return {};
          } else {
            return protocol::encodeFrame(f.header.bootId, f.header.sequence, p);
          }
        },
        f.body);
    rebuilt.insert(rebuilt.end(), wire.begin(), wire.end());
  }
  EXPECT_EQ(rebuilt, r.bytes);
}

TEST(SimulatedDevice, IsDeterministicForASeedAndVariesWithIt) {
  SimulatorOptions o;
  o.trial = TrialKind::Inversion;
  o.seed = 7;
  const Bytes a = simulateRecording(o, 2.0).bytes;
  const Bytes b = simulateRecording(o, 2.0).bytes;
  o.seed = 8;
  const Bytes c = simulateRecording(o, 2.0).bytes;
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SimulatedDevice, PlacesTheTalocruralAxisThroughItsBasePointAndRestsAtHome) {
  const SimulatedDevice d;
  const geometry::Line tc = d.tcAxis_base();
  EXPECT_LT(tc.distanceTo(Eigen::Vector3d(0, 0, -50)), 1e-9);
  const Eigen::Isometry3d home = d.options().profile.T_base_platform_home;
  EXPECT_TRUE(d.T_base_platform({0, 0}).isApprox(home, 1e-12));
  // A rotation about the TC axis keeps the axis points where they are.
  const Eigen::Isometry3d moved = d.T_base_platform({15, 0}) * home.inverse();
  const Eigen::Vector3d p = tc.point_mm + 30.0 * tc.direction;
  EXPECT_LT((moved * p - p).norm(), 1e-9);
}

TEST(SimulatedDevice, RawCountsAreTheQuantisedLengthsOfTheTruePose) {
  SimulatorOptions o = quietOptions(TrialKind::Flexion);
  const SimulatedRecording r = simulateRecording(o, 4.0);
  const SimulatedDevice geometry(o);
  const auto frames = okFrames(r.bytes);
  std::size_t k = 0;
  for (const auto& f : frames) {
    const auto* s = f.sample();
    if (s == nullptr) continue;
    ASSERT_LT(k, r.truth.size());
    const TruthSample& t = r.truth[k++];
    ASSERT_EQ(t.sequence, f.header.sequence);
    const auto expected =
        o.profile.quantizedCounts(o.profile.lengthsAt(geometry.T_base_platform(t.angles)));
    for (int c = 0; c < protocol::kChannelCount; ++c) {
      ASSERT_EQ(s->raw_counts[c], expected[static_cast<std::size_t>(c)]) << "channel " << c;
    }
  }
  EXPECT_EQ(k, r.truth.size());
}

TEST(SimulatedDevice, EwmaFollowsTheFilterOfThePaperWithinItsResolution) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  const SimulatedRecording r = simulateRecording(o, 4.0);
  device::WireCountsFilter filter(o.alpha_q8 / 256.0);
  double worst = 0.0;
  for (const auto& f : okFrames(r.bytes)) {
    const auto* s = f.sample();
    if (s == nullptr) continue;
    device::WireCounts raw{};
    for (int c = 0; c < protocol::kChannelCount; ++c) raw[c] = s->raw_counts[c];
    const device::WireCounts y = filter.update(raw);
    for (int c = 0; c < protocol::kChannelCount; ++c) {
      worst = std::max(worst, std::abs(protocol::ewmaCounts(s->ewma_q6[c]) - y[c]));
    }
  }
  // Truncation to 1/64 count at each step accumulates to at most 1/64 / α.
  EXPECT_LT(worst, (1.0 / 64.0) / (o.alpha_q8 / 256.0) + 1e-9);
  EXPECT_GT(worst, 0.0);
}

TEST(SimulatedDevice, ImusMeasureGravityAtRestAndThePlatformTiltWhenMoving) {
  SimulatorOptions o = quietOptions(TrialKind::Flexion);
  const SimulatedRecording r = simulateRecording(o, 6.0);
  const SimulatedDevice geometry(o);
  std::size_t k = 0;
  double maxTilt_deg = 0.0;
  for (const auto& f : okFrames(r.bytes)) {
    const auto* s = f.sample();
    if (s == nullptr) continue;
    const TruthSample& t = r.truth[k++];
    Eigen::Vector3d imu1, imu2;
    for (int a = 0; a < 3; ++a) {
      imu1[a] = protocol::accel_g(s->imu[0].accel[a]);
      imu2[a] = protocol::accel_g(s->imu[1].accel[a]);
    }
    EXPECT_LT((imu1 - Eigen::Vector3d::UnitZ()).norm(), 1e-3);
    // Gravity seen from the platform, plus a small motion term (slow ankle movement).
    const Eigen::Matrix3d R = geometry.T_base_platform(t.angles).linear();
    const Eigen::Vector3d expected = R.transpose() * Eigen::Vector3d::UnitZ();
    EXPECT_LT((imu2 - expected).norm(), 0.02) << "t = " << t.time_s;
    maxTilt_deg = std::max(maxTilt_deg, std::acos(std::clamp(imu2.normalized().z(), -1.0, 1.0)) *
                                            180.0 / geometry::kPi);
  }
  EXPECT_NEAR(maxTilt_deg, o.script.flexionAmplitude_deg, 1.0);
}

TEST(SimulatedDevice, GyroRateIntegratesToTheScriptedRotation) {
  SimulatorOptions o = quietOptions(TrialKind::Flexion);
  const SimulatedRecording r = simulateRecording(o, 6.0);
  const SimulatedDevice geometry(o);
  // The platform's rotation vector from the home pose equals the integral of its body rate
  // while it turns about one fixed axis (flexion only).
  Eigen::Vector3d integral = Eigen::Vector3d::Zero();
  const double dt = 1.0 / o.rate_hz;
  std::size_t k = 0;
  double worst_deg = 0.0;
  for (const auto& f : okFrames(r.bytes)) {
    const auto* s = f.sample();
    if (s == nullptr) continue;
    const TruthSample& t = r.truth[k++];
    Eigen::Vector3d w;
    for (int a = 0; a < 3; ++a) w[a] = protocol::gyro_dps(s->imu[1].gyro[a]);
    integral += w * dt;
    const Eigen::AngleAxisd rot(geometry.T_base_platform(t.angles).linear());
    worst_deg =
        std::max(worst_deg, (integral - rot.axis() * rot.angle() * 180.0 / geometry::kPi).norm());
  }
  EXPECT_LT(worst_deg, 0.5);
}

TEST(SimulatedDevice, AnswersEveryCommandWithItsToken) {
  SimulatedDevice d;
  d.advanceTo(0);  // the boot announcement
  Bytes in;
  for (const auto& c :
       {command(protocol::Command::Identify, 11), command(protocol::Command::SetRate, 12, 100),
        command(protocol::Command::SetRate, 13, 5),
        command(protocol::Command::SetFilterAlpha, 14, 256),
        command(protocol::Command::SetFilterAlpha, 15, 0),
        command(protocol::Command::ReadCalibration, 16), command(protocol::Command::GetStatus, 17),
        command(protocol::Command::StartStreaming, 18)}) {
    in.insert(in.end(), c.begin(), c.end());
  }
  d.receive(in);
  const auto frames = okFrames(d.advanceTo(100000));
  ASSERT_GE(frames.size(), 8u);
  ASSERT_NE(frames[0].identify(), nullptr);
  EXPECT_EQ(frames[0].identify()->token, 11);
  EXPECT_EQ(frames[0].identify()->deviceSerial, d.options().deviceSerial);
  EXPECT_EQ(frames[0].identify()->protocolVersion, protocol::kProtocolVersion);
  const auto resultOf = [&](std::size_t i) { return frames[i].reply()->result; };
  ASSERT_NE(frames[1].reply(), nullptr);
  EXPECT_EQ(frames[1].reply()->token, 12);
  EXPECT_EQ(resultOf(1), protocol::CommandResult::Ok);
  EXPECT_EQ(resultOf(2), protocol::CommandResult::BadArgument);
  EXPECT_EQ(resultOf(3), protocol::CommandResult::Ok);
  EXPECT_EQ(resultOf(4), protocol::CommandResult::BadArgument);
  ASSERT_NE(frames[5].calibration(), nullptr);
  EXPECT_EQ(frames[5].calibration()->valid, 1);
  ASSERT_NE(frames[6].deviceStatus(), nullptr);
  EXPECT_EQ(frames[6].deviceStatus()->rate_hz, 100);
  EXPECT_EQ(frames[6].deviceStatus()->alpha_q8, 256);
  EXPECT_EQ(resultOf(7), protocol::CommandResult::Ok);
  // 100 Hz for 0.1 s.
  std::size_t samples = 0;
  for (const auto& f : frames) samples += f.sample() != nullptr;
  EXPECT_EQ(samples, 10u);
  EXPECT_EQ(d.rate_hz(), 100);
}

TEST(SimulatedDevice, StoresAWrittenCalibrationAndRefusesABadOne) {
  SimulatedDevice d;
  d.advanceTo(0);
  protocol::CalibrationBlock block =
      SimulatedDevice::calibrationFromProfile(d.options().profile, 4242);
  block.channel[2].offset_mm = 12.5f;
  d.receive(protocol::encodeCommand(protocol::makeWriteCalibration(1, block)));
  auto bad = protocol::makeWriteCalibration(2, block);
  bad.calibration[10] ^= 0x40;  // checksum no longer matches
  d.receive(protocol::encodeCommand(bad));
  d.receive(command(protocol::Command::ReadCalibration, 3));
  d.receive(command(protocol::Command::Identify, 4));
  const auto frames = okFrames(d.advanceTo(1000));
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0].reply()->result, protocol::CommandResult::Ok);
  EXPECT_EQ(frames[1].reply()->result, protocol::CommandResult::BadCalibration);
  protocol::CalibrationBlock back{};
  ASSERT_EQ(protocol::decodeCalibrationBlock(frames[2].calibration()->block, &back),
            protocol::CalibrationCheck::Ok);
  EXPECT_EQ(back.deviceSerial, 4242u);
  EXPECT_FLOAT_EQ(back.channel[2].offset_mm, 12.5f);
  EXPECT_EQ(frames[3].identify()->deviceSerial, 4242u);
}

TEST(SimulatedDevice, CountsCorruptCommandsAndStopsStreamingOnRequest) {
  SimulatedDevice d;
  d.receive(command(protocol::Command::StartStreaming, 1));
  d.advanceTo(50000);
  Bytes broken = command(protocol::Command::GetStatus, 2);
  broken[1] ^= 0x01;
  d.receive(broken);
  d.receive(command(protocol::Command::StopStreaming, 3));
  d.receive(command(protocol::Command::GetStatus, 4));
  const auto frames = okFrames(d.advanceTo(200000));
  ASSERT_EQ(frames.size(), 2u);  // the stop reply and the status; no more samples
  EXPECT_EQ(frames[0].reply()->command, protocol::Command::StopStreaming);
  EXPECT_EQ(frames[1].deviceStatus()->rxBadFrames, 1);
  EXPECT_EQ(frames[1].deviceStatus()->flags & protocol::kStatusStreaming, 0);
}

TEST(SimulatedDevice, DroppedFramesBecomeExactSequenceGaps) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  o.faults.dropProbability = 0.05;
  const SimulatedRecording r = simulateRecording(o, 5.0);
  protocol::DecoderCounters c;
  protocol::decodeAll(r.bytes, &c);
  std::uint64_t unsent = 0;
  for (const auto& t : r.truth) unsent += !t.sent;
  EXPECT_GT(unsent, 0u);
  EXPECT_EQ(c.framesBad(), 0u);
  EXPECT_EQ(c.samples, r.truth.size() - unsent);
  // Status frames can be dropped too: every lost frame is a missing sequence number.
  EXPECT_GE(c.framesMissing, unsent);
  EXPECT_GT(c.seqGaps, 0u);
}

TEST(SimulatedDevice, CorruptedFramesAreDetectedAndTheStreamResynchronises) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  o.faults.corruptProbability = 0.05;
  const SimulatedRecording r = simulateRecording(o, 5.0);
  protocol::DecoderCounters c;
  protocol::decodeAll(r.bytes, &c);
  EXPECT_GT(c.framesBad(), 0u);
  EXPECT_GT(c.samples, r.truth.size() * 9 / 10);
  EXPECT_EQ(c.bytesInFrames + c.bytesSkipped, c.bytesTotal);
}

TEST(SimulatedDevice, ADisconnectLosesFramesAndTheDeviceReboots) {
  SimulatorOptions o;
  o.trial = TrialKind::Session;
  const SimulatedRecording r = simulateRecording(o, 6.0, 2.0, 1.0);
  protocol::DecoderCounters c;
  const auto frames = protocol::decodeAll(r.bytes, &c);
  EXPECT_EQ(c.reboots, 1u);
  EXPECT_EQ(c.framesBad(), 0u);
  std::uint64_t sent = 0;
  for (const auto& t : r.truth) sent += t.sent;
  EXPECT_EQ(c.samples, sent);
  EXPECT_NEAR(static_cast<double>(r.truth.size() - sent), 1.0 * o.rate_hz, 2.0);
  // After the reboot the device announces itself with the next boot id.
  bool sawSecondBoot = false;
  for (const auto& f : frames) {
    if (f.ok() && f.newBoot && f.header.bootId == o.firstBootId + 1) {
      sawSecondBoot = f.identify() != nullptr;
      break;
    }
  }
  EXPECT_TRUE(sawSecondBoot);
}

TEST(MovementScript, SessionHasPausesBetweenSmoothMovements) {
  const ScriptOptions o;
  const MovementScript s = MovementScript::make(TrialKind::Session, 30.0, o);
  // pause, then (movement, pause) as often as it fits.
  ASSERT_EQ(s.movements().size(),
            static_cast<std::size_t>((30.0 - o.pause_s) / (o.movement_s + o.pause_s)));
  EXPECT_EQ(s.movements()[0].label, QStringLiteral("flexion"));
  EXPECT_EQ(s.movements()[1].label, QStringLiteral("inversion"));
  EXPECT_EQ(s.movements()[2].label, QStringLiteral("coupled"));
  for (std::size_t i = 1; i < s.movements().size(); ++i) {
    EXPECT_GT(s.movements()[i].start_s, s.movements()[i - 1].end_s);
  }
  for (const auto& m : s.movements()) {
    EXPECT_DOUBLE_EQ(s.at(m.start_s).theta1_deg, 0.0);
    EXPECT_DOUBLE_EQ(s.at(m.end_s).theta2_deg, 0.0);
    const double quarter = m.start_s + (m.end_s - m.start_s) / 4.0;
    EXPECT_NEAR(s.at(quarter).theta1_deg, m.peak.theta1_deg, 1e-9);
    EXPECT_NEAR(s.at(quarter).theta2_deg, m.peak.theta2_deg, 1e-9);
    EXPECT_TRUE(s.moving(quarter));
    EXPECT_FALSE(s.moving(m.end_s + 0.1));
  }
}

TEST(MovementScript, ShortScriptsShortenTheMovementAndNeutralHasNone) {
  EXPECT_TRUE(MovementScript::make(TrialKind::Neutral, 20.0).movements().empty());
  const MovementScript s = MovementScript::make(TrialKind::Flexion, 3.0);
  ASSERT_EQ(s.movements().size(), 1u);
  EXPECT_LE(s.movements()[0].end_s, 3.0);
  EXPECT_TRUE(MovementScript::make(TrialKind::Flexion, 0.4).movements().empty());
  EXPECT_EQ(trialKindFromName(u"session"), TrialKind::Session);
  EXPECT_FALSE(trialKindFromName(u"walk").has_value());
}

}  // namespace
}  // namespace turmell::acquisition
