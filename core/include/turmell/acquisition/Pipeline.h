#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QtGlobal>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "turmell/device/DeviceProfile.h"
#include "turmell/device/Ewma.h"
#include "turmell/kinematics/AnkleModel.h"
#include "turmell/protocol/Decoder.h"

// The host side of the data path, without I/O or Qt events: bytes → frames (protocol decoder) →
// EWMA'd counts → wire lengths (eq. 41) → platform pose (trilateration) → samples for capture
// and display, with counters at every stage. Base frame, mm, degrees.
namespace turmell::acquisition {

enum class CountsSource {
  DeviceEwma,  // the firmware's EWMA (ewma_q6 / 64), as the paper's device sends it
  HostEwma,    // the host's own EWMA over the raw counts (device::Ewma, hostAlpha)
  Raw,         // the raw ADC counts, unfiltered
};

enum class PoseMethod {
  Analytic,      // the paper's tetrahedral trilateration (§2.2–2.3); fast
  LeastSquares,  // all seven wires, rigid platform (device::PoseEstimator), from the last pose
  None,          // lengths only
};

struct PipelineOptions {
  CountsSource counts = CountsSource::DeviceEwma;
  double hostAlpha = 0.25;  // HostEwma only
  PoseMethod pose = PoseMethod::Analytic;
  double tangentTolerance_mm = 3.0;  // analytic: near-tangent spheres under noise still solve
  bool keepRawFrames = false;        // copy each sample frame's wire bytes into Sample::rawFrame
};

// One decoded, calibrated and solved sample.
struct Sample {
  qint64 hostTime_us = 0;  // when its last byte arrived (host clock, µs since the Unix epoch)
  std::uint16_t bootId = 0;
  std::uint16_t sequence = 0;
  std::uint64_t frameNumber = 0;    // sequence unwrapped within the boot
  std::uint64_t deviceTime_us = 0;  // device clock, unwrapped within the boot
  std::uint8_t flags = 0;           // protocol::kSample*
  std::array<std::uint16_t, device::kSensorCount> rawCounts{};
  device::WireCounts counts{};       // after the chosen filter, ADC counts
  device::WireLengths lengths_mm{};  // eq. 41
  std::array<Eigen::Vector3d, 2> accel_g{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> gyro_dps{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  bool poseOk = false;
  const char* poseStatus = "not_computed";   // the device area's status word, or not_computed
  kinematics::PlatformPoints vertices_base;  // A, B, C, PM (zero unless poseOk)
  Eigen::Isometry3d T_base_platform = Eigen::Isometry3d::Identity();
  double fit_mm = 0.0;  // analytic: side mismatch |B − C| − side; least squares: RMS residual
  std::vector<std::uint8_t> rawFrame;  // with PipelineOptions::keepRawFrames

  // IMU2 − IMU1 (g): the relative acceleration of paper §2.5.1.
  Eigen::Vector3d relativeAccel_g() const { return accel_g[1] - accel_g[0]; }
};

struct PipelineCounters {
  protocol::DecoderCounters decoder;    // bytes, frames ok/bad, skipped bytes, gaps, reboots
  std::uint64_t samples = 0;            // sample frames turned into Samples
  std::uint64_t lengthsOutOfRange = 0;  // samples with a length outside its sensor's range
  std::uint64_t posesSolved = 0;
  std::uint64_t posesFailed = 0;

  bool operator==(const PipelineCounters&) const = default;
};

// What one feed produced: the samples, and every other Ok frame (status, identify, reply,
// calibration) for whoever drives the device.
struct PipelineOutput {
  std::vector<Sample> samples;
  std::vector<protocol::DecodedFrame> otherFrames;

  void clear() {
    samples.clear();
    otherFrames.clear();
  }
};

class Pipeline {
 public:
  explicit Pipeline(const device::DeviceProfile& profile, PipelineOptions options = {});
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  const device::DeviceProfile& profile() const { return m_profile; }
  const PipelineOptions& options() const { return m_options; }

  // Feeds bytes that arrived at hostTime_us; appends what they complete to `out`.
  void feed(std::span<const std::uint8_t> bytes, qint64 hostTime_us, PipelineOutput& out);
  // The end of the input (file end, port closed): a partial frame counts as incomplete.
  void finish(PipelineOutput& out);

  const PipelineCounters& counters() const;

  // Forgets filter and pose history (a new boot does this by itself).
  void resetHistory();

 private:
  void process(const protocol::DecodedFrame& frame, std::span<const std::uint8_t> wire,
               qint64 hostTime_us, PipelineOutput& out);
  void solve(Sample& s);

  struct Solvers;
  device::DeviceProfile m_profile;
  PipelineOptions m_options;
  protocol::Decoder m_decoder;
  std::unique_ptr<Solvers> m_solvers;
  device::WireCountsFilter m_hostFilter;
  mutable PipelineCounters m_counters;
  std::vector<protocol::DecodedFrame> m_frames;
  std::vector<std::uint8_t> m_tail;  // bytes of the frame still open, for keepRawFrames
  std::uint64_t m_frameBase = 0;     // frameNumber of sequence 0 of the current boot
  std::uint16_t m_lastSequence = 0;
  bool m_haveLastPose = false;
  Eigen::Isometry3d m_lastPose = Eigen::Isometry3d::Identity();
};

}  // namespace turmell::acquisition
