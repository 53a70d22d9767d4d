#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "Firmware.h"
#include "HostBoard.h"
#include "Version.h"
#include "turmell/protocol/Decoder.h"
#include "turmell/protocol/Encoder.h"

using namespace turmell::protocol;
using turmell::firmware::Firmware;
using turmell::firmware::HostBoard;

namespace {

struct Device {
  HostBoard board;
  Firmware firmware{board};
  Decoder decoder;
  std::vector<DecodedFrame> frames;

  // Runs and decodes everything sent so far.
  void run(std::uint64_t us) {
    board.run(firmware, us);
    decoder.feed(board.tx, frames);
    board.tx.clear();
  }
  void send(const CommandPayload& c) {
    const auto bytes = encodeCommand(c);
    board.rx.insert(board.rx.end(), bytes.begin(), bytes.end());
  }
  template <class T>
  std::vector<T> all() const {
    std::vector<T> out;
    for (const auto& f : frames) {
      if (const T* p = std::get_if<T>(&f.body)) out.push_back(*p);
    }
    return out;
  }
  std::vector<DecodedFrame> samples() const {
    std::vector<DecodedFrame> out;
    for (const auto& f : frames) {
      if (f.sample()) out.push_back(f);
    }
    return out;
  }
  ReplyPayload lastReply() const {
    const auto r = all<ReplyPayload>();
    return r.empty() ? ReplyPayload{} : r.back();
  }
};

CalibrationBlock makeCalibration(std::uint32_t serial) {
  CalibrationBlock c{};
  c.deviceSerial = serial;
  for (int i = 0; i < kChannelCount; ++i) c.channel[i] = {90.0f + i, 2.0f, 0.0f};
  c.imuBias[0] = {{100, -200, 300}, {10, -20, 30}};
  c.imuBias[1] = {{-5, 5, -5}, {1, 2, 3}};
  return c;
}

}  // namespace

TEST(FirmwareLogic, AnnouncesItselfAtBootWithANewBootId) {
  Device d;
  d.board.eeprom[kEepromBootCounterAddress] = 41;
  d.board.eeprom[kEepromBootCounterAddress + 1] = 0;
  d.firmware.begin();
  d.run(0);
  EXPECT_EQ(d.firmware.bootId(), 42);
  EXPECT_EQ(d.board.eeprom[kEepromBootCounterAddress], 42);
  ASSERT_GE(d.frames.size(), 2u);
  EXPECT_EQ(d.decoder.counters().framesBad(), 0u);
  const IdentifyPayload* id = d.frames[0].identify();
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(d.frames[0].header.bootId, 42);
  EXPECT_EQ(d.frames[0].header.sequence, 0);
  EXPECT_EQ(id->token, 0);
  EXPECT_EQ(id->protocolVersion, kProtocolVersion);
  EXPECT_EQ(id->firmwareVersion[1], turmell::firmware::kFirmwareVersionMinor);
  EXPECT_EQ(id->channelCount, kChannelCount);
  EXPECT_EQ(id->imuCount, kImuCount);
  EXPECT_EQ(id->adcBits, kAdcBits);
  EXPECT_EQ(id->deviceSerial, 0u);  // erased EEPROM: no calibration
  ASSERT_NE(d.frames[1].deviceStatus(), nullptr);
}

TEST(FirmwareLogic, ErasedEepromGivesBootIdZeroThenCountsUp) {
  HostBoard board;
  Firmware first(board);
  first.begin();
  EXPECT_EQ(first.bootId(), 0);
  Firmware second(board);
  second.begin();
  EXPECT_EQ(second.bootId(), 1);
}

TEST(FirmwareLogic, StreamsAtTheDefaultRateWithContiguousSequence) {
  Device d;
  d.board.adc_counts = {100, 200, 300, 400, 500, 600, 700};
  d.firmware.begin();
  d.run(1000000);
  const auto samples = d.samples();
  EXPECT_EQ(samples.size(), std::size_t{kDefaultRate_hz});
  EXPECT_EQ(d.decoder.counters().seqGaps, 0u);
  EXPECT_EQ(d.decoder.counters().framesBad(), 0u);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_EQ(samples[i].deviceTime_us - samples[i - 1].deviceTime_us, 5000u);
  }
  for (int c = 0; c < kChannelCount; ++c) {
    EXPECT_EQ(samples.back().sample()->raw_counts[c], d.board.adc_counts[c]);
    EXPECT_EQ(samples.back().sample()->ewma_q6[c], d.board.adc_counts[c] * 64);
  }
  EXPECT_GE(d.all<StatusPayload>().size(), 2u);  // at boot and after 1 s
}

