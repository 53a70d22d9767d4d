// The real firmware image (turmell-firmware.elf) on simavr, its UART bytes decoded by the core
// decoder. Catches what the host build of the firmware logic cannot: the AVR compiler, the
// Arduino core, timer and UART set-up, interrupts, the I²C driver with no IMU on the bus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "Firmware.h"
#include "HostBoard.h"
#include "SimavrDevice.h"
#include "turmell/protocol/Decoder.h"
#include "turmell/protocol/Encoder.h"

using namespace turmell::protocol;
using turmell::test::SimavrDevice;
using Bytes = std::vector<std::uint8_t>;

namespace {

struct Session {
  SimavrDevice device{TURMELL_FIRMWARE_ELF};
  Decoder decoder;
  std::vector<DecodedFrame> frames;

  void run(double ms) {
    ASSERT_TRUE(device.run(ms));
    decoder.feed(device.takeOutput(), frames);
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
};

// The ADC's ideal transfer: floor(V · 1024 / Vref).
std::uint16_t idealCounts(std::uint32_t mV) {
  return static_cast<std::uint16_t>(std::min<std::uint32_t>(mV * 1024 / 5000, 1023));
}

const std::uint32_t kChannel_mV[kChannelCount] = {250, 1000, 1750, 2500, 3250, 4000, 4794};

}  // namespace

TEST(FirmwareSimavr, BootsAnnouncesItselfAndStreamsAtTwoHundredHertz) {
  Session s;
  ASSERT_TRUE(s.device.ok()) << "cannot load " << TURMELL_FIRMWARE_ELF;
  for (int c = 0; c < kChannelCount; ++c) s.device.setAdc_mV(c, kChannel_mV[c]);
  s.run(1100);

  EXPECT_EQ(s.decoder.counters().framesBad(), 0u);
  EXPECT_EQ(s.decoder.counters().seqGaps, 0u);
  ASSERT_FALSE(s.frames.empty());
  const IdentifyPayload* id = s.frames.front().identify();
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->protocolVersion, kProtocolVersion);
  EXPECT_EQ(id->channelCount, kChannelCount);
  EXPECT_EQ(s.frames.front().header.sequence, 0);

  const auto samples = s.samples();
  // 1100 ms of device time at 200 Hz, less the start-up before the timer runs.
  EXPECT_GE(samples.size(), 215u);
  EXPECT_LE(samples.size(), 220u);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double dt = double(samples[i].deviceTime_us - samples[i - 1].deviceTime_us);
    ASSERT_NEAR(dt, 5000.0, 8.0) << i;  // Timer1 period; micros() has 4 µs steps
  }
  const SamplePayload* last = samples.back().sample();
  for (int c = 0; c < kChannelCount; ++c) {
    EXPECT_NEAR(last->raw_counts[c], idealCounts(kChannel_mV[c]), 1) << c;
    EXPECT_NEAR(ewmaCounts(last->ewma_q6[c]), last->raw_counts[c], 1.0) << c;
  }
}

TEST(FirmwareSimavr, ReportsAbsentImusInStatusAndSamples) {
  Session s;
  ASSERT_TRUE(s.device.ok());
  s.run(1100);
  const auto status = s.all<StatusPayload>();
  ASSERT_GE(status.size(), 2u);  // at boot and one second later
  const StatusPayload& st = status.back();
  EXPECT_EQ(st.flags & (kStatusImuBasePresent | kStatusImuPlatformPresent), 0);
  EXPECT_EQ(st.flags & kStatusStreaming, kStatusStreaming);
  EXPECT_EQ(st.rate_hz, kDefaultRate_hz);
  EXPECT_EQ(st.battery_mV, kBatteryNotWired_mV);
  EXPECT_EQ(st.droppedSamples, 0u);
  EXPECT_EQ(st.txOverflowFrames, 0u);
  EXPECT_GT(st.maxSampleTime_us, 0);
  EXPECT_LT(st.maxSampleTime_us, 5000);
  const auto samples = s.samples();
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.back().sample()->flags & (kSampleImuBaseValid | kSampleImuPlatformValid), 0);
  std::printf("sample processing time without IMUs: %u us (status after 1 s)\n",
              unsigned(st.maxSampleTime_us));
}

TEST(FirmwareSimavr, FollowsCommandsFromTheHost) {
  Session s;
  ASSERT_TRUE(s.device.ok());
  s.run(50);
  s.device.send(encodeCommand(makeCommand(Command::SetRate, 7, 250)));
  s.device.send(encodeCommand(makeCommand(Command::Identify, 8)));
  s.run(20);
  const auto replies = s.all<ReplyPayload>();
  ASSERT_FALSE(replies.empty());
  EXPECT_EQ(replies.front().token, 7);
  EXPECT_EQ(replies.front().result, CommandResult::Ok);
  ASSERT_FALSE(s.all<IdentifyPayload>().empty());
  EXPECT_EQ(s.all<IdentifyPayload>().back().token, 8);
  s.frames.clear();
  s.run(200);
  const auto samples = s.samples();
  ASSERT_GE(samples.size(), 49u);
  EXPECT_NEAR(double(samples[5].deviceTime_us - samples[4].deviceTime_us), 4000.0, 8.0);

  s.device.send(encodeCommand(makeCommand(Command::StopStreaming, 9)));
  s.run(20);
  s.frames.clear();
  s.run(100);
  EXPECT_TRUE(s.samples().empty());
  EXPECT_EQ(s.decoder.counters().framesBad(), 0u);
}

