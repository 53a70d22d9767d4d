#include "turmell/device/ImuCrossCheck.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "turmell/device/PoseEstimator.h"
#include "turmell/geometry/Units.h"

namespace turmell::device {
namespace {

// A wire is named when its explanation is at least 100 times as likely as the next wire's:
// Σ g_best − Σ g_second ≥ 2 ln 100.
constexpr double kNameEvidence = 9.2103403719761836;
constexpr int kGaussNewtonIterations = 3;

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

// The longest run of consecutive true values: {first, last, length}; length 0 for none.
struct Run {
  int first = 0, last = 0, length = 0;
};
Run longestRun(const std::vector<bool>& flags) {
  Run best, current;
  for (int i = 0; i < static_cast<int>(flags.size()); ++i) {
    if (!flags[static_cast<std::size_t>(i)]) {
      current.length = 0;
      continue;
    }
    if (current.length == 0) current.first = i;
    current.last = i;
    ++current.length;
    if (current.length > best.length) best = current;
  }
  return best;
}

}  // namespace

const char* faultKindWord(ImuFaultKind kind) {
  switch (kind) {
    case ImuFaultKind::WireSlack:
      return "wire_slack";
    case ImuFaultKind::WireSnag:
      return "wire_snag";
    case ImuFaultKind::BaseSlip:
      return "base_slip";
    case ImuFaultKind::ImuDisagreement:
      return "imu_disagreement";
  }
  return "imu_disagreement";
}

double chiSquareSurvival(double x, int dof) {
  if (!(x > 0.0)) return 1.0;
  switch (dof) {
    case 1:
      return std::erfc(std::sqrt(x / 2.0));
    case 3:
      return std::erfc(std::sqrt(x / 2.0)) +
             std::sqrt(2.0 * x / geometry::kPi) * std::exp(-x / 2.0);
    case 4:
      return std::exp(-x / 2.0) * (1.0 + x / 2.0);
    default:
      assert(false && "chiSquareSurvival: 1, 3 or 4 degrees of freedom");
      return 1.0;
  }
}

double chiSquareThreshold(double p, int dof) {
  assert(p > 0.0 && p < 1.0);
  double lo = 0.0, hi = 1.0;
  while (chiSquareSurvival(hi, dof) > p && hi < 1e4) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-9 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquareSurvival(mid, dof) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

int ImuCrossCheck::flaggedSamples() const {
  return static_cast<int>(std::count_if(perSample.begin(), perSample.end(),
                                        [](const SampleCheck& s) { return s.flagged; }));
}

std::vector<bool> excludedSamples(const ImuCrossCheck& check) {
  std::vector<bool> out(check.perSample.size(), false);
  if (!check.available || check.faults.empty()) return out;
  std::size_t slipFrom = out.size();
  for (const ImuFault& f : check.faults) {
    if (f.kind == ImuFaultKind::BaseSlip)
      slipFrom = std::min(slipFrom, static_cast<std::size_t>(std::max(f.firstSample, 0)));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const SampleCheck& s = check.perSample[i];
    out[i] = i >= slipFrom || s.baseMoved || (s.checked && s.flagged);
  }
  return out;
}

ImuCrossCheck crossCheckTrial(const DeviceProfile& profile,
                              const std::vector<CrossCheckSample>& samples,
                              const CrossCheckOptions& options) {
  ImuCrossCheck out;
  out.samples = static_cast<int>(samples.size());
  out.perSample.resize(samples.size());
  if (samples.size() < 2) {
    out.reason = QStringLiteral("too few samples for the IMU check");
    return out;
  }
  const double span = samples.back().imu.time_s - samples.front().imu.time_s;
  if (!(span >= options.minTrial_s)) {
    out.reason =
        QStringLiteral("the trial is shorter than %1 s: no IMU check").arg(options.minTrial_s);
    return out;
  }
  // An IMU that is absent reads zero: no gravity.
  int withImu = 0;
  for (const CrossCheckSample& s : samples) {
    if (s.imu.accel_g[0].norm() > 0.5 && s.imu.accel_g[1].norm() > 0.5) ++withImu;
  }
  if (withImu < static_cast<int>(samples.size()) / 2) {
    out.reason = QStringLiteral("no IMU data in the trial (both IMUs must read gravity)");
    return out;
  }
  std::vector<ImuReadings> imu;
  imu.reserve(samples.size());
  for (const CrossCheckSample& s : samples) imu.push_back(s.imu);

  // The anchor: the wires' mean rotation over the leading rest (or the first solved pose).
  const int rest = options.imu.biasFromLeadingRest ? leadingRestSamples(imu, options.imu) : 0;
  int firstSolved = -1;
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
    if (samples[static_cast<std::size_t>(i)].poseOk) {
      firstSolved = i;
      break;
    }
  }
  if (firstSolved < 0) {
    out.reason = QStringLiteral("no solved pose in the trial: no IMU check");
    return out;
  }
  const Eigen::Matrix3d Rref =
      samples[static_cast<std::size_t>(firstSolved)].T_base_platform.linear();
  Eigen::Vector3d meanLog = Eigen::Vector3d::Zero();
  int anchorCount = 0;
  for (int i = 0; i < std::max(rest, firstSolved + 1); ++i) {
    const CrossCheckSample& s = samples[static_cast<std::size_t>(i)];
    if (!s.poseOk) continue;
    meanLog += logSO3(s.T_base_platform.linear() * Rref.transpose());
    ++anchorCount;
  }
  const Eigen::Matrix3d R0 = expSO3(meanLog / std::max(anchorCount, 1)) * Rref;

  out.track = trackRelativeOrientation(imu, R0, options.imu);
  if (out.track.R_base_platform.size() != samples.size()) {
    out.reason = QStringLiteral("the samples' times do not increase: no IMU check");
    return out;
  }

  // The filtered wire noise: the ADC's rounding added to the wire noise, through the EWMA
  // (variance factor α/(2 − α) for white input).
  const double alpha = std::clamp(options.ewmaAlpha, 1e-3, 1.0);
  const double ewmaFactor = std::sqrt(alpha / (2.0 - alpha));
  std::array<double, kSensorCount> sigmaL{};
  for (std::size_t k = 0; k < kSensorCount; ++k) {
    const double q = 1.0 / profile.sensors[k].calibration.counts_per_mm;
    sigmaL[k] = std::sqrt(options.wireNoise_mm * options.wireNoise_mm + q * q / 12.0) * ewmaFactor;
  }
  out.wireSigma_mm = sigmaL[0];
  // The anchor's own error: the wires' rotation σ (unfiltered noise) over the anchor's samples.
  double anchorVar_rad2 = 0.0;
  {
    const Eigen::Matrix<double, kSensorCount, 6> J = lengthJacobian(
        profile, Eigen::Isometry3d(samples[static_cast<std::size_t>(firstSolved)].T_base_platform));
    Eigen::Matrix<double, kSensorCount, 6> W = J;
    for (std::size_t k = 0; k < kSensorCount; ++k)
      W.row(static_cast<Eigen::Index>(k)) /= sigmaL[k] / ewmaFactor;
    const Eigen::Matrix<double, 6, 6> cov = (W.transpose() * W).inverse();
    anchorVar_rad2 = cov.topLeftCorner<3, 3>().diagonal().maxCoeff() / std::max(anchorCount, 1);
  }

  int checkedCount = 0;
  for (const CrossCheckSample& s : samples) checkedCount += s.poseOk ? 1 : 0;
  const double p = options.falseAlarmPerTrial / 2.0 / std::max(checkedCount, 1);
  out.wireThreshold = chiSquareThreshold(p, 4);
  out.baseThreshold = chiSquareThreshold(p, 3);

  // Per sample.
  std::vector<std::array<double, kSensorCount>> gains(samples.size());
  std::vector<std::array<double, kSensorCount>> biases(samples.size());
  Eigen::Vector3d filtered = Eigen::Vector3d::Zero();
  bool primed = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    // The IMU rotation through the wires' EWMA, as a rotation vector from the anchor.
    const Eigen::Vector3d phi = logSO3(out.track.R_base_platform[i] * R0.transpose());
    filtered = primed ? Eigen::Vector3d(filtered + alpha * (phi - filtered)) : phi;
    primed = true;
    const CrossCheckSample& s = samples[i];
    SampleCheck& c = out.perSample[i];
    gains[i].fill(0.0);
    biases[i].fill(0.0);
    const Eigen::Matrix3d R1 = out.track.R_start_base[i];
    c.baseRotation_deg = geometry::radToDeg(logSO3(R1).norm());
    const double sb = out.track.sigmaBase_deg[i];
    c.baseStatistic = sb > 0.0 ? (c.baseRotation_deg / sb) * (c.baseRotation_deg / sb) : 0.0;
    c.baseMoved = c.baseStatistic > out.baseThreshold;
    if (!s.poseOk || !s.T_base_platform.matrix().allFinite()) continue;
    c.checked = true;

    const Eigen::Matrix3d Rimu = expSO3(filtered) * R0;
    const Eigen::Matrix3d Rwire = s.T_base_platform.linear();
    const Eigen::Vector3d z = logSO3(Rimu * Rwire.transpose());
    c.disagreement_deg = z * (180.0 / geometry::kPi);
    c.wireBaseRotation_deg = geometry::radToDeg(logSO3(R1 * Rimu * Rwire.transpose()).norm());
    const double sz =
        std::sqrt(std::pow(geometry::degToRad(out.track.sigmaRelative_deg[i]), 2) + anchorVar_rad2);

    // Gauss–Newton on the pose (and the bias b of wire `wire`, when wire ≥ 0), started at the
    // wires' pose: a faulty wire can tilt that pose by several degrees, too far for one
    // linearisation to attribute the fault to the right wire.
    struct Fit {
      double cost = 0.0;
      double bias_mm = 0.0;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    };
    // The EWMA starts at the trial's first sample (the device primes it with one raw reading):
    // after n updates the variance factor is (1−α)^2n + α/(2−α)·(1 − (1−α)^2n).
    const double decay = std::pow(1.0 - alpha, 2.0 * static_cast<double>(i));
    const double startFactor =
        std::sqrt(decay + (1.0 - decay) * alpha / (2.0 - alpha)) / ewmaFactor;
    auto fit = [&](int wire) -> Fit {
      Eigen::Isometry3d T = s.T_base_platform;
      double b = 0.0;
      constexpr int kUnknowns = 7;
      const int n = wire >= 0 ? kUnknowns : 6;
      Fit result;
      for (int iteration = 0; iteration < kGaussNewtonIterations + 1; ++iteration) {
        const WireLengths model = profile.lengthsAt(T);
        const Eigen::Matrix<double, kSensorCount, 6> J = lengthJacobian(profile, T);
        Eigen::Matrix<double, kSensorCount + 3, kUnknowns> A =
            Eigen::Matrix<double, kSensorCount + 3, kUnknowns>::Zero();
        Eigen::Matrix<double, kSensorCount + 3, 1> y;
        for (std::size_t k = 0; k < kSensorCount; ++k) {
          const auto row = static_cast<Eigen::Index>(k);
          const double sigma = sigmaL[k] * startFactor;
          A.block<1, 6>(row, 0) = J.row(row) / sigma;
          const double offset = static_cast<int>(k) == wire ? b : 0.0;
          y(row) = (s.lengths_mm[k] - model[k] - offset) / sigma;
        }
        if (wire >= 0) A(wire, 6) = 1.0 / (sigmaL[static_cast<std::size_t>(wire)] * startFactor);
        A.block<3, 3>(kSensorCount, 0) = Eigen::Matrix3d::Identity() / sz;
        y.tail<3>() = logSO3(Rimu * T.linear().transpose()) / sz;
        result.cost = y.squaredNorm();
        result.bias_mm = b;
        result.T = T;
        if (iteration == kGaussNewtonIterations) break;
        // Fixed-size normal equations (6 or 7 unknowns): this runs for every sample of every
        // stored trial the analysis reads, so no heap matrix per step.
        Eigen::Matrix<double, kUnknowns, 1> step = Eigen::Matrix<double, kUnknowns, 1>::Zero();
        if (n == kUnknowns) {
          step = (A.transpose() * A).ldlt().solve(A.transpose() * y);
        } else {
          const auto A6 = A.leftCols<6>();
          step.head<6>() = (A6.transpose() * A6).ldlt().solve(A6.transpose() * y);
        }
        if (!step.allFinite()) break;
        T.linear() = expSO3(step.head<3>()) * T.linear();
        T.translation() += step.segment<3>(3);
        if (wire >= 0) b += step(6);
      }
      return result;
    };
    const Fit none = fit(-1);
    c.statistic = none.cost;
    c.T_fused = none.T;
    c.flagged = c.statistic > out.wireThreshold;
    if (!std::isfinite(c.statistic)) {
      c.checked = false;
      continue;
    }
    // Only a flagged sample is attributed to a wire (and only those count for the trial).
    if (!c.flagged) continue;
    double bestGain = -1.0;
    for (std::size_t k = 0; k < kSensorCount; ++k) {
      const Fit withBias = fit(static_cast<int>(k));
      gains[i][k] = std::max(0.0, none.cost - withBias.cost);
      biases[i][k] = withBias.bias_mm;
      if (gains[i][k] > bestGain) {
        bestGain = gains[i][k];
        c.wire = static_cast<int>(k);
        c.wireGain = gains[i][k];
        c.wireBias_mm = biases[i][k];
      }
    }
  }
  out.available = true;

