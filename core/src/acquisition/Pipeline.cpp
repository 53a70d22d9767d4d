#include "turmell/acquisition/Pipeline.h"

#include <algorithm>

#include "turmell/device/PoseEstimator.h"
#include "turmell/device/Trilateration.h"

namespace turmell::acquisition {

struct Pipeline::Solvers {
  Solvers(const device::DeviceProfile& profile, double tangentTolerance_mm)
      : analytic(profile, device::TrilaterationOptions{tangentTolerance_mm, true}),
        leastSquares(profile) {}
  device::AnalyticTrilateration analytic;
  device::PoseEstimator leastSquares;
};

Pipeline::Pipeline(const device::DeviceProfile& profile, PipelineOptions options)
    : m_profile(profile),
      m_options(options),
      m_solvers(std::make_unique<Solvers>(m_profile, options.tangentTolerance_mm)),
      m_hostFilter(options.hostAlpha) {}

Pipeline::~Pipeline() = default;

const PipelineCounters& Pipeline::counters() const {
  m_counters.decoder = m_decoder.counters();
  return m_counters;
}

void Pipeline::resetHistory() {
  m_hostFilter.reset();
  m_haveLastPose = false;
}

void Pipeline::feed(std::span<const std::uint8_t> bytes, qint64 hostTime_us, PipelineOutput& out) {
  m_frames.clear();
  const std::uint64_t fedBefore = m_decoder.counters().bytesTotal;
  m_decoder.feed(bytes, m_frames);
  if (!m_options.keepRawFrames) {
    for (const auto& f : m_frames) process(f, {}, hostTime_us, out);
    return;
  }
  // Frames may start in earlier feeds: look them up in the kept tail followed by `bytes`.
  const std::uint64_t base = fedBefore - m_tail.size();
  m_tail.insert(m_tail.end(), bytes.begin(), bytes.end());
  for (const auto& f : m_frames) {
    std::span<const std::uint8_t> wire;
    if (f.streamOffset >= base && f.streamOffset - base + f.wireBytes <= m_tail.size()) {
      wire = std::span<const std::uint8_t>(m_tail).subspan(f.streamOffset - base, f.wireBytes);
    }
    process(f, wire, hostTime_us, out);
  }
  const std::size_t keep = std::min(m_decoder.pendingBytes(), protocol::kMaxWireBytes);
  m_tail.erase(m_tail.begin(), m_tail.end() - static_cast<std::ptrdiff_t>(keep));
}

void Pipeline::finish(PipelineOutput& out) {
  m_frames.clear();
  m_decoder.finish(m_frames);
  m_tail.clear();
  (void)out;
}

void Pipeline::process(const protocol::DecodedFrame& f, std::span<const std::uint8_t> wire,
                       qint64 hostTime_us, PipelineOutput& out) {
  if (!f.ok()) return;
  if (f.newBoot) {
    resetHistory();
    m_frameBase = f.header.sequence;
  } else {
    m_frameBase += static_cast<std::uint16_t>(f.header.sequence - m_lastSequence);
  }
  m_lastSequence = f.header.sequence;
  const protocol::SamplePayload* p = f.sample();
  if (p == nullptr) {
    out.otherFrames.push_back(f);
    return;
  }

  Sample s;
  s.hostTime_us = hostTime_us;
  s.bootId = f.header.bootId;
  s.sequence = f.header.sequence;
  s.frameNumber = m_frameBase;
  s.deviceTime_us = f.deviceTime_us;
  s.flags = p->flags;
  device::WireCounts raw{};
  for (int c = 0; c < device::kSensorCount; ++c) {
    s.rawCounts[static_cast<std::size_t>(c)] = p->raw_counts[c];
    raw[static_cast<std::size_t>(c)] = p->raw_counts[c];
  }
  switch (m_options.counts) {
    case CountsSource::DeviceEwma:
      for (int c = 0; c < device::kSensorCount; ++c) {
        s.counts[static_cast<std::size_t>(c)] = protocol::ewmaCounts(p->ewma_q6[c]);
      }
      break;
    case CountsSource::HostEwma:
      s.counts = m_hostFilter.update(raw);
      break;
    case CountsSource::Raw:
      s.counts = raw;
      break;
  }
  s.lengths_mm = m_profile.lengthsFromCounts(s.counts);
  for (int i = 0; i < 2; ++i) {
    for (int a = 0; a < 3; ++a) {
      s.accel_g[static_cast<std::size_t>(i)][a] = protocol::accel_g(p->imu[i].accel[a]);
      s.gyro_dps[static_cast<std::size_t>(i)][a] = protocol::gyro_dps(p->imu[i].gyro[a]);
    }
  }
  for (int k = 0; k < device::kSensorCount; ++k) {
    const device::Sensor& sensor = m_profile.sensors[static_cast<std::size_t>(k)];
    const double l = s.lengths_mm[static_cast<std::size_t>(k)];
    if (l < sensor.minLength_mm || l > sensor.maxLength_mm) {
      ++m_counters.lengthsOutOfRange;
      break;
    }
  }
  solve(s);
  if (!wire.empty()) s.rawFrame.assign(wire.begin(), wire.end());
  ++m_counters.samples;
  out.samples.push_back(std::move(s));
}

void Pipeline::solve(Sample& s) {
  switch (m_options.pose) {
    case PoseMethod::None:
      return;
    case PoseMethod::Analytic: {
      const device::TrilaterationResult r = m_solvers->analytic.solve(s.lengths_mm);
      s.poseStatus = device::statusWord(r.status);
      s.poseOk = r.ok();
      if (s.poseOk) {
        s.vertices_base = r.vertices_base;
        s.T_base_platform = device::bestRigidPose(m_profile, r.vertices_base);
        s.fit_mm = r.sideMismatch_mm;
      }
      break;
    }
    case PoseMethod::LeastSquares: {
      device::PoseOptions o;
      if (m_haveLastPose) o.initialGuess = m_lastPose;
      const device::PoseEstimate e = m_solvers->leastSquares.estimate(s.lengths_mm, o);
      s.poseStatus = device::statusWord(e.status);
      s.poseOk = e.ok();
      if (s.poseOk) {
        s.vertices_base = e.vertices_base;
        s.T_base_platform = e.T_base_platform;
        s.fit_mm = e.rms_mm;
        m_lastPose = e.T_base_platform;
        m_haveLastPose = true;
      }
      break;
    }
  }
  if (s.poseOk) {
    ++m_counters.posesSolved;
  } else {
    ++m_counters.posesFailed;
  }
}

}  // namespace turmell::acquisition
