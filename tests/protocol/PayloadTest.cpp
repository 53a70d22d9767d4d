#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "StreamBuilder.h"
#include "turmell/protocol/Decoder.h"

using namespace turmell::protocol;
using namespace turmell::protocol::test;

namespace {

DecodedFrame decodeOne(const Bytes& wire) {
  Decoder d;
  std::vector<DecodedFrame> frames = d.feed(wire);
  EXPECT_EQ(frames.size(), 1u);
  return frames.empty() ? DecodedFrame{} : frames.front();
}

CalibrationBlock makeCalibration() {
  CalibrationBlock c{};
  c.deviceSerial = 20230417;
  for (int i = 0; i < kChannelCount; ++i) {
    c.channel[i] = {100.0f + i, 2.5f + 0.1f * i, 12.0f - i};
  }
  for (int i = 0; i < kImuCount; ++i) {
    for (int a = 0; a < 3; ++a) {
      c.imuBias[i].accel[a] = static_cast<std::int16_t>(-100 * (a + 1) + i);
      c.imuBias[i].gyro[a] = static_cast<std::int16_t>(7 * (a + 1) - i);
    }
  }
  return c;
}

}  // namespace

TEST(Payload, SampleFrameIsSixtyEightBytesOnTheWire) {
  EXPECT_EQ(kSamplePayloadBytes, 62u);
  EXPECT_EQ(sampleFrame(1, 2).size(), kSamplePayloadBytes + kCrcBytes + 2);
}

TEST(Payload, SampleRoundTripsEveryField) {
  const SamplePayload s = makeSample(123456789u, 42);
  const DecodedFrame f = decodeOne(encodeFrame(0xBEEF, 0x1234, s));
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f.header.type, FrameType::Sample);
  EXPECT_EQ(f.header.bootId, 0xBEEF);
  EXPECT_EQ(f.header.sequence, 0x1234);
  const SamplePayload* d = f.sample();
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->deviceTime_us, s.deviceTime_us);
  EXPECT_EQ(d->flags, s.flags);
  for (int c = 0; c < kChannelCount; ++c) {
    EXPECT_EQ(d->raw_counts[c], s.raw_counts[c]);
    EXPECT_EQ(d->ewma_q6[c], s.ewma_q6[c]);
  }
  for (int i = 0; i < kImuCount; ++i) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(d->imu[i].accel[a], s.imu[i].accel[a]);
      EXPECT_EQ(d->imu[i].gyro[a], s.imu[i].gyro[a]);
    }
  }
}

TEST(Payload, StatusIdentifyAndReplyRoundTrip) {
  const StatusPayload st = makeStatus(987654);
  const DecodedFrame fs = decodeOne(encodeFrame(3, 4, st));
  ASSERT_NE(fs.deviceStatus(), nullptr);
  EXPECT_EQ(fs.deviceStatus()->uptime_ms, st.uptime_ms);
  EXPECT_EQ(fs.deviceStatus()->txOverflowFrames, st.txOverflowFrames);
  EXPECT_EQ(fs.deviceStatus()->droppedSamples, st.droppedSamples);
  EXPECT_EQ(fs.deviceStatus()->rxBadFrames, st.rxBadFrames);
  EXPECT_EQ(fs.deviceStatus()->battery_mV, st.battery_mV);
  EXPECT_EQ(fs.deviceStatus()->rate_hz, st.rate_hz);
  EXPECT_EQ(fs.deviceStatus()->alpha_q8, st.alpha_q8);
  EXPECT_EQ(fs.deviceStatus()->maxSampleTime_us, st.maxSampleTime_us);
  EXPECT_EQ(fs.deviceStatus()->flags, st.flags);

  const IdentifyPayload id{9, kProtocolVersion, {1, 2, 3}, 0xA1B2C3D4u, 7, 2, 10, 1000};
  const DecodedFrame fi = decodeOne(encodeFrame(3, 5, id));
  ASSERT_NE(fi.identify(), nullptr);
  EXPECT_EQ(fi.identify()->token, 9);
  EXPECT_EQ(fi.identify()->protocolVersion, kProtocolVersion);
  EXPECT_EQ(fi.identify()->firmwareVersion[2], 3);
  EXPECT_EQ(fi.identify()->deviceSerial, 0xA1B2C3D4u);
  EXPECT_EQ(fi.identify()->maxRate_hz, 1000);

  const ReplyPayload rp{17, Command::SetRate, CommandResult::BadArgument};
  const DecodedFrame fr = decodeOne(encodeFrame(3, 6, rp));
  ASSERT_NE(fr.reply(), nullptr);
  EXPECT_EQ(fr.reply()->token, 17);
  EXPECT_EQ(fr.reply()->command, Command::SetRate);
  EXPECT_EQ(fr.reply()->result, CommandResult::BadArgument);
}

TEST(Payload, FieldsAreLittleEndianAtDocumentedOffsets) {
  SamplePayload s{};
  s.deviceTime_us = 0x04030201u;
  s.raw_counts[0] = 0x0605;
  std::uint8_t buf[kMaxPayloadBytes + kCrcBytes];
  ASSERT_EQ(writeSample(buf, 0x0B0A, 0x0D0C, s), kSamplePayloadBytes);
  const std::uint8_t expected[] = {0x10, 0x0A, 0x0B, 0x0C, 0x0D, 0x01,
                                   0x02, 0x03, 0x04, 0x00, 0x05, 0x06};
  EXPECT_EQ(std::memcmp(buf, expected, sizeof expected), 0);
}