  // Per trial: the base first (a slipping base is not a wire fault).
  std::vector<bool> moved(samples.size()), flagged(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    moved[i] = out.perSample[i].baseMoved;
    flagged[i] = out.perSample[i].checked && out.perSample[i].flagged;
  }
  const Run baseRun = longestRun(moved);
  bool slip = false;
  if (baseRun.length >= options.minRunSamples) {
    int movedCount = 0, movedFlagged = 0;
    double largest = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!moved[i]) continue;
      ++movedCount;
      movedFlagged += flagged[i] ? 1 : 0;
      largest = std::max(largest, out.perSample[i].baseRotation_deg);
    }
    // The wires moved with the base (they agree with the IMUs' relative rotation): a slip.
    if (2 * movedFlagged < movedCount) {
      slip = true;
      ImuFault f;
      f.kind = ImuFaultKind::BaseSlip;
      f.firstSample = baseRun.first;
      f.lastSample = baseRun.last;
      f.flaggedSamples = movedCount;
      f.size = largest;
      out.faults.push_back(f);
    }
  }
  const Run wireRun = longestRun(flagged);
  if (wireRun.length >= options.minRunSamples) {
    std::array<double, kSensorCount> sum{};
    int count = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!flagged[i] || (slip && moved[i])) continue;
      ++count;
      for (std::size_t k = 0; k < kSensorCount; ++k) sum[k] += gains[i][k];
    }
    if (count > 0) {
      std::array<std::size_t, kSensorCount> order{};
      for (std::size_t k = 0; k < kSensorCount; ++k) order[k] = k;
      std::sort(order.begin(), order.end(),
                [&](std::size_t a, std::size_t b) { return sum[a] > sum[b]; });
      ImuFault f;
      f.firstSample = wireRun.first;
      f.lastSample = wireRun.last;
      f.flaggedSamples = count;
      f.evidence = sum[order[0]] - sum[order[1]];
      if (f.evidence >= kNameEvidence) {
        const std::size_t k = order[0];
        double signedSum = 0.0;
        for (std::size_t i = 0; i < samples.size(); ++i) {
          if (!flagged[i] || (slip && moved[i])) continue;
          signedSum += biases[i][k];
          f.size = std::max(f.size, std::abs(biases[i][k]));
        }
        f.sensor = static_cast<int>(k);
        f.kind = signedSum < 0.0 ? ImuFaultKind::WireSlack : ImuFaultKind::WireSnag;
      }
      out.faults.push_back(f);
    }
  }
  return out;
}

}  // namespace turmell::device