TEST(FirmwareSimavr, StoresTheCalibrationInEeprom) {
  Session s;
  ASSERT_TRUE(s.device.ok());
  s.run(20);
  CalibrationBlock c{};
  c.deviceSerial = 31337;
  for (int i = 0; i < kChannelCount; ++i) c.channel[i] = {100.0f + i, 2.0f, 0.0f};
  s.device.send(encodeCommand(makeWriteCalibration(1, c)));
  s.run(300);  // EEPROM writes take 3.4 ms a byte
  s.device.send(encodeCommand(makeCommand(Command::Identify, 2)));
  s.device.send(encodeCommand(makeCommand(Command::ReadCalibration, 3)));
  s.run(50);
  const auto replies = s.all<ReplyPayload>();
  ASSERT_FALSE(replies.empty());
  EXPECT_EQ(replies.front().result, CommandResult::Ok);
  const auto ids = s.all<IdentifyPayload>();
  ASSERT_GE(ids.size(), 2u);
  EXPECT_EQ(ids.back().deviceSerial, 31337u);
  const auto cal = s.all<CalibrationPayload>();
  ASSERT_EQ(cal.size(), 1u);
  CalibrationBlock back{};
  EXPECT_EQ(decodeCalibrationBlock(cal[0].block, &back), CalibrationCheck::Ok);
  EXPECT_EQ(back.channel[6].offset_mm, 106.0f);
}

// The highest rate the protocol allows is sustained by the image on this simulated hardware
// (no IMUs): the dropped-sample counter stays at zero. Prints the timing for the docs.
TEST(FirmwareSimavr, SustainsTheMaximumRateWithoutImus) {
  Session s;
  ASSERT_TRUE(s.device.ok());
  s.run(20);
  s.device.send(encodeCommand(makeCommand(Command::SetRate, 1, kMaxRate_hz)));
  s.run(1100);
  s.device.send(encodeCommand(makeCommand(Command::GetStatus, 2)));
  s.run(20);
  const auto status = s.all<StatusPayload>();
  ASSERT_FALSE(status.empty());
  const StatusPayload& st = status.back();
  EXPECT_EQ(st.rate_hz, kMaxRate_hz);
  std::printf("at %u Hz: dropped %u, tx overflow %u, max sample time %u us\n", unsigned(st.rate_hz),
              unsigned(st.droppedSamples), unsigned(st.txOverflowFrames),
              unsigned(st.maxSampleTime_us));
  EXPECT_EQ(st.droppedSamples, 0u);
  EXPECT_EQ(st.txOverflowFrames, 0u);
  EXPECT_EQ(s.decoder.counters().seqGaps, 0u);
}

// The host build of the firmware logic (what a simulated device runs) sends the same frames as
// the image: the boot announcement byte for byte, and samples equal in everything but the
// device clock's start-up offset and its 4 µs steps.
TEST(FirmwareSimavr, HostBuildOfTheLogicSendsTheSameFramesAsTheImage) {
  Session image;
  ASSERT_TRUE(image.device.ok());
  turmell::firmware::HostBoard board;
  turmell::firmware::Firmware logic(board);
  board.imu[0].present = false;
  board.imu[1].present = false;
  for (int c = 0; c < kChannelCount; ++c) {
    image.device.setAdc_mV(c, static_cast<std::uint32_t>(200 + 650 * c));
  }
  image.run(120);
  ASSERT_FALSE(image.samples().empty());
  // The same conversions as simavr's ADC model made (its rounding is not the firmware's).
  for (int c = 0; c < kChannelCount; ++c) {
    board.adc_counts[c] = image.samples().front().sample()->raw_counts[c];
  }
  logic.begin();
  board.run(logic, 120000);
  Decoder hostDecoder;
  std::vector<DecodedFrame> host;
  hostDecoder.feed(board.tx, host);

  ASSERT_GE(image.frames.size(), 20u);
  ASSERT_GE(host.size(), 20u);
  // Identify: identical bytes (same first bytes on the wire: 0x00, then the frame).
  const Bytes imageIdentify = encodeFrame(0, 0, *image.frames[0].identify());
  ASSERT_NE(host[0].identify(), nullptr);
  EXPECT_EQ(encodeFrame(0, 0, *host[0].identify()), imageIdentify);
  EXPECT_TRUE(std::equal(imageIdentify.begin(), imageIdentify.end(), board.tx.begin() + 1));

  const auto imageSamples = image.samples();
  std::vector<DecodedFrame> hostSamples;
  for (const auto& f : host) {
    if (f.sample()) hostSamples.push_back(f);
  }
  const std::size_t n = std::min(imageSamples.size(), hostSamples.size());
  ASSERT_GE(n, 20u);
  for (std::size_t i = 0; i < n; ++i) {
    SamplePayload a = *imageSamples[i].sample();
    SamplePayload b = *hostSamples[i].sample();
    EXPECT_EQ(imageSamples[i].header.sequence, hostSamples[i].header.sequence);
    // The image starts its timer after the Arduino core's start-up: compare the clocks from
    // the first sample on.
    const double imageTime = double(imageSamples[i].deviceTime_us - imageSamples[0].deviceTime_us);
    const double hostTime = double(hostSamples[i].deviceTime_us - hostSamples[0].deviceTime_us);
    EXPECT_NEAR(imageTime, hostTime, 8.0) << i;
    a.deviceTime_us = b.deviceTime_us = 0;
    EXPECT_EQ(encodeFrame(0, 0, a), encodeFrame(0, 0, b)) << "sample " << i;
  }
}
