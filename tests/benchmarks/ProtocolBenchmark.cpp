// Decoder throughput and per-frame latency, and the host encoder (what a simulator pays).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "turmell/protocol/Decoder.h"
#include "turmell/protocol/Encoder.h"

using namespace turmell::protocol;

namespace {

SamplePayload sample(std::uint32_t k) {
  SamplePayload s{};
  s.deviceTime_us = 5000u * k;
  s.flags = kSampleImuBaseValid | kSampleImuPlatformValid;
  for (int c = 0; c < kChannelCount; ++c) {
    s.raw_counts[c] = static_cast<std::uint16_t>((k * 13 + c * 97) % 1024);
    s.ewma_q6[c] = static_cast<std::uint16_t>(s.raw_counts[c] * 64);
  }
  for (auto& imu : s.imu) {
    for (int a = 0; a < 3; ++a) {
      imu.accel[a] = static_cast<std::int16_t>(k * 7 + a);
      imu.gyro[a] = static_cast<std::int16_t>(k * 3 - a);
    }
  }
  return s;
}

std::vector<std::uint8_t> stream(int frames) {
  std::vector<std::uint8_t> s;
  for (int k = 0; k < frames; ++k) {
    const auto f = encodeFrame(1, static_cast<std::uint16_t>(k), sample(k));
    s.insert(s.end(), f.begin(), f.end());
  }
  return s;
}

// Sample frames decoded per second, fed in 4 KiB chunks as a serial port delivers them.
void BM_DecodeSampleStream(benchmark::State& state) {
  const auto bytes = stream(10000);
  std::vector<DecodedFrame> frames;
  frames.reserve(10000);
  for (auto _ : state) {
    Decoder d;
    frames.clear();
    for (std::size_t at = 0; at < bytes.size(); at += 4096) {
      d.feed(std::span(bytes).subspan(at, std::min<std::size_t>(4096, bytes.size() - at)), frames);
    }
    benchmark::DoNotOptimize(frames.data());
  }
  state.SetItemsProcessed(state.iterations() * 10000);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_DecodeSampleStream);

// One frame's bytes in, its decoded sample out: the decoder's share of the latency from the
// last byte of a frame to its pose.
void BM_DecodeOneFrame(benchmark::State& state) {
  const auto bytes = encodeFrame(1, 1, sample(1));
  Decoder d;
  std::vector<DecodedFrame> frames;
  frames.reserve(4);
  for (auto _ : state) {
    frames.clear();
    d.feed(bytes, frames);
    benchmark::DoNotOptimize(frames.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeOneFrame);

void BM_EncodeSampleFrame(benchmark::State& state) {
  std::uint16_t seq = 0;
  const SamplePayload s = sample(3);
  for (auto _ : state) benchmark::DoNotOptimize(encodeFrame(1, seq++, s));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EncodeSampleFrame);

}  // namespace

BENCHMARK_MAIN();
