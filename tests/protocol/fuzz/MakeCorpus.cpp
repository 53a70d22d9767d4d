// Writes the seed corpus of the decoder fuzzer (tests/data/protocol/corpus/seed-*): streams the
// host encoder builds, as the firmware sends them. Run by hand: MakeCorpus <directory>.
#include <cstdio>
#include <string>
#include <vector>

#include "turmell/protocol/Encoder.h"

using namespace turmell::protocol;
using Bytes = std::vector<std::uint8_t>;

namespace {

void write(const std::string& dir, const std::string& name, const Bytes& b) {
  const std::string path = dir + "/seed-" + name;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fwrite(b.data(), 1, b.size(), f);
  std::fclose(f);
}

void add(Bytes& to, const Bytes& from) { to.insert(to.end(), from.begin(), from.end()); }

SamplePayload sample(std::uint32_t t, int k) {
  SamplePayload s{};
  s.deviceTime_us = t;
  s.flags = kSampleImuBaseValid;
  for (int c = 0; c < kChannelCount; ++c) {
    s.raw_counts[c] = static_cast<std::uint16_t>((k * 37 + c * 100) % 1024);
    s.ewma_q6[c] = static_cast<std::uint16_t>(s.raw_counts[c] * 64);
  }
  s.imu[0].accel[2] = 16384;
  s.imu[0].gyro[0] = static_cast<std::int16_t>(k);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  Bytes boot = {0};
  add(boot, encodeFrame(1, 0, IdentifyPayload{0, kProtocolVersion, {0, 1, 0}, 0, 7, 2, 10, 1000}));
  StatusPayload st{};
  st.battery_mV = kBatteryNotWired_mV;
  st.rate_hz = kDefaultRate_hz;
  st.alpha_q8 = kDefaultAlphaQ8;
  st.flags = kStatusStreaming;
  add(boot, encodeFrame(1, 1, st));
  write(dir, "boot", boot);

  Bytes stream;
  for (int k = 0; k < 8; ++k) {
    add(stream, encodeFrame(1, static_cast<std::uint16_t>(65532 + k), sample(5000u * k, k)));
  }
  write(dir, "samples-wrap", stream);

  CalibrationPayload cal{};
  cal.token = 3;
  cal.valid = 1;
  CalibrationBlock block{};
  block.deviceSerial = 1234;
  encodeCalibrationBlock(block, cal.block);
  Bytes replies = encodeFrame(2, 5, cal);
  add(replies, encodeFrame(2, 6, ReplyPayload{4, Command::SetRate, CommandResult::Ok}));
  write(dir, "replies", replies);

  Bytes commands = encodeCommand(makeCommand(Command::SetRate, 1, 400));
  add(commands, encodeCommand(makeWriteCalibration(2, block)));
  add(commands, encodeCommand(makeCommand(Command::Identify, 3)));
  write(dir, "commands", commands);

  Bytes messy(stream.begin() + 30, stream.end());
  messy[40] ^= 0x20;
  messy.insert(messy.begin() + 100, {0x00, 0x00, 0x13, 0x37});
  add(messy, encodeFrame(3, 0, sample(1, 1)));
  messy.resize(messy.size() - 5);
  write(dir, "messy", messy);
  return 0;
}
