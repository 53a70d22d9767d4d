#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QString>
#include <cstdint>
#include <vector>

#include "turmell/device/DeviceProfile.h"
#include "turmell/device/ImuOrientation.h"

// The IMUs check the wires, sample by sample and per trial (docs/device.md, "Faults the IMUs
// find"). Two tests, each with thresholds from the noise models of the wires and the MPU-6050:
//
// Wires against the IMUs. At each sample the seven wire lengths and the IMUs' relative rotation
// are explained by one rigid platform pose: linearised at the wires' least-squares pose T̂,
//   r = l_measured − l(T̂) = J·δ + n_l,      z = Log(R_imu · R̂ᵀ) = δ_ω + n_imu,
// with δ = (ω, v) as in PoseEstimator.h, n_l ~ σ_l per wire and n_imu ~ σ_imu(t) per axis. The
// weighted least-squares cost c₀ of that system is χ² with 7 + 3 − 6 = 4 degrees of freedom
// when nothing is wrong. A wire k that reads off by b adds b·e_k to r; refitting with b free
// lowers the cost by g_k (χ² with 1 degree of freedom under no fault), and the wire with the
// largest Σ g_k over the flagged samples is named: `wire_slack` when b < 0 (it reads short),
// `wire_snag` when b > 0 (it reads long: the wire caught on something). Seven wires alone have
// one redundant length, and every single-wire error leaves the same residual direction; the
// IMUs' three extra rotations are what makes the wire identifiable.
//
// The base against the shank. The base gyro's rotation since the trial's start, Log(R1(t)), is
// zero for a base fixed to a still shank: |Log R1|²/σ_base(t)² is χ² with 3 degrees of
// freedom. A base slip moves the wires' anchors with the base, so the wires see the platform
// rigidly offset by the base's rotation; the platform IMU does not. The rotation the wires and
// the platform IMU imply for the base, Log(R2(t) · R̂(t)ᵀ), must then agree with the base
// gyro's: `base_slip` needs both.
//
// Thresholds: each test may raise a false alarm in a clean trial with probability
// falseAlarmPerTrial / 2, split evenly over the trial's samples (Bonferroni; the EWMA makes
// neighbouring samples dependent, so the real rate is lower), and a fault needs a run of
// minRunSamples consecutive flagged samples.
namespace turmell::device {

enum class ImuFaultKind : std::uint8_t {
  WireSlack,        // a named wire reads short
  WireSnag,         // a named wire reads long
  BaseSlip,         // the base moved on the shank
  ImuDisagreement,  // the wires and the IMUs disagree and no single wire explains it
};

// wire_slack, wire_snag, base_slip, imu_disagreement.
const char* faultKindWord(ImuFaultKind kind);

struct ImuFault {
  ImuFaultKind kind = ImuFaultKind::ImuDisagreement;
  int sensor = -1;      // the named wire (profile order), −1 for none
  int firstSample = 0;  // the first and last flagged sample of its longest run
  int lastSample = 0;
  int flaggedSamples = 0;
  double size = 0.0;      // wire faults: the largest |b| (mm); base slip: largest rotation (°)
  double evidence = 0.0;  // wire faults: Σ g over flagged samples, best minus second best wire
};

// One sample as the cross-check reads it: the IMUs, and the wires' least-squares pose with the
// (filtered) lengths it was solved from.
struct CrossCheckSample {
  ImuReadings imu;
  bool poseOk = false;
  Eigen::Isometry3d T_base_platform = Eigen::Isometry3d::Identity();
  WireLengths lengths_mm{};
};

struct CrossCheckOptions {
  ImuOrientationOptions imu;
  double wireNoise_mm = 0.2;  // σ of one raw wire length before the ADC (docs/device.md)
  // The EWMA weight of the lengths the poses were solved from (the device's alpha_q8 / 256; 1:
  // unfiltered). The IMU rotation is passed through the same filter so the two lag alike.
  double ewmaAlpha = 64.0 / 256.0;
  double falseAlarmPerTrial = 0.01;
  int minRunSamples = 5;
  double minTrial_s = 1.0;  // shorter trials are not checked
  // Not read by crossCheckTrial: whether the analysis of the checked trial (device/
  // AnalysisUse.h) uses SampleCheck::T_fused for the samples the check passed. Off: measured,
  // it halves the axes' stated intervals without making them more accurate (docs/device.md,
  // "Fusing the IMU rotation into the pose"). Here so that everything that decides a stored
  // trial's poses is one value (session/TrialImuCheck.h keys its cache on it).
  bool fuseImuRotation = false;

  bool operator==(const CrossCheckOptions&) const = default;
};

// What the cross-check found in one sample.
struct SampleCheck {
  bool checked = false;      // pose solved and IMU data present
  double statistic = 0.0;    // c₀ (χ², 4 degrees of freedom)
  int wire = -1;             // the wire whose bias explains most of c₀
  double wireBias_mm = 0.0;  // its fitted bias b
  double wireGain = 0.0;     // g_k of that wire
  Eigen::Vector3d disagreement_deg = Eigen::Vector3d::Zero();  // z, base frame
  double baseStatistic = 0.0;         // |Log R1|²/σ_base² (χ², 3 degrees of freedom)
  double baseRotation_deg = 0.0;      // |Log R1|
  double wireBaseRotation_deg = 0.0;  // |Log(R2 · R̂ᵀ)|, the base rotation the wires imply
  bool flagged = false;               // statistic above the wire threshold
  bool baseMoved = false;             // baseStatistic above the base threshold
  // The pose that explains the seven lengths and the IMUs' rotation together: the minimum of
  // the weighted system above without a wire bias (base frame, mm), where checked.
  Eigen::Isometry3d T_fused = Eigen::Isometry3d::Identity();
};

struct ImuCrossCheck {
  bool available = false;
  QString reason;  // why not available: one line
  int samples = 0;
  double wireThreshold = 0.0;  // on SampleCheck::statistic
  double baseThreshold = 0.0;  // on SampleCheck::baseStatistic
  double wireSigma_mm = 0.0;   // σ_l used (filtered)
  std::vector<SampleCheck> perSample;
  std::vector<ImuFault> faults;
  ImuOrientationTrack track;

  bool clean() const { return available && faults.empty(); }
  int flaggedSamples() const;
};

// The samples of a checked trial that the axis fit leaves out (one flag per sample, in the
// trial's order): none when the check found no fault (a lone flagged sample in a clean trial is
// the false alarm the thresholds allow) or was not available; otherwise every sample that a
// fault's test flagged, and after a base slip every sample from its first moved sample on (the
// reference frame itself moved and does not come back).
std::vector<bool> excludedSamples(const ImuCrossCheck& check);

// Checks one trial (samples in time order, one boot). Never throws; a trial without IMU data,
// with too few solved poses or shorter than minTrial_s is returned not available with a reason.
ImuCrossCheck crossCheckTrial(const DeviceProfile& profile,
                              const std::vector<CrossCheckSample>& samples,
                              const CrossCheckOptions& options = {});

// The survival function P(X > x) of a χ² variable with 1, 3 or 4 degrees of freedom, and its
// inverse (the threshold with P(X > threshold) = p, 0 < p < 1).
double chiSquareSurvival(double x, int degreesOfFreedom);
double chiSquareThreshold(double p, int degreesOfFreedom);

}  // namespace turmell::device
