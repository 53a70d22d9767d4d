#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/AnalysisLog.h"
#include "analysis/AxisFitParts.h"
#include "analysis/Identifiability.h"
#include "analysis/PoeBootstrap.h"
#include "analysis/PoeSolver.h"
#include "analysis/SerialCorrelation.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"

// The two-axis product-of-exponentials fit (docs/axis-estimation.md): multi-start, final solve
// with covariance, the identifiability rule and the bootstrap where the linearisation is doubtful.
namespace turmell::analysis::detail {

using geometry::degToRad;
using geometry::radToDeg;

namespace {

// The samples asked for each extreme's covariance (see the final solve).
constexpr int kExtremeCandidates = 4;

// Indices of the `count` samples with the largest value of extreme k (0: θ1, 1: −θ1, 2: θ2,
// 3: −θ2), largest first, only those beyond neutral (value > 0).
std::vector<int> samplesNearExtreme(const std::vector<Eigen::Vector2d>& angles_deg, int k,
                                    int count) {
  auto value = [&](std::size_t i) {
    const Eigen::Vector2d& a = angles_deg[i];
    return k == 0 ? a.x() : k == 1 ? -a.x() : k == 2 ? a.y() : -a.y();
  };
  std::vector<int> idx;
  for (std::size_t i = 0; i < angles_deg.size(); ++i)
    if (value(i) > 0.0) idx.push_back(static_cast<int>(i));
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(idx.size(), count));
  std::partial_sort(idx.begin(), idx.begin() + n, idx.end(), [&](int a, int b) {
    return value(static_cast<std::size_t>(a)) > value(static_cast<std::size_t>(b));
  });
  idx.resize(static_cast<std::size_t>(n));
  return idx;
}

// Even subsample of at most `count` of the given indices, keeping the first and the last.
std::vector<int> evenSubsample(const std::vector<int>& all, int count) {
  if (static_cast<int>(all.size()) <= count) return all;
  std::vector<int> out;
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(
        std::llround(static_cast<double>(k) * (all.size() - 1) / (count - 1)));
    out.push_back(all[i]);
  }
  return out;
}

}  // namespace

