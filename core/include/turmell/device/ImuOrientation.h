#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

// The platform's orientation relative to the base from the two MPU-6050s alone, independent of
// the wires: IMU1 (index 0) is fixed to the base with its axes along the base axes, IMU2 (index
// 1) to the platform with its axes along the platform axes (docs/device.md). Each gyroscope's
// rates (°/s, its own frame) are integrated into its orientation since the trial's first sample;
// the relative rotation is R_base_platform(t) = R1(t)ᵀ · R2(t), with R1(0) = I and R2(0) the
// caller's starting relative rotation (the wires' pose at the trial's leading rest). Where both
// IMUs are still, the accelerometers' gravity directions pull the relative tilt back (a
// complementary filter whose time constant comes from the noise model). The uncertainty of the
// result over time comes from the MPU-6050 product specification (rev. 3.4) figures in
// ImuNoiseModel; docs/device.md derives it.
namespace turmell::device {

// One sample of both IMUs, each in its own frame: specific force (g) and angular rate (°/s).
struct ImuReadings {
  double time_s = 0.0;  // device clock
  std::array<Eigen::Vector3d, 2> accel_g{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> gyro_dps{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

// The MPU-6050 at ±250 °/s and ±2 g (InvenSense PS-MPU-6000A-00 rev. 3.4, §6.1–6.2), and the
// two assumptions the datasheet does not cover (marked).
struct ImuNoiseModel {
  double gyroNoiseDensity_dpsRtHz = 0.005;  // rate noise spectral density (§6.1)
  double accelNoiseDensity_gRtHz = 400e-6;  // power spectral density, 400 µg/√Hz (§6.2)
  double gyroLsb_dps = 1.0 / 131.0;         // sensitivity scale factor 131 LSB/(°/s)
  double gyroScaleTolerance = 0.03;         // sensitivity scale factor tolerance ±3 %
  double gyroCrossAxis = 0.02;              // cross-axis sensitivity ±2 %
  double accelZeroG_g = 0.05;               // zero-g initial tolerance ±50 mg (X, Y)
  // Assumption: the gyro bias's wander within one trial after it was measured at rest
  // (of the order users measure as the MPU-6050's bias instability).
  double inRunBias_dps = 0.005;
  // Assumption: the residual bias when the trial has no leading rest to measure it and only the
  // calibration's rest check is subtracted (ZRO variation ±20 °/s over 125 °C, i.e. 0.16 °/s/°C,
  // for a warm device whose temperature has changed by about 0.5 °C since).
  double unrestedBias_dps = 0.1;

  bool operator==(const ImuNoiseModel&) const = default;

  // The white noise of one sample (°/s) at `rate_hz`: density · √(rate/2), with the rounding
  // to one LSB added in quadrature.
  double gyroSampleSigma_dps(double rate_hz) const;
  double accelSampleSigma_g(double rate_hz) const;
  // The 1σ error of a gyroscope's rotation per axis (degrees) `t_s` seconds after the start of
  // the integration at `rate_hz`, for a rotation of `angle_deg` so far and a residual bias σ
  // `bias_dps`:
  //   σ² = σ_s²·t/rate + (σ_b·t)² + (k·θ)²,  σ_s = gyroSampleSigma_dps(rate),
  //   k² = (s/√3)² + 2(c/√3)²
  // (random walk of the white noise; the scale factor s and the cross-axis sensitivity c taken
  // as uniform within their tolerances).
  double rotationSigma_deg(double t_s, double angle_deg, double bias_dps, double rate_hz) const;
};

struct ImuOrientationOptions {
  ImuNoiseModel noise;
  // Subtracted from each gyroscope's rates (°/s, IMU frame): the calibration's stored rest-check
  // bias when the device did not subtract it itself (the sample flag kSampleImuBiasApplied).
  std::array<Eigen::Vector3d, 2> gyroBias_dps{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // Re-measure both biases over the trial's leading rest: the longest prefix (at most
  // maxRest_s) in which no gyro axis departs by more than 5 sample σ from its mean over the
  // first 0.1 s (so any constant bias is allowed), used when it lasts at least minRest_s.
  bool biasFromLeadingRest = true;
  double minRest_s = 0.5;
  double maxRest_s = 2.0;
  bool gravityCorrection = true;

  bool operator==(const ImuOrientationOptions&) const = default;
};

struct ImuOrientationTrack {
  // Per sample: the platform's rotation relative to the base, and the base's own rotation since
  // the first sample (in the base frame of the first sample).
  std::vector<Eigen::Matrix3d> R_base_platform;
  std::vector<Eigen::Matrix3d> R_start_base;
  // Per sample, 1σ per axis (degrees) of the IMU-only error of R_base_platform (two gyros) and
  // of R_start_base (the base gyro), from ImuNoiseModel::rotationSigma_deg.
  std::vector<double> sigmaRelative_deg;
  std::vector<double> sigmaBase_deg;
  int restSamples = 0;  // the leading rest (0: none found, the biases are the given ones)
  std::array<Eigen::Vector3d, 2> gyroBias_dps{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double biasSigma_dps = 0.0;          // the residual bias σ used
  double gravityTimeConstant_s = 0.0;  // 0: no correction
  int gravityCorrectedSamples = 0;
  double rate_hz = 0.0;  // from the samples' times
};

// The IMU-only relative orientation over a trial (see above). `R0_base_platform` is the relative
// rotation at the first sample. Samples must be in time order; fewer than two give an empty
// track.
ImuOrientationTrack trackRelativeOrientation(const std::vector<ImuReadings>& samples,
                                             const Eigen::Matrix3d& R0_base_platform,
                                             const ImuOrientationOptions& options = {});

// The leading rest of `samples` as ImuOrientationOptions describes it (number of samples; 0
// when shorter than minRest_s).
int leadingRestSamples(const std::vector<ImuReadings>& samples,
                       const ImuOrientationOptions& options = {});

}  // namespace turmell::device
