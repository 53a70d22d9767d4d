#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "turmell/protocol/Decoder.h"
#include "turmell/protocol/Encoder.h"

// Builds device byte streams for the decoder tests with the host encoder.
namespace turmell::protocol::test {

using Bytes = std::vector<std::uint8_t>;

inline SamplePayload makeSample(std::uint32_t time_us, std::uint32_t seed) {
  std::mt19937 rng(seed);
  SamplePayload s{};
  s.deviceTime_us = time_us;
  s.flags = kSampleImuBaseValid | kSampleImuPlatformValid;
  for (int c = 0; c < kChannelCount; ++c) {
    s.raw_counts[c] = static_cast<std::uint16_t>(rng() % 1024);
    s.ewma_q6[c] = static_cast<std::uint16_t>(rng() % 65536);
  }
  for (auto& imu : s.imu) {
    for (int a = 0; a < 3; ++a) {
      imu.accel[a] = static_cast<std::int16_t>(rng() % 65536 - 32768);
      imu.gyro[a] = static_cast<std::int16_t>(rng() % 65536 - 32768);
    }
  }
  return s;
}

inline StatusPayload makeStatus(std::uint32_t uptime_ms) {
  StatusPayload s{};
  s.uptime_ms = uptime_ms;
  s.txOverflowFrames = 3;
  s.droppedSamples = 1;
  s.rxBadFrames = 2;
  s.battery_mV = kBatteryNotWired_mV;
  s.rate_hz = kDefaultRate_hz;
  s.alpha_q8 = kDefaultAlphaQ8;
  s.maxSampleTime_us = 1234;
  s.flags = kStatusStreaming | kStatusImuBasePresent;
  return s;
}

inline void append(Bytes& to, const Bytes& from) { to.insert(to.end(), from.begin(), from.end()); }

inline Bytes sampleFrame(std::uint16_t bootId, std::uint16_t seq, std::uint32_t time_us = 0) {
  return encodeFrame(bootId, seq, makeSample(time_us, seq + 65536u * bootId));
}

// Everything a decoded frame carries, as text, to compare decodings of the same input.
inline std::string describe(const DecodedFrame& f) {
  std::string s = std::to_string(static_cast<int>(f.status)) + " @" +
                  std::to_string(f.streamOffset) + " +" + std::to_string(f.wireBytes);
  if (!f.ok()) return s;
  s += " boot " + std::to_string(f.header.bootId) + " seq " + std::to_string(f.header.sequence) +
       " miss " + std::to_string(f.missingBefore) + (f.newBoot ? " new" : "") + " t " +
       std::to_string(f.deviceTime_us) + " body";
  const Bytes body = std::visit(
      [&](const auto& p) -> Bytes {
        if constexpr (std::is_same_v<std::decay_t<decltype(p)>, std::monostate>) {
          return {};
        } else {
          return encodeFrame(f.header.bootId, f.header.sequence, p);
        }
      },
      f.body);
  for (const auto b : body) s += " " + std::to_string(b);
  return s;
}

inline std::vector<std::string> describe(const std::vector<DecodedFrame>& frames) {
  std::vector<std::string> out;
  for (const auto& f : frames) out.push_back(describe(f));
  return out;
}

}  // namespace turmell::protocol::test