// The PoE fit after the checks of fitAnkleAxes: the multi-start, the final solve with its
// covariance, the rule and, where the linearisation is doubtful, the bootstrap. With `prior`
// every solve is a MAP solve (the bootstrap, which refits without it, is then not used), and
// `extraStarts` are tried besides the usual ones.
FitResult fitPoe(const std::vector<LabelledPose>& poses, const FitOptions& o,
                 const detail::AnglePriorTerms* prior,
                 const std::vector<TwoAxisModel>& extraStarts) {
  FitResult result;
  result.method = o.method;
  auto report = [&](double fraction, const QString& stage) {
    return !o.progress || o.progress(fraction, stage);
  };
  auto cancelled = [&] {
    result.status = FitStatus::Cancelled;
    result.message = QStringLiteral("cancelled");
    return result;
  };
  const kinematics::PlatformPoints neutral = meanNeutral(poses);
  std::vector<TwoAxisModel> starts;
  {
    const auto tc = screwEstimate(poses, Trial::Flexion, neutral, o.tcReference);
    const auto st = screwEstimate(poses, Trial::Inversion, neutral, o.stReference);
    if (tc && st) starts.push_back(TwoAxisModel{*tc, *st, neutral});
    if (auto c = circleModel(poses, o, neutral)) starts.push_back(*c);
  }
  if (starts.empty()) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("no initial estimate: the trials show no rotation");
    return result;
  }
  std::mt19937_64 rng(o.seed);
  const TwoAxisModel base = starts.front();
  while (static_cast<int>(starts.size()) < std::max(o.starts, 1)) {
    TwoAxisModel m = base;
    m.tc = perturbed(base.tc, rng, degToRad(15.0), 10.0);
    m.st = perturbed(base.st, rng, degToRad(15.0), 10.0);
    starts.push_back(m);
  }
  starts.resize(static_cast<std::size_t>(std::max(o.starts, 1)));
  if (o.registration) {
    geometry::Line tc{o.registration->r1, o.registration->omega1.normalized()};
    geometry::Line st{o.registration->r2, o.registration->omega2.normalized()};
    starts.push_back(TwoAxisModel{tc, st, neutral});
  }
  for (const TwoAxisModel& m : extraStarts) starts.push_back(m);

  std::vector<int> neutralIdx, movingIdx;
  for (std::size_t i = 0; i < poses.size(); ++i)
    (poses[i].trial == Trial::Neutral ? neutralIdx : movingIdx).push_back(static_cast<int>(i));
  std::vector<int> subsample = evenSubsample(neutralIdx, std::max(o.multiStartSamples / 8, 1));
  for (int i : evenSubsample(movingIdx, o.multiStartSamples)) subsample.push_back(i);
  const bool subsampled = subsample.size() < poses.size();

  auto initialAngles = [&](const TwoAxisModel& m, const std::vector<int>& idx) {
    std::vector<Eigen::Vector2d> a(idx.size(), Eigen::Vector2d::Zero());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const LabelledPose& p = poses[static_cast<std::size_t>(idx[k])];
      if (p.trial == Trial::Neutral) continue;
      if (auto ik = inverseKinematics(m, p.points))
        a[k] = Eigen::Vector2d(degToRad(ik->theta1_deg), degToRad(ik->theta2_deg));
    }
    return a;
  };

  const double total = static_cast<double>(starts.size()) + (subsampled ? 2.0 : 1.0);
  double done = 0.0;
  bool wasCancelled = false;
  auto keepGoing = [&] {
    if (!report(done / total, QStringLiteral("fitting"))) wasCancelled = true;
    return !wasCancelled;
  };

  detail::PoeSolveInput input;
  input.poses = &poses;
  input.robustLoss = o.robustLoss;
  input.robustScale_mm = o.robustScale_mm;
  input.maxIterations = o.maxIterations;
  input.keepGoing = keepGoing;
  if (prior) input.prior = *prior;

  int bestStart = -1;
  std::vector<detail::PoeSolveOutput> solved(starts.size());
  for (std::size_t s = 0; s < starts.size(); ++s) {
    input.indices = subsample;
    input.start = starts[s];
    input.startAngles_rad = initialAngles(starts[s], subsample);
    input.computeCovariance = false;
    solved[s] = detail::solvePoe(input);
    const detail::PoeSolveOutput& out = solved[s];
    done += 1.0;
    if (wasCancelled) return cancelled();
    qCDebug(lcAnalysis) << "start" << s << "cost" << out.finalCost << "usable" << out.usable;
    if (out.usable &&
        (bestStart < 0 ||
         out.finalCost < solved[static_cast<std::size_t>(bestStart)].finalCost * (1.0 - 1e-9)))
      bestStart = static_cast<int>(s);
  }
  if (bestStart < 0) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("the PoE fit did not produce a usable solution");
    return result;
  }
  const detail::PoeSolveOutput best = solved[static_cast<std::size_t>(bestStart)];

  // Two explanations: another start's optimum that moves an axis by more than
  // ambiguityAngle_deg while its likelihood ratio to the best, 2 Δcost / σ̂², stays below
  // ambiguityChi2 (σ̂² from the best start's cost on the same subsample).
  {
    const double subVariance =
        2.0 * best.finalCost /
        static_cast<double>(std::max(best.residualCount - best.tangentParameterCount, 1));
    auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return radToDeg(std::acos(std::min(std::abs(a.normalized().dot(b.normalized())), 1.0)));
    };
    for (std::size_t s = 0; s < solved.size(); ++s) {
      const detail::PoeSolveOutput& out = solved[s];
      if (!out.usable || static_cast<int>(s) == bestStart || !(subVariance > 0.0)) continue;
      const double tcMoved = angle(out.model.tc.direction, best.model.tc.direction);
      const double stMoved = angle(out.model.st.direction, best.model.st.direction);
      if (std::max(tcMoved, stMoved) <= o.ambiguityAngle_deg) continue;
      const double chi2 = 2.0 * (out.finalCost - best.finalCost) / subVariance;
      FitDiagnostics& d = result.diagnostics;
      if (chi2 < o.ambiguityChi2 && (!d.ambiguous || chi2 < d.alternativeChi2)) {
        d.ambiguous = true;
        d.alternativeChi2 = chi2;
        d.alternativeTcAngle_deg = tcMoved;
        d.alternativeStAngle_deg = stMoved;
      }
    }
  }

  // The robust loss's scale from the noise the best start's residuals show (AxisFit.h).
  double robustScale = 0.0;
  if (o.robustLoss) {
    std::vector<double> norms(poses.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < subsample.size(); ++k)
      norms[static_cast<std::size_t>(subsample[k])] = best.residualNorms[k];
    const double sigma = detail::robustSigma(poses, norms);
    robustScale = std::isfinite(sigma) ? std::max(o.robustScale_mm, 6.0 * sigma) : o.robustScale_mm;
  }
  input.robustScale_mm = robustScale > 0.0 ? robustScale : o.robustScale_mm;

  // Final solve on every sample from the best start, with the covariance.
  std::vector<int> all(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) all[i] = static_cast<int>(i);
  input.indices = all;
  input.start = best.model;
  if (subsampled) {
    input.startAngles_rad = initialAngles(best.model, all);
  } else {
    input.startAngles_rad.assign(poses.size(), Eigen::Vector2d::Zero());
    for (std::size_t k = 0; k < subsample.size(); ++k)
      input.startAngles_rad[static_cast<std::size_t>(subsample[k])] = best.angles_rad[k];
  }
  // The extremes of θ are known only after the solve; take them from the start, which is the
  // converged subsample solution (or close to it), and check below.
  std::vector<Eigen::Vector2d> startDeg(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    startDeg[i] = input.startAngles_rad[i] * (180.0 / geometry::kPi);
  // Near a peak several samples are within the noise of the extreme, and the final solve may
  // pick another of them than the start did: the covariance is asked for the few samples nearest
  // each extreme, not the one alone (one fit of the multi-visit demo stored its plantarflexion
  // without an interval that way).
  input.covarianceAngles.clear();
  for (int k = 0; k < 4; ++k) {
    for (int e : samplesNearExtreme(startDeg, k, kExtremeCandidates)) {
      const bool seen = std::find(input.covarianceAngles.begin(), input.covarianceAngles.end(),
                                  e) != input.covarianceAngles.end();
      if (!seen && poses[static_cast<std::size_t>(e)].trial != Trial::Neutral)
        input.covarianceAngles.push_back(e);
    }
  }
  const std::array<int, 4> extremes = extremeSamples(startDeg);
  input.computeCovariance = o.computeCovariance;
  detail::PoeSolveOutput fin = detail::solvePoe(input);
  done += subsampled ? 2.0 : 1.0;
  if (wasCancelled) return cancelled();
  if (!fin.usable) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("the final PoE solve failed: %1").arg(fin.termination);
    return result;
  }

  // Orient the directions; θ changes sign with its axis.
  result.model = fin.model;
  const double s1 = fin.model.tc.direction.dot(o.tcReference) < 0.0 ? -1.0 : 1.0;
  const double s2 = fin.model.st.direction.dot(o.stReference) < 0.0 ? -1.0 : 1.0;
  result.model.tc.direction *= s1;
  result.model.st.direction *= s2;
  result.angles_deg.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    result.angles_deg[i] = Eigen::Vector2d(
        std::remainder(s1 * fin.angles_rad[i].x(), 2.0 * geometry::kPi) * 180.0 / geometry::kPi,
        std::remainder(s2 * fin.angles_rad[i].y(), 2.0 * geometry::kPi) * 180.0 / geometry::kPi);
  }

  result.offsets_mm = fin.offsets_mm;
  result.rms_mm = std::sqrt(fin.sumSquares / (3.0 * static_cast<double>(poses.size())));
  detail::checkResiduals(result, poses, fin.residualNorms, robustScale, o);
  // σ² from the residuals of the samples the loss keeps (all of them without it), over their
  // degrees of freedom.
  std::vector<bool> down(poses.size(), false);
  for (int i : result.diagnostics.downweighted) down[static_cast<std::size_t>(i)] = true;
  double variance = 0.0;
  if (o.noise_mm) {
    variance = (*o.noise_mm) * (*o.noise_mm);
  } else {
    double sum = 0.0, m = 0.0, n = 17.0 + 3.0 * static_cast<double>(fin.offsets_mm.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (down[i]) continue;
      sum += fin.residualNorms[i] * fin.residualNorms[i];
      m += 9.0;
      n += poses[i].trial == Trial::Neutral ? 0.0 : 2.0;
    }
    variance = sum / std::max(m - n, 1.0);
  }
  result.sigma_mm = std::sqrt(variance);
  // Neighbouring samples' residuals are alike (the device's EWMA, slow misfit): the axes'
  // covariance is widened by the residuals' integrated autocorrelation time τ, measured per
  // trial in capture order (SerialCorrelation.h). A sample's own θ, and so the ROM's interval,
  // keeps σ²: its noise is that one sample's, smoothed or not.
  std::vector<detail::ResidualRun> runs;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i == 0 || poses[i].trial != poses[i - 1].trial) runs.emplace_back();
    runs.back().push_back(down[i] ? Eigen::Matrix<double, 9, 1>::Zero() : fin.residuals[i]);
  }
  const double tau =
      o.serialCorrelation.value_or(o.noise_mm ? 1.0 : detail::integratedAutocorrelationTime(runs));
  result.diagnostics.serialCorrelation = tau;
  const double axisVariance = variance * tau;

  result.tc = describeAxis(result.model.tc, o.tcReference);
  result.st = describeAxis(result.model.st, o.stReference);
  fillRanges(result, poses);
  const bool haveCi = fin.covarianceOk;
  if (haveCi) {
    result.tc.directionCovariance_rad2 = axisVariance * fin.tcDirectionCov;
    result.st.directionCovariance_rad2 = axisVariance * fin.stDirectionCov;
    result.tc.directionTangentBasis = s1 * fin.tcDirectionBasis;  // follows the orientation
    result.st.directionTangentBasis = s2 * fin.stDirectionBasis;
    result.tc.pointCovariance_mm2 = axisVariance * fin.tcPointCov;
    result.st.pointCovariance_mm2 = axisVariance * fin.stPointCov;
    for (AxisEstimate* a : {&result.tc, &result.st}) {
      a->directionCi95_deg = radToDeg(radius95(a->directionCovariance_rad2));
      a->pointCi95_mm = radius95(a->pointCovariance_mm2);
    }
    // ROM: 95 % half-width of the angle at each extreme (1.96 σ of that sample's θ).
    const std::array<int, 4> finalExtremes = extremeSamples(result.angles_deg);
    std::array<RomValue*, 4> rom{&result.rom.dorsiflexion, &result.rom.plantarflexion,
                                 &result.rom.inversion, &result.rom.eversion};
    for (int k = 0; k < 4; ++k) {
      const int e = finalExtremes[static_cast<std::size_t>(k)];
      const auto it = std::find(input.covarianceAngles.begin(), input.covarianceAngles.end(), e);
      // The final extreme beyond the candidates: the start's extreme of the same value stands in
      // for it (the same peak, its θ's variance the same to within the noise).
      const auto start = std::find(input.covarianceAngles.begin(), input.covarianceAngles.end(),
                                   extremes[static_cast<std::size_t>(k)]);
      const auto at = it != input.covarianceAngles.end() ? it : start;
      if (e < 0) {
        rom[static_cast<std::size_t>(k)]->ci95_deg = 0.0;  // neutral: θ = 0 by definition
      } else if (at != input.covarianceAngles.end()) {
        const auto j = static_cast<std::size_t>(at - input.covarianceAngles.begin());
        const double var = variance * fin.angleCov_rad2[j](k / 2, k / 2);
        rom[static_cast<std::size_t>(k)]->ci95_deg = 1.96 * radToDeg(std::sqrt(var));
      }
    }
  }
  detail::decideIdentifiability(result, poses, neutral, o, haveCi);

  // Where the linearisation is doubtful and an axis passed with the covariance's intervals, the
  // parametric bootstrap's radii (the larger of both), and the rule again.
  auto doubtful = [&](const AxisEstimate& a) {
    return a.identifiable &&
           (a.excitation_deg < o.bootstrapBelowExcitation_deg ||
            result.diagnostics.axisSeparation_deg < o.bootstrapBelowSeparation_deg);
  };
  if (haveCi && (doubtful(result.tc) || doubtful(result.st)) && o.bootstrapReplicates > 0 &&
      prior == nullptr) {
    if (!report(done / total, QStringLiteral("bootstrap"))) return cancelled();
    const auto spread =
        detail::bootstrapPoe(poses, fin, std::sqrt(variance), o.robustLoss, input.robustScale_mm,
                             o.bootstrapReplicates, o.seed, keepGoing);
    if (wasCancelled) return cancelled();
    if (spread) {
      // The replicates draw independent noise: their spread is widened by √τ as the
      // covariance is.
      auto widen = [tau](AxisEstimate& a, double direction_deg, double point_mm) {
        direction_deg *= std::sqrt(tau);
        point_mm *= std::sqrt(tau);
        if (direction_deg > a.directionCi95_deg || point_mm > a.pointCi95_mm)
          a.ciFromBootstrap = true;
        a.directionCi95_deg = std::max(a.directionCi95_deg, direction_deg);
        a.pointCi95_mm = std::max(a.pointCi95_mm, point_mm);
      };
      widen(result.tc, spread->tcDirection_deg, spread->tcPoint_mm);
      widen(result.st, spread->stDirection_deg, spread->stPoint_mm);
      result.solver.bootstrapReplicates = spread->replicates;
      detail::decideIdentifiability(result, poses, neutral, o, haveCi);
    }
  }
  detail::withholdRom(result);

  result.solver.converged = fin.converged;
  result.solver.iterations = fin.iterations;
  result.solver.startsTried = static_cast<int>(starts.size());
  result.solver.bestStart = bestStart;
  result.solver.initialCost = fin.initialCost;
  result.solver.finalCost = fin.finalCost;
  result.solver.termination = fin.termination;
  result.solver.covarianceOk = fin.covarianceOk;
  result.status = FitStatus::Ok;
  report(1.0, QStringLiteral("done"));
  return result;
}

}  // namespace turmell::analysis::detail
