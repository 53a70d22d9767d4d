#include "turmell/device/WireRepair.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "turmell/device/Conditioning.h"
#include "turmell/device/PoseEstimator.h"

namespace turmell::device {
namespace {

// The onset walk goes back while the left-out wire's error, as the six others predict it, has
// the fault's sign and exceeds this many of its standard deviations.
constexpr double kOnsetSigmas = 2.0;

}  // namespace

double repairGainLimit(const DeviceProfile& profile) {
  const PoseGrid grid;
  double worst = 0.0;
  for (const double a : grid.values1())
    for (const double b : grid.values2())
      worst = std::max(worst, worstVertexGain(profile, grid.poseAt(profile, a, b)));
  return worst;
}

WireRepair repairNamedWire(const DeviceProfile& profile,
                           const std::vector<CrossCheckSample>& samples, const ImuCrossCheck& check,
                           const WireRepairOptions& options) {
  WireRepair out;
  const std::vector<bool> excluded = excludedSamples(check);
  const std::size_t n = std::min(samples.size(), excluded.size());
  out.use.assign(samples.size(), SampleUse::Used);
  out.T_base_platform.reserve(samples.size());
  for (const CrossCheckSample& s : samples) out.T_base_platform.push_back(s.T_base_platform);
  for (std::size_t i = 0; i < n; ++i)
    if (excluded[i]) out.use[i] = SampleUse::LeftOut;
  const auto finish = [&] {
    out.leftOut = static_cast<int>(std::count(out.use.begin(), out.use.end(), SampleUse::LeftOut));
    out.repaired =
        static_cast<int>(std::count(out.use.begin(), out.use.end(), SampleUse::Repaired));
    return out;
  };

  const ImuFault* named = nullptr;
  std::size_t slipFrom = n;
  for (const ImuFault& f : check.faults) {
    if ((f.kind == ImuFaultKind::WireSlack || f.kind == ImuFaultKind::WireSnag) && f.sensor >= 0 &&
        f.sensor < kSensorCount)
      named = &f;
    if (f.kind == ImuFaultKind::BaseSlip)
      slipFrom = std::min(slipFrom, static_cast<std::size_t>(std::max(f.firstSample, 0)));
  }
  if (!check.available || named == nullptr || n == 0) return finish();
  const int wire = named->sensor;
  const auto k = static_cast<std::size_t>(wire);
  // A slipped base moved the wires' frame: those samples stay out whatever the wires say.
  const auto slipped = [&](std::size_t i) { return i >= slipFrom || check.perSample[i].baseMoved; };
  const auto wireFlagged = [&](std::size_t i) {
    const SampleCheck& c = check.perSample[i];
    return c.checked && c.flagged && !slipped(i);
  };
  std::size_t first = n, last = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!wireFlagged(i)) continue;
    first = std::min(first, i);
    last = i;
  }
  if (first == n) return finish();

  out.wire = wire;
  out.gainLimit = options.maxVertexGain > 0.0 ? options.maxVertexGain : repairGainLimit(profile);
  const PoseEstimator estimator(profile);
  PoseOptions six;
  six.withoutSensor = wire;
  six.wireSigma_mm = check.wireSigma_mm > 0.0 ? check.wireSigma_mm : 0.1;
  const double sign = named->kind == ImuFaultKind::WireSlack ? -1.0 : 1.0;

  // The onset: back from the first flagged sample while the wire still reads off (measured −
  // predicted by the six others, with the fault's sign, beyond kOnsetSigmas of its noise).
  std::size_t onset = first;
  if (options.span != RepairSpan::Flagged) {
    Eigen::Isometry3d guess = samples[first].T_base_platform;
    for (std::size_t i = first; i-- > 0;) {
      const CrossCheckSample& s = samples[i];
      if (!s.poseOk || slipped(i)) break;
      six.initialGuess = guess;
      const PoseEstimate e = estimator.estimate(s.lengths_mm, six);
      if (!e.ok() || !e.covarianceValid) break;
      const Eigen::Matrix<double, 1, 6> Jk = lengthJacobian(profile, e.T_base_platform).row(wire);
      const double sigma = std::sqrt((Jk * e.covariance * Jk.transpose())(0, 0) +
                                     six.wireSigma_mm * six.wireSigma_mm);
      const double error = -e.residuals_mm[k];  // measured − predicted
      if (!(sign * error > kOnsetSigmas * sigma)) break;
      onset = i;
      guess = e.T_base_platform;
    }
  }
  out.onset = static_cast<int>(onset);
  const std::size_t end = options.span == RepairSpan::FromOnsetToEnd ? n : last + 1;

  // Forward from the onset, each solve started at the previous re-solved pose (the fault grows
  // or steps; the seven-wire pose of a faulted sample can be far off).
  bool tracking = false;
  Eigen::Isometry3d previous;
  for (std::size_t i = onset; i < end; ++i) {
    if (slipped(i)) continue;
    if (options.span == RepairSpan::Flagged && !wireFlagged(i)) continue;
    const CrossCheckSample& s = samples[i];
    if (!s.poseOk) continue;
    six.initialGuess = tracking ? previous : s.T_base_platform;
    const PoseEstimate e = estimator.estimate(s.lengths_mm, six);
    const double gain = e.ok() ? worstVertexGain(profile, e.T_base_platform, wire)
                               : std::numeric_limits<double>::infinity();
    if (!(gain <= out.gainLimit)) {
      // Not re-solved: a flagged sample stays out, any other keeps its seven-wire pose.
      if (out.use[i] == SampleUse::LeftOut) ++out.illConditioned;
      tracking = false;
      continue;
    }
    out.use[i] = SampleUse::Repaired;
    out.T_base_platform[i] = e.T_base_platform;
    out.worstGain = std::max(out.worstGain, gain);
    previous = e.T_base_platform;
    tracking = true;
  }
  return finish();
}

}  // namespace turmell::device