TEST(FirmwareLogic, FiltersTheCountsWithTheConfiguredAlpha) {
  Device d;
  d.board.adc_counts.fill(0);
  d.firmware.begin();
  d.send(makeCommand(Command::SetFilterAlpha, 9, 128));
  d.run(2000);  // poll, and the first tick (time 5 ms) is still ahead
  EXPECT_EQ(d.lastReply().result, CommandResult::Ok);
  EXPECT_EQ(d.firmware.alpha_q8(), 128);
  d.run(5000);  // one sample of 0: the filter starts there
  d.board.adc_counts.fill(800);
  d.run(15000);
  const auto s = d.samples();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].sample()->ewma_q6[0], 0);
  EXPECT_EQ(s[1].sample()->ewma_q6[0], 400 * 64);
  EXPECT_EQ(s[2].sample()->ewma_q6[0], 600 * 64);
  EXPECT_EQ(s[3].sample()->ewma_q6[0], 700 * 64);
}

TEST(FirmwareLogic, SendsBothImusAndReportsAbsentOnes) {
  Device d;
  d.board.imu[0].reading = {{1000, -2000, 16384}, {-1, 2, -3}};
  d.board.imu[1].present = false;
  d.firmware.begin();
  d.run(20000);
  const auto s = d.samples();
  ASSERT_FALSE(s.empty());
  const SamplePayload* p = s.back().sample();
  EXPECT_EQ(p->flags & kSampleImuBaseValid, kSampleImuBaseValid);
  EXPECT_EQ(p->flags & kSampleImuPlatformValid, 0);
  EXPECT_EQ(p->flags & kSampleImuBiasApplied, 0);
  EXPECT_EQ(p->imu[0].accel[2], 16384);
  EXPECT_EQ(p->imu[0].gyro[2], -3);
  EXPECT_EQ(p->imu[1].accel[0], 0);
  const auto st = d.all<StatusPayload>();
  ASSERT_FALSE(st.empty());
  EXPECT_EQ(st.back().flags & kStatusImuBasePresent, kStatusImuBasePresent);
  EXPECT_EQ(st.back().flags & kStatusImuPlatformPresent, 0);
}

TEST(FirmwareLogic, StreamsWithNoImusAtAll) {
  Device d;
  d.board.imu[0].present = false;
  d.board.imu[1].present = false;
  d.firmware.begin();
  d.run(1000000);
  EXPECT_EQ(d.samples().size(), std::size_t{kDefaultRate_hz});
  EXPECT_EQ(d.samples().back().sample()->flags, 0);
  const auto st = d.all<StatusPayload>();
  EXPECT_EQ(st.back().flags & (kStatusImuBasePresent | kStatusImuPlatformPresent), 0);
}

TEST(FirmwareLogic, FindsAnImuPluggedInLaterAtTheNextStatus) {
  Device d;
  d.board.imu[1].present = false;
  d.firmware.begin();
  d.run(500000);
  EXPECT_FALSE(d.firmware.imuPresent(1));
  d.board.imu[1].present = true;
  d.board.imu[1].reading.gyro[0] = 77;
  d.run(600000);
  EXPECT_TRUE(d.firmware.imuPresent(1));
  EXPECT_EQ(d.samples().back().sample()->imu[1].gyro[0], 77);
}

TEST(FirmwareLogic, AnImuThatStopsAnsweringIsFlaggedNotFatal) {
  Device d;
  d.firmware.begin();
  d.run(100000);
  d.board.imu[0].present = false;
  d.run(100000);
  EXPECT_FALSE(d.firmware.imuPresent(0));
  EXPECT_EQ(d.samples().back().sample()->flags & kSampleImuBaseValid, 0);
  EXPECT_EQ(d.decoder.counters().seqGaps, 0u);
}

