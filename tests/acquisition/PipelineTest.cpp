#include "turmell/acquisition/Pipeline.h"

#include <gtest/gtest.h>

#include "AcquisitionTestUtil.h"
#include "turmell/acquisition/SimulatedDevice.h"

namespace turmell::acquisition {
namespace {

using test::Bytes;

PipelineOutput runAll(Pipeline& p, const Bytes& bytes, std::size_t chunk = 4096) {
  PipelineOutput out;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    const std::size_t n = std::min(chunk, bytes.size() - at);
    p.feed(std::span<const std::uint8_t>(bytes).subspan(at, n), static_cast<qint64>(at), out);
  }
  p.finish(out);
  return out;
}

// The largest vertex error of the solved samples against the simulator's truth, mm (of vertex
// `only` when given).
double worstVertexError(const PipelineOutput& out, const SimulatedRecording& r,
                        const SimulatedDevice& geometry, char only = 0) {
  double worst = 0.0;
  std::size_t k = 0;
  for (const Sample& s : out.samples) {
    while (k < r.truth.size() && r.truth[k].sequence != s.sequence) ++k;
    if (k == r.truth.size() || !s.poseOk) continue;
    const auto truth =
        geometry.options().profile.verticesAt(geometry.T_base_platform(r.truth[k].angles));
    const double e[3] = {(s.vertices_base.A - truth.A).norm(), (s.vertices_base.B - truth.B).norm(),
                         (s.vertices_base.C - truth.C).norm()};
    for (int v = 0; v < 3; ++v) {
      if (only == 0 || only == 'A' + v) worst = std::max(worst, e[v]);
    }
  }
  return worst;
}

TEST(Pipeline, TurnsEverySimulatedSampleIntoAPoseNearTheTruth) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  o.wireNoise_mm = 0.0;
  o.alpha_q8 = 256;  // no device filtering: each pose belongs to its own sample
  const SimulatedRecording r = simulateRecording(o, 6.0);
  const SimulatedDevice geometry(o);
  Pipeline p(o.profile);
  const PipelineOutput out = runAll(p, r.bytes);
  ASSERT_EQ(out.samples.size(), r.truth.size());
  EXPECT_EQ(p.counters().posesSolved, r.truth.size());
  EXPECT_EQ(p.counters().posesFailed, 0u);
  // ADC quantisation only (0.23 mm of wire per half count), amplified by the geometry: little
  // for the apex A (three wires), strongly for C (two wires and the platform side; see
  // docs/device-link.md).
  EXPECT_LT(worstVertexError(out, r, geometry, 'A'), 2.0);
  EXPECT_LT(worstVertexError(out, r, geometry), 30.0);
  EXPECT_EQ(out.otherFrames.size(), 2u + 1u + 7u);  // identify ×2, reply, status ×7
}

TEST(Pipeline, LeastSquaresPosesUseAllWiresAndBeatTheAnalyticWorstCase) {
  SimulatorOptions o;
  o.trial = TrialKind::Session;
  o.wireNoise_mm = 0.0;
  o.alpha_q8 = 256;
  const SimulatedRecording r = simulateRecording(o, 8.0);
  const SimulatedDevice geometry(o);
  Pipeline analytic(o.profile);
  PipelineOptions lsqOptions;
  lsqOptions.pose = PoseMethod::LeastSquares;
  Pipeline lsq(o.profile, lsqOptions);
  const PipelineOutput a = runAll(analytic, r.bytes);
  const PipelineOutput l = runAll(lsq, r.bytes);
  EXPECT_EQ(lsq.counters().posesFailed, 0u);
  EXPECT_LT(worstVertexError(l, r, geometry), worstVertexError(a, r, geometry));
  EXPECT_LT(worstVertexError(l, r, geometry), 5.0);
}

TEST(Pipeline, GivesTheSameSamplesWhateverTheChunking) {
  SimulatorOptions o;
  o.trial = TrialKind::Inversion;
  o.faults.corruptProbability = 0.02;
  const Bytes bytes = simulateRecording(o, 2.0).bytes;
  Pipeline whole(o.profile);
  const PipelineOutput reference = runAll(whole, bytes, bytes.size());
  for (std::size_t chunk : {1u, 7u, 64u, 1000u}) {
    Pipeline p(o.profile);
    const PipelineOutput out = runAll(p, bytes, chunk);
    ASSERT_EQ(out.samples.size(), reference.samples.size()) << chunk;
    for (std::size_t i = 0; i < out.samples.size(); ++i) {
      ASSERT_EQ(out.samples[i].sequence, reference.samples[i].sequence);
      ASSERT_EQ(out.samples[i].lengths_mm, reference.samples[i].lengths_mm);
      ASSERT_EQ(out.samples[i].poseOk, reference.samples[i].poseOk);
    }
    EXPECT_EQ(p.counters(), whole.counters()) << chunk;
  }
}

