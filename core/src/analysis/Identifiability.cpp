#include "analysis/Identifiability.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/geometry/Units.h"

namespace turmell::analysis {

QString axisFailureWord(AxisFailure failure) {
  switch (failure) {
    case AxisFailure::None:
      return {};
    case AxisFailure::WeakExcitation:
      return QStringLiteral("weak_excitation");
    case AxisFailure::CollapsedOntoOtherAxis:
      return QStringLiteral("collapsed_onto_other_axis");
    case AxisFailure::NearParallel:
      return QStringLiteral("near_parallel");
    case AxisFailure::ImplausibleRom:
      return QStringLiteral("implausible_rom");
    case AxisFailure::Outliers:
      return QStringLiteral("outliers");
    case AxisFailure::Ambiguous:
      return QStringLiteral("ambiguous");
    case AxisFailure::NoSagittalPoint:
      return QStringLiteral("no_sagittal_point");
    case AxisFailure::NoConfidence:
      return QStringLiteral("no_confidence");
    case AxisFailure::WideConfidence:
      return QStringLiteral("wide_confidence");
  }
  return {};
}

namespace detail {
namespace {

constexpr double kChi2Median7 = 6.345811195595612;  // median of χ²(7)
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QString num(double v, int decimals) { return QString::number(v, 'f', decimals); }

// Quantile of the standard normal distribution at p ∈ (0.5, 1), by bisection on erfc.
double normalQuantile(double p) {
  double lo = 0.0, hi = 40.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > 1.0 - p ? lo : hi) = mid;
  }
  return hi;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

// Angle between two lines' directions, 0–90° (the sign of a direction is a convention).
double lineAngle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return geometry::radToDeg(std::acos(std::min(c, 1.0)));
}

struct Excitation {
  double range_deg = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};

// The range of a trial's rotations from the neutral pose along their principal direction, as
// assessTrial measures it, leaving out the samples in `skip` (down-weighted by the fit: a
// displaced sample's Kabsch rotation is meaningless).
Excitation trialExcitation(const std::vector<LabelledPose>& poses, Trial trial,
                           const kinematics::PlatformPoints& neutral,
                           const std::vector<bool>& skip) {
  std::vector<Eigen::Vector3d> rotations;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].trial != trial || skip[i]) continue;
    const Eigen::AngleAxisd aa(registerPoints(neutral, poses[i].points).rotation());
    rotations.push_back(aa.axis() * geometry::radToDeg(aa.angle()));
  }
  Excitation e;
  if (rotations.empty()) return e;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& r : rotations) scatter += r * r.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d u = eig.eigenvectors().col(2);
  double lo = 0.0, hi = 0.0;
  for (const auto& r : rotations) {
    lo = std::min(lo, r.dot(u));
    hi = std::max(hi, r.dot(u));
  }
  if (hi - lo > 0.0) {
    e.range_deg = hi - lo;
    e.direction = u;
  }
  return e;
}

// Pearson correlation of θ1 and θ2 over the moving samples; 0 when either does not vary.
double angleCorrelation(const std::vector<LabelledPose>& poses,
                        const std::vector<Eigen::Vector2d>& angles, const std::vector<bool>& skip) {
  double n = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].trial == Trial::Neutral || skip[i] || !angles[i].allFinite()) continue;
    mean += angles[i];
    n += 1.0;
  }
  if (n < 3.0) return 0.0;
  mean /= n;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].trial == Trial::Neutral || skip[i] || !angles[i].allFinite()) continue;
    const Eigen::Vector2d d = angles[i] - mean;
    sxx += d.x() * d.x();
    syy += d.y() * d.y();
    sxy += d.x() * d.y();
  }
  if (!(sxx > 0.0) || !(syy > 0.0)) return 0.0;
  return sxy / std::sqrt(sxx * syy);
}

void fail(AxisEstimate& a, AxisFailure failure, const QString& sentence) {
  a.identifiable = false;
  a.failure = failure;
  a.reason = axisFailureWord(failure) + QStringLiteral(": ") + sentence;
}

}  // namespace