TEST(FirmwareLogic, CountsDroppedSamples) {
  Device d;
  d.firmware.begin();
  d.firmware.onSampleTicks(3, 1000);
  d.firmware.onSampleTicks(1, 6000);
  EXPECT_EQ(d.firmware.droppedSamples(), 2u);
  d.send(makeCommand(Command::GetStatus, 1));
  d.run(0);
  EXPECT_EQ(d.all<StatusPayload>().back().droppedSamples, 2u);
}

TEST(FirmwareLogic, TransmitOverflowShowsAsSequenceGapsOfTheSameSize) {
  Device d;
  d.firmware.begin();
  d.run(100000);
  d.board.txFreeBytes = 0;
  d.run(50000);  // 10 samples lost
  d.board.txFreeBytes = 4096;
  d.run(100000);
  EXPECT_EQ(d.firmware.txOverflowFrames(), 10u);
  EXPECT_EQ(d.decoder.counters().seqGaps, 1u);
  EXPECT_EQ(d.decoder.counters().framesMissing, 10u);
  d.send(makeCommand(Command::GetStatus, 1));
  d.run(0);
  EXPECT_EQ(d.all<StatusPayload>().back().txOverflowFrames, 10u);
}

TEST(FirmwareLogic, StopsAndStartsStreaming) {
  Device d;
  d.firmware.begin();
  d.send(makeCommand(Command::StopStreaming, 5));
  d.run(100000);
  EXPECT_TRUE(d.samples().empty());
  EXPECT_EQ(d.lastReply().token, 5);
  EXPECT_EQ(d.lastReply().command, Command::StopStreaming);
  EXPECT_EQ(d.lastReply().result, CommandResult::Ok);
  d.send(makeCommand(Command::StartStreaming, 6));
  d.run(100000);
  EXPECT_EQ(d.lastReply().token, 6);
  EXPECT_EQ(d.samples().size(), 20u);
  EXPECT_EQ(d.firmware.droppedSamples(), 0u);  // stopped ticks are not drops
}

TEST(FirmwareLogic, SetsTheRateWithinRange) {
  Device d;
  d.firmware.begin();
  d.send(makeCommand(Command::SetRate, 1, 250));
  d.run(1000);
  EXPECT_EQ(d.lastReply().result, CommandResult::Ok);
  EXPECT_EQ(d.board.rate_hz(), 250);
  d.frames.clear();
  d.run(1000000);
  EXPECT_NEAR(static_cast<double>(d.samples().size()), 250.0, 1.0);
  EXPECT_EQ(d.all<StatusPayload>().back().rate_hz, 250);

  for (const std::uint16_t bad :
       {std::uint16_t{0}, std::uint16_t(kMinRate_hz - 1), std::uint16_t(kMaxRate_hz + 1)}) {
    d.send(makeCommand(Command::SetRate, 2, bad));
    d.run(1000);
    EXPECT_EQ(d.lastReply().result, CommandResult::BadArgument) << bad;
    EXPECT_EQ(d.firmware.rate_hz(), 250);
  }
  d.send(makeCommand(Command::SetFilterAlpha, 3, 0));
  d.run(1000);
  EXPECT_EQ(d.lastReply().result, CommandResult::BadArgument);
}

TEST(FirmwareLogic, AnswersIdentifyWithTheCommandToken) {
  Device d;
  d.firmware.begin();
  d.send(makeCommand(Command::Identify, 200));
  d.run(1000);
  const auto ids = d.all<IdentifyPayload>();
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[1].token, 200);
}