TEST(Payload, CalibrationBlockRoundTripsWithVersionAndChecksum) {
  const CalibrationBlock c = makeCalibration();
  std::uint8_t bytes[kCalibrationBlockBytes];
  encodeCalibrationBlock(c, bytes);
  EXPECT_EQ(bytes[0], kCalibrationLayoutVersion);
  CalibrationBlock back{};
  ASSERT_EQ(decodeCalibrationBlock(bytes, &back), CalibrationCheck::Ok);
  EXPECT_EQ(back.deviceSerial, c.deviceSerial);
  for (int i = 0; i < kChannelCount; ++i) {
    EXPECT_EQ(back.channel[i].offset_mm, c.channel[i].offset_mm);
    EXPECT_EQ(back.channel[i].scale_countsPerMm, c.channel[i].scale_countsPerMm);
    EXPECT_EQ(back.channel[i].zero_counts, c.channel[i].zero_counts);
  }
  EXPECT_EQ(back.imuBias[1].gyro[2], c.imuBias[1].gyro[2]);

  bytes[40] ^= 0x01;
  EXPECT_EQ(decodeCalibrationBlock(bytes, &back), CalibrationCheck::BadChecksum);
  bytes[40] ^= 0x01;
  bytes[0] = kCalibrationLayoutVersion + 1;
  EXPECT_EQ(decodeCalibrationBlock(bytes, &back), CalibrationCheck::BadVersion);
}

TEST(Payload, ErasedEepromIsNotACalibration) {
  std::uint8_t erased[kCalibrationBlockBytes];
  std::memset(erased, 0xFF, sizeof erased);
  CalibrationBlock c{};
  EXPECT_NE(decodeCalibrationBlock(erased, &c), CalibrationCheck::Ok);
}

TEST(Payload, CalibrationFrameIsTheLargestFrame) {
  CalibrationPayload p{};
  p.token = 5;
  p.valid = 1;
  encodeCalibrationBlock(makeCalibration(), p.block);
  const Bytes wire = encodeFrame(1, 1, p);
  EXPECT_EQ(wire.size(), kCalibrationPayloadBytes + kCrcBytes + 2);
  EXPECT_LE(wire.size(), kMaxWireBytes);
  for (const std::size_t n :
       {kSamplePayloadBytes, kStatusPayloadBytes, kIdentifyPayloadBytes, kReplyPayloadBytes}) {
    EXPECT_LT(n, kCalibrationPayloadBytes);
  }
  const DecodedFrame f = decodeOne(wire);
  ASSERT_NE(f.calibration(), nullptr);
  EXPECT_EQ(std::memcmp(f.calibration()->block, p.block, kCalibrationBlockBytes), 0);
}

TEST(Command, RoundTripsThroughTheAccumulatorAndParser) {
  const CalibrationBlock cal = makeCalibration();
  const CommandPayload commands[] = {makeCommand(Command::Identify, 1),
                                     makeCommand(Command::StartStreaming, 2),
                                     makeCommand(Command::StopStreaming, 3),
                                     makeCommand(Command::SetRate, 4, 500),
                                     makeCommand(Command::SetFilterAlpha, 5, 32),
                                     makeCommand(Command::ReadCalibration, 6),
                                     makeWriteCalibration(7, cal),
                                     makeCommand(Command::GetStatus, 8)};
  for (const CommandPayload& c : commands) {
    const Bytes wire = encodeCommand(c);
    FrameAccumulator<160> acc;
    PushEvent last = PushEvent::None;
    for (const auto b : wire) last = acc.push(b);
    ASSERT_EQ(last, PushEvent::FrameDone);
    ASSERT_EQ(acc.status(), FrameStatus::Ok);
    CommandPayload back{};
    ASSERT_EQ(parseCommand(acc.payload(), acc.payloadSize(), &back), CommandResult::Ok);
    EXPECT_EQ(back.command, c.command);
    EXPECT_EQ(back.token, c.token);
    EXPECT_EQ(back.value, c.value);
    if (c.command == Command::WriteCalibration) {
      EXPECT_EQ(std::memcmp(back.calibration, c.calibration, kCalibrationBlockBytes), 0);
    }
  }
}

TEST(Command, ParserRejectsUnknownCommandsAndWrongLengths) {
  CommandPayload c{};
  const std::uint8_t unknown[] = {0x7F, 1};
  EXPECT_EQ(parseCommand(unknown, sizeof unknown, &c), CommandResult::UnknownCommand);
  const std::uint8_t shortRate[] = {static_cast<std::uint8_t>(Command::SetRate), 1, 0x10};
  EXPECT_EQ(parseCommand(shortRate, sizeof shortRate, &c), CommandResult::BadLength);
  const std::uint8_t longStart[] = {static_cast<std::uint8_t>(Command::StartStreaming), 1, 0};
  EXPECT_EQ(parseCommand(longStart, sizeof longStart, &c), CommandResult::BadLength);
  EXPECT_EQ(parseCommand(unknown, 1, &c), CommandResult::BadLength);
  EXPECT_TRUE(encodeCommand(makeCommand(static_cast<Command>(0x7F), 1)).empty());
}