double robustSigma(const std::vector<LabelledPose>& poses, const std::vector<double>& norms) {
  std::vector<double> squares;
  for (std::size_t i = 0; i < poses.size() && i < norms.size(); ++i)
    if (poses[i].trial != Trial::Neutral && std::isfinite(norms[i]))
      squares.push_back(norms[i] * norms[i]);
  return std::sqrt(median(std::move(squares)) / kChi2Median7);
}

// Below a nanometre-scale RMS the residuals of exact data are rounding, whose shape says
// nothing about outliers (the solvers stop wherever the last step no longer helps).
constexpr double kRoundingResidual_mm = 1e-6;

void checkResiduals(FitResult& r, const std::vector<LabelledPose>& poses,
                    const std::vector<double>& norms, double robustScale_mm, const FitOptions& o) {
  FitDiagnostics& d = r.diagnostics;
  d.robustScale_mm = robustScale_mm;
  d.robustSigma_mm = robustSigma(poses, norms);
  d.downweighted.clear();
  // The Cauchy weight ρ'(s) = 1/(1 + s/a²) of a sample whose residual norm is √s is below ½
  // exactly when √s exceeds the scale a.
  if (robustScale_mm > 0.0) {
    for (std::size_t i = 0; i < norms.size(); ++i)
      if (norms[i] > robustScale_mm) d.downweighted.push_back(static_cast<int>(i));
  }
  // Expected RMS 3D distance per vertex for Gaussian noise of the robust σ: the residuals keep
  // m − n of the m = 9N degrees of freedom (n = 17 + 2 per moving sample + 3 per offset group).
  const double N = static_cast<double>(poses.size());
  double moving = 0.0;
  for (const LabelledPose& p : poses) moving += p.trial != Trial::Neutral ? 1.0 : 0.0;
  const double m = 9.0 * N;
  const double offsets = 3.0 * static_cast<double>(r.offsets_mm.size());
  const double dofShare = std::max(m - 17.0 - 2.0 * moving - offsets, 1.0) / m;
  const double expected = d.robustSigma_mm * std::sqrt(3.0 * dofShare);
  d.residualFlagged = false;
  d.residualWarning.clear();
  const bool whitened = !poses.empty() && poses.front().sqrtInformation.has_value();
  if (!whitened && r.rms_mm > o.maxRms_mm) {
    d.residualFlagged = true;
    d.residualWarning =
        QStringLiteral("RMS residual %1 mm is above the device's noise (at most %2 mm expected)")
            .arg(num(r.rms_mm, 2), num(o.maxRms_mm, 1));
  } else if (std::isfinite(expected) && r.rms_mm > kRoundingResidual_mm &&
             r.rms_mm > o.heavyTailRatio * expected) {
    d.residualFlagged = true;
    d.residualWarning = QStringLiteral(
                            "RMS residual %1 is %2× what the median residual predicts (%3): "
                            "some samples are far off the model")
                            .arg(num(r.rms_mm, 2), num(r.rms_mm / expected, 1), num(expected, 2));
  }
}