TEST(FirmwareLogic, WritesReadsAndAppliesTheCalibration) {
  Device d;
  d.board.imu[0].reading = {{1000, -32768, 16384}, {0, 32767, -32768}};
  d.firmware.begin();
  d.send(makeWriteCalibration(11, makeCalibration(4711)));
  d.run(1000);
  EXPECT_EQ(d.lastReply().command, Command::WriteCalibration);
  EXPECT_EQ(d.lastReply().result, CommandResult::Ok);
  EXPECT_TRUE(d.firmware.calibrationValid());

  d.send(makeCommand(Command::ReadCalibration, 12));
  d.send(makeCommand(Command::Identify, 13));
  d.run(10000);
  const auto cal = d.all<CalibrationPayload>();
  ASSERT_EQ(cal.size(), 1u);
  EXPECT_EQ(cal[0].token, 12);
  EXPECT_EQ(cal[0].valid, 1);
  CalibrationBlock back{};
  ASSERT_EQ(decodeCalibrationBlock(cal[0].block, &back), CalibrationCheck::Ok);
  EXPECT_EQ(back.deviceSerial, 4711u);
  EXPECT_EQ(back.channel[3].offset_mm, 93.0f);
  EXPECT_EQ(d.all<IdentifyPayload>().back().deviceSerial, 4711u);

  const auto samples = d.samples();
  ASSERT_FALSE(samples.empty());
  const SamplePayload* s = samples.back().sample();
  EXPECT_EQ(s->flags & kSampleImuBiasApplied, kSampleImuBiasApplied);
  EXPECT_EQ(s->imu[0].accel[0], 900);
  EXPECT_EQ(s->imu[0].accel[1], -32568);
  EXPECT_EQ(s->imu[0].accel[2], 16084);
  EXPECT_EQ(s->imu[0].gyro[0], -10);
  EXPECT_EQ(s->imu[0].gyro[1], 32767);   // 32767 + 20 saturates
  EXPECT_EQ(s->imu[0].gyro[2], -32768);  // −32768 − 30 saturates
}

TEST(FirmwareLogic, KeepsTheCalibrationAcrossReboots) {
  HostBoard board;
  {
    Firmware fw(board);
    fw.begin();
    CommandPayload c = makeWriteCalibration(1, makeCalibration(99));
    const auto bytes = encodeCommand(c);
    board.rx.insert(board.rx.end(), bytes.begin(), bytes.end());
    board.run(fw, 1000);
    EXPECT_TRUE(fw.calibrationValid());
  }
  Firmware again(board);
  again.begin();
  EXPECT_TRUE(again.calibrationValid());
}

TEST(FirmwareLogic, RejectsACalibrationWithABadChecksumAndKeepsTheOldOne) {
  Device d;
  d.firmware.begin();
  CommandPayload c = makeWriteCalibration(1, makeCalibration(5));
  c.calibration[20] ^= 0x40;
  d.send(c);
  d.run(1000);
  EXPECT_EQ(d.lastReply().result, CommandResult::BadCalibration);
  EXPECT_FALSE(d.firmware.calibrationValid());
  EXPECT_EQ(d.board.eeprom[kEepromCalibrationAddress], 0xFF);
}

TEST(FirmwareLogic, CountsBadCommandFramesAndRepliesToUnknownOnes) {
  Device d;
  d.firmware.begin();
  auto bytes = encodeCommand(makeCommand(Command::StopStreaming, 1));
  bytes[1] ^= 0x04;  // the command byte: CRC now wrong, no reply, counted
  ASSERT_NE(bytes[1], 0);
  d.board.rx.insert(d.board.rx.end(), bytes.begin(), bytes.end());
  std::uint8_t buf[16] = {0x55, 33};
  const auto unknown = sealPayload(buf, 2);
  d.board.rx.insert(d.board.rx.end(), unknown.begin(), unknown.end());
  const std::uint8_t garbage[] = {1, 2, 3, 0};
  d.board.rx.insert(d.board.rx.end(), std::begin(garbage), std::end(garbage));
  d.run(1000);
  EXPECT_TRUE(d.firmware.streaming());
  EXPECT_EQ(d.firmware.rxBadFrames(), 3u);
  EXPECT_EQ(d.lastReply().token, 33);
  EXPECT_EQ(d.lastReply().result, CommandResult::UnknownCommand);
}

TEST(FirmwareLogic, ReportsTheBatteryWhenWired) {
  Device d;
  d.board.battery_mV = 7400;
  d.firmware.begin();
  d.run(0);
  const auto st = d.all<StatusPayload>();
  ASSERT_FALSE(st.empty());
  EXPECT_EQ(st[0].battery_mV, 7400);
  EXPECT_EQ(st[0].flags & kStatusBatteryWired, kStatusBatteryWired);
}