TEST(Pipeline, CountersAddUpUnderFaults) {
  SimulatorOptions o;
  o.trial = TrialKind::Session;
  o.faults.dropProbability = 0.03;
  o.faults.corruptProbability = 0.03;
  const SimulatedRecording r = simulateRecording(o, 10.0, 4.0, 0.5);
  Pipeline p(o.profile);
  const PipelineOutput out = runAll(p, r.bytes, 333);
  protocol::DecoderCounters expected;
  protocol::decodeAll(r.bytes, &expected);
  const PipelineCounters& c = p.counters();
  EXPECT_EQ(c.decoder, expected);
  EXPECT_EQ(c.samples, expected.samples);
  EXPECT_EQ(c.samples, out.samples.size());
  EXPECT_EQ(c.posesSolved + c.posesFailed, c.samples);
  EXPECT_GT(c.decoder.framesBad(), 0u);
  EXPECT_GT(c.decoder.seqGaps, 0u);
  EXPECT_EQ(c.decoder.reboots, 1u);
  // Frame numbers increase within a boot, with the gaps the decoder saw.
  for (std::size_t i = 1; i < out.samples.size(); ++i) {
    if (out.samples[i].bootId != out.samples[i - 1].bootId) continue;
    EXPECT_GT(out.samples[i].frameNumber, out.samples[i - 1].frameNumber);
  }
}

TEST(Pipeline, KeepsEachSampleFrameExactBytes) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  const Bytes bytes = simulateRecording(o, 1.0).bytes;
  PipelineOptions po;
  po.keepRawFrames = true;
  po.pose = PoseMethod::None;
  Pipeline p(o.profile, po);
  const PipelineOutput out = runAll(p, bytes, 13);
  ASSERT_FALSE(out.samples.empty());
  for (const Sample& s : out.samples) {
    ASSERT_EQ(s.rawFrame.size(), protocol::kSamplePayloadBytes + protocol::kCrcBytes + 2);
    const auto again = protocol::decodeAll(s.rawFrame);
    ASSERT_EQ(again.size(), 1u);
    ASSERT_TRUE(again[0].ok());
    EXPECT_EQ(again[0].header.sequence, s.sequence);
    EXPECT_STREQ(s.poseStatus, "not_computed");
  }
}

TEST(Pipeline, HostFilterAndRawCountsAreSelectable) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  const Bytes bytes = simulateRecording(o, 3.0).bytes;
  PipelineOptions raw;
  raw.counts = CountsSource::Raw;
  PipelineOptions host;
  host.counts = CountsSource::HostEwma;
  host.hostAlpha = o.alpha_q8 / 256.0;
  Pipeline pr(o.profile, raw), ph(o.profile, host), pd(o.profile);
  const auto r = runAll(pr, bytes), h = runAll(ph, bytes), d = runAll(pd, bytes);
  ASSERT_EQ(r.samples.size(), d.samples.size());
  double hostVsDevice = 0.0, rawVsDevice = 0.0;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    for (int c = 0; c < device::kSensorCount; ++c) {
      EXPECT_EQ(r.samples[i].counts[c], r.samples[i].rawCounts[c]);
      hostVsDevice =
          std::max(hostVsDevice, std::abs(h.samples[i].counts[c] - d.samples[i].counts[c]));
      rawVsDevice =
          std::max(rawVsDevice, std::abs(r.samples[i].counts[c] - d.samples[i].counts[c]));
    }
  }
  // The host filter with the device's α reproduces the device's filter (to its resolution).
  EXPECT_LT(hostVsDevice, 0.1);
  EXPECT_GT(rawVsDevice, hostVsDevice);
}

TEST(Pipeline, SurvivesGarbageAndCountsIt) {
  Bytes garbage(5000);
  std::mt19937 rng(3);
  for (auto& b : garbage) b = static_cast<std::uint8_t>(rng());
  Pipeline p(device::defaultDeviceProfile());
  const PipelineOutput out = runAll(p, garbage, 100);
  EXPECT_TRUE(out.samples.empty());
  EXPECT_EQ(p.counters().decoder.bytesSkipped, garbage.size());
  EXPECT_EQ(p.counters().decoder.framesOk, 0u);
}

}  // namespace
}  // namespace turmell::acquisition