void decideIdentifiability(FitResult& r, const std::vector<LabelledPose>& poses,
                           const kinematics::PlatformPoints& neutral, const FitOptions& o,
                           bool haveCi) {
  FitDiagnostics& d = r.diagnostics;
  std::vector<bool> skip(poses.size(), false);
  for (int i : d.downweighted) skip[static_cast<std::size_t>(i)] = true;
  const Excitation flexion = trialExcitation(poses, Trial::Flexion, neutral, skip);
  const Excitation inversion = trialExcitation(poses, Trial::Inversion, neutral, skip);
  r.tc.excitation_deg = flexion.range_deg;
  r.tc.trialDirection = flexion.direction;
  r.st.excitation_deg = inversion.range_deg;
  r.st.trialDirection = inversion.direction;
  d.axisSeparation_deg = lineAngle_deg(r.tc.line.direction, r.st.line.direction);
  d.trialSeparation_deg = flexion.range_deg > 0.0 && inversion.range_deg > 0.0
                              ? lineAngle_deg(flexion.direction, inversion.direction)
                              : 0.0;
  d.angleCorrelation = angleCorrelation(poses, r.angles_deg, skip);
  const bool bothExcited =
      flexion.range_deg >= o.minRange_deg && inversion.range_deg >= o.minRange_deg;

  std::array<int, 2> trialSamples{0, 0}, trialDownweighted{0, 0};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].trial == Trial::Neutral) continue;
    const int k = poses[i].trial == Trial::Flexion ? 0 : 1;
    ++trialSamples[std::size_t(k)];
    if (skip[i]) ++trialDownweighted[std::size_t(k)];
  }
  const bool robust = d.robustScale_mm > 0.0;

  for (int k = 0; k < 2; ++k) {
    AxisEstimate& a = k == 0 ? r.tc : r.st;
    const AxisEstimate& other = k == 0 ? r.st : r.tc;
    const char* trial = k == 0 ? "flexion" : "inversion";
    a.identifiable = false;
    a.failure = AxisFailure::None;
    a.reason.clear();
    const double excitation = a.excitation_deg;
    if (excitation < o.minRange_deg || a.range_deg < o.minRange_deg) {
      fail(a, AxisFailure::WeakExcitation,
           QStringLiteral("the %1 trial rotates %2° (model-free) and the fitted angle spans %3° "
                          "(at least %4° needed)")
               .arg(QLatin1String(trial), num(excitation, 1), num(a.range_deg, 1),
                    num(o.minRange_deg, 0)));
      continue;
    }
    // The weaker excited axis is the one that collapses onto the other.
    const bool weaker =
        excitation < other.excitation_deg || (excitation == other.excitation_deg && k == 1);
    const bool tradeOff = std::abs(d.angleCorrelation) > o.maxAngleCorrelation;
    if (weaker && (d.axisSeparation_deg < o.collapseSeparation_deg || tradeOff)) {
      fail(a, AxisFailure::CollapsedOntoOtherAxis,
           QStringLiteral("the fitted axes are %1° apart and θ1, θ2 correlate at %2 across the "
                          "samples (the angles trade off)")
               .arg(num(d.axisSeparation_deg, 1), num(d.angleCorrelation, 2)));
      continue;
    }
    if (d.axisSeparation_deg < o.minAxisSeparation_deg ||
        (bothExcited && d.trialSeparation_deg < o.minAxisSeparation_deg)) {
      fail(a, AxisFailure::NearParallel,
           QStringLiteral("the fitted axes are %1° apart and the trials' rotations %2° (at "
                          "least %3° needed to tell them apart)")
               .arg(num(d.axisSeparation_deg, 1), num(d.trialSeparation_deg, 1),
                    num(o.minAxisSeparation_deg, 0)));
      continue;
    }
    if (!a.sagittalPointValid) {
      fail(a, AxisFailure::NoSagittalPoint,
           QStringLiteral("the axis is nearly parallel to the sagittal plane y = 0"));
      continue;
    }
    if (!haveCi) {
      fail(a, AxisFailure::NoConfidence,
           QStringLiteral("no confidence available: the data do not determine the axis"));
      continue;
    }
    if (!(a.directionCi95_deg <= o.maxDirectionCi95_deg) ||
        !(a.pointCi95_mm <= o.maxPointCi95_mm)) {
      fail(a, AxisFailure::WideConfidence,
           QStringLiteral("95 % confidence ±%1° / ±%2 mm exceeds the limits ±%3° / ±%4 mm")
               .arg(num(a.directionCi95_deg, 1), num(a.pointCi95_mm, 1))
               .arg(o.maxDirectionCi95_deg)
               .arg(o.maxPointCi95_mm));
      continue;
    }
    // The tail: the cone that holds all but errorTailProbability of the direction's Gaussian.
    // From the covariance where there is one (scaled like the interval where the bootstrap
    // widened it); else from the interval by the 1D ratio z(1 − p/2)/z(0.975), the larger one.
    double tail_deg = kNaN;
    const Eigen::Matrix2d& cov = a.directionCovariance_rad2;
    const double cone_deg = cov.allFinite() ? geometry::radToDeg(radius95(cov)) : kNaN;
    if (std::isfinite(cone_deg) && cone_deg > 0.0) {
      tail_deg = geometry::radToDeg(radiusHolding(cov, 1.0 - o.errorTailProbability)) *
                 std::max(1.0, a.directionCi95_deg / cone_deg);
    } else {
      tail_deg = a.directionCi95_deg * normalQuantile(1.0 - 0.5 * o.errorTailProbability) /
                 normalQuantile(0.975);
    }
    if (!(tail_deg <= o.maxDirectionError_deg)) {
      fail(a, AxisFailure::WideConfidence,
           QStringLiteral("95 % confidence ±%1° leaves more than a 1-in-%2 chance of an error "
                          "beyond %3° (its %4 % cone is ±%5°)")
               .arg(num(a.directionCi95_deg, 1),
                    QString::number(std::llround(1.0 / o.errorTailProbability)),
                    num(o.maxDirectionError_deg, 0),
                    QString::number(100.0 * (1.0 - o.errorTailProbability), 'g', 6),
                    num(tail_deg, 1)));
      continue;
    }
    if (a.directionCi95_deg > o.maxCiToSeparation * d.axisSeparation_deg) {
      fail(a, AxisFailure::NearParallel,
           QStringLiteral("its 95 % confidence ±%1° is more than %2 of the %3° between the axes "
                          "(the information cannot separate them)")
               .arg(num(a.directionCi95_deg, 1), num(o.maxCiToSeparation, 2),
                    num(d.axisSeparation_deg, 1)));
      continue;
    }
    const RomValue& plus = k == 0 ? r.rom.dorsiflexion : r.rom.inversion;
    const RomValue& minus = k == 0 ? r.rom.plantarflexion : r.rom.eversion;
    const double plusMax = k == 0 ? o.maxDorsiflexion_deg : o.maxInversion_deg;
    const double minusMax = k == 0 ? o.maxPlantarflexion_deg : o.maxEversion_deg;
    if (plus.value_deg > plusMax || minus.value_deg > minusMax) {
      fail(a, AxisFailure::ImplausibleRom,
           QStringLiteral("%1 %2° / %3 %4° exceed what an ankle can do (%5° / %6°)")
               .arg(QLatin1String(k == 0 ? "dorsiflexion" : "inversion"), num(plus.value_deg, 1),
                    QLatin1String(k == 0 ? "plantarflexion" : "eversion"), num(minus.value_deg, 1),
                    num(plusMax, 0), num(minusMax, 0)));
      continue;
    }
    const double fraction =
        trialSamples[std::size_t(k)] > 0
            ? static_cast<double>(trialDownweighted[std::size_t(k)]) / trialSamples[std::size_t(k)]
            : 0.0;
    if (robust && fraction > o.maxOutlierFraction) {
      fail(a, AxisFailure::Outliers,
           QStringLiteral("%1 of %2 %3 samples are far off the model (at most %4 %)")
               .arg(trialDownweighted[std::size_t(k)])
               .arg(trialSamples[std::size_t(k)])
               .arg(QLatin1String(trial))
               .arg(100.0 * o.maxOutlierFraction));
      continue;
    }
    if (!robust && d.residualFlagged) {
      fail(a, AxisFailure::Outliers,
           QStringLiteral("the fit without the robust loss has heavy-tailed residuals (%1)")
               .arg(d.residualWarning));
      continue;
    }
    const double moved = k == 0 ? d.alternativeTcAngle_deg : d.alternativeStAngle_deg;
    if (d.ambiguous && moved > o.ambiguityAngle_deg) {
      fail(a, AxisFailure::Ambiguous,
           QStringLiteral("two explanations fit the data: another optimum %1° away fits as well "
                          "(likelihood ratio %2, below %3)")
               .arg(num(moved, 1), num(d.alternativeChi2, 1), num(o.ambiguityChi2, 1)));
      continue;
    }
    a.identifiable = true;
  }
}

void withholdRom(FitResult& r) {
  // A ROM about an axis that is not identifiable is not a result.
  auto withhold = [](RomValue& v) {
    v.value_deg = kNaN;
    v.ci95_deg = kNaN;
  };
  if (!r.tc.identifiable) {
    withhold(r.rom.dorsiflexion);
    withhold(r.rom.plantarflexion);
  }
  if (!r.st.identifiable) {
    withhold(r.rom.inversion);
    withhold(r.rom.eversion);
  }
}

}  // namespace detail
}  // namespace turmell::analysis
