#include "turmell/analysis/AxisFit.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "analysis/AxisFitParts.h"
#include "analysis/Identifiability.h"
#include "analysis/PoeSolver.h"
#include "analysis/SerialCorrelation.h"
#include "turmell/analysis/AnatomicalAngles.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"

namespace turmell::analysis {

using geometry::degToRad;
using geometry::radToDeg;

QString fitMethodName(FitMethod method) {
  return method == FitMethod::Poe ? QStringLiteral("poe") : QStringLiteral("circles");
}

std::optional<FitMethod> parseFitMethod(const QString& name) {
  if (name == QLatin1String("poe")) return FitMethod::Poe;
  if (name == QLatin1String("circles")) return FitMethod::Circles;
  return std::nullopt;
}

double radius95(const Eigen::Matrix2d& cov) { return radiusHolding(cov, 0.95); }

double radiusHolding(const Eigen::Matrix2d& cov, double probability_) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (cov + cov.transpose()));
  const double l1 = std::max(eig.eigenvalues()(0), 0.0);
  const double l2 = std::max(eig.eigenvalues()(1), 0.0);
  if (!std::isfinite(l1) || !std::isfinite(l2)) return std::numeric_limits<double>::quiet_NaN();
  if (l2 <= 0.0) return 0.0;
  // With z ~ N(0, I) in polar form (ρ, φ), ρ² ~ χ²₂ and φ uniform: P(|x| ≤ c) is the mean over φ
  // of 1 − exp(−c² / (2 q(φ))), q(φ) = λ1 cos²φ + λ2 sin²φ. Bisection on c.
  auto probability = [&](double c) {
    constexpr int kNodes = 256;
    double s = 0.0;
    for (int i = 0; i < kNodes; ++i) {
      const double phi = (i + 0.5) * geometry::kPi / kNodes;  // symmetric: half a turn
      const double q = l1 * std::pow(std::cos(phi), 2) + l2 * std::pow(std::sin(phi), 2);
      s += q > 0.0 ? 1.0 - std::exp(-c * c / (2.0 * q)) : 1.0;
    }
    return s / kNodes;
  };
  double lo = 0.0, hi = std::sqrt(5.991464547107979 * l2);  // the isotropic bound on the major
  while (probability(hi) < probability_) hi *= 1.5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (probability(mid) < probability_ ? lo : hi) = mid;
  }
  return hi;
}

std::optional<MalleolarEstimate> estimateFromMalleoli(const Eigen::Vector3d& MLP,
                                                      const Eigen::Vector3d& MMP,
                                                      const kinematics::Anthropometry& a) {
  MalleolarEstimate e;
  e.M1 = MLP - Eigen::Vector3d(a.L_mm, 0.0, a.K_mm);   // eq. 42
  e.M2 = MMP - Eigen::Vector3d(-a.P_mm, 0.0, a.O_mm);  // eq. 43
  if ((e.M2 - e.M1).norm() <= 0.0) return std::nullopt;
  e.omega1 = (e.M2 - e.M1).normalized();  // eq. 44
  const auto r1 =
      geometry::Line{e.M1, e.omega1}.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-6);
  if (!r1) return std::nullopt;
  e.r1 = *r1;
  // eq. 45 with Listing 1's sign and angle (see the header).
  const double beta = degToRad(a.st_about_y_deg);
  e.r2 = e.r1 + a.Q_mm * Eigen::Vector3d(-std::cos(beta), 0.0, -std::sin(beta));
  // The anthropometric axes of Listing 1, and the rotation taking its TC line onto the
  // registered one (both directed as eq. 44, M2 − M1).
  const kinematics::AnkleModel model(a);
  const Eigen::Vector3d tcModel = (model.M2() - model.M1()).normalized();
  const Eigen::Vector3d stModel = (model.N1() - model.N2()).normalized();
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(tcModel, e.omega1);
  e.omega2 = (turn * stModel).normalized();
  return e;
}

std::optional<ScrewAxis> screwAxis(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.linear());
  if (!(aa.angle() > degToRad(0.5))) return std::nullopt;
  const Eigen::Vector3d w = aa.axis().normalized();
  const Eigen::Vector3d t = T.translation();
  // A point q of the axis solves (I − R) q = t − (w·t) w; restricted to q ⊥ w it is unique.
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - T.linear();
  Eigen::Matrix<double, 4, 3> M;
  M.topRows<3>() = A;
  M.row(3) = w.transpose();
  Eigen::Vector4d b;
  b << t - w * w.dot(t), 0.0;
  const Eigen::Vector3d q = M.colPivHouseholderQr().solve(b);
  return ScrewAxis{geometry::Line{q, w}, aa.angle()};
}

namespace {

// The prior's terms for the solver and what the result reports of them: means and SDs from the
// table, each SD times the spread scale, weighted by the data-only fit's σ so that the terms
// are in the units of the sample residuals.
std::pair<detail::AnglePriorTerms, PriorReport> priorTerms(const FitOptions& o, double sigma) {
  detail::AnglePriorTerms terms;
  PriorReport report;
  report.prior = o.prior;
  report.leftAnkle = o.priorLeftAnkle;
  report.spreadScale = o.priorSpreadScale;
  report.weight = 1.0 / (o.priorSpreadScale * o.priorSpreadScale);
  report.sigma_mm = sigma;
  terms.mirrorY = o.priorLeftAnkle;
  const auto table = anatomicalPriorAngles();
  for (std::size_t k = 0; k < table.size() && k < 4; ++k) {
    const PriorAngle& a = table[k];
    PriorReport::Angle out;
    out.key = QString::fromLatin1(a.key);
    out.mean_deg = a.mean_deg;
    terms.mean_rad[k] = degToRad(a.mean_deg);
    if (a.basis != SpreadBasis::None && std::isfinite(a.sd_deg) && a.sd_deg > 0.0) {
      out.sd_deg = a.sd_deg * o.priorSpreadScale;
      terms.weight[k] = sigma / degToRad(out.sd_deg);
    }
    report.angles.push_back(out);
  }
  return {terms, report};
}

}  // namespace

FitResult fitAnkleAxes(const std::vector<LabelledPose>& poses, const FitOptions& o) {
  FitResult result;
  result.method = o.method;
  const std::array<int, 3> counts = countByTrial(poses);
  for (Trial t : {Trial::Neutral, Trial::Flexion, Trial::Inversion}) {
    if (counts[static_cast<int>(t)] < minimumSamples(t)) {
      result.status = FitStatus::NotEnoughData;
      result.message = QStringLiteral("trial \"%1\" has %2 samples, at least %3 needed")
                           .arg(trialName(t))
                           .arg(counts[static_cast<int>(t)])
                           .arg(minimumSamples(t));
      return result;
    }
  }
  if (o.progress && !o.progress(0.0, QStringLiteral("initial estimates"))) {
    result.status = FitStatus::Cancelled;
    result.message = QStringLiteral("cancelled");
    return result;
  }
  if (o.method == FitMethod::Circles) {
    if (o.prior != FitPrior::None) {
      result.message = QStringLiteral("the anatomical prior needs the PoE method");
      return result;
    }
    FitResult r = detail::fitCircles(poses, o);
    if (o.progress) o.progress(1.0, QStringLiteral("done"));
    return r;
  }
  if (o.prior == FitPrior::None) return detail::fitPoe(poses, o, nullptr, {});
  if (!(o.priorSpreadScale > 0.0) || !std::isfinite(o.priorSpreadScale)) {
    result.message = QStringLiteral("the prior's spread scale must be a positive number");
    return result;
  }

  // MAP with the anatomical prior. The data-only fit first (half the progress): it is kept
  // beside the result, and its σ scales the prior's terms and fixes σ for the posterior's
  // intervals (the prior's weight is meant relative to that noise).
  auto half = [&](double from) {
    FitProgress p;
    if (o.progress)
      p = [&o, from](double f, const QString& stage) { return o.progress(from + 0.5 * f, stage); };
    return p;
  };
  FitOptions dataOptions = o;
  dataOptions.prior = FitPrior::None;
  dataOptions.progress = half(0.0);
  auto dataOnly = std::make_shared<FitResult>(detail::fitPoe(poses, dataOptions, nullptr, {}));
  if (!dataOnly->ok()) return *dataOnly;
  const double sigma = o.noise_mm.value_or(dataOnly->sigma_mm);
  if (!(sigma > 0.0)) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("the data-only fit gives no noise level to weigh the prior by");
    return result;
  }
  const auto [terms, priorReport] = priorTerms(o, sigma);

  // Starts besides the usual ones: the data-only optimum, and its axes with the ST direction at
  // the prior's mean (through the data-only ST point), which is where a collapsed data-only fit
  // cannot lead the solver.
  std::vector<TwoAxisModel> extra{dataOnly->model};
  {
    const auto table = anatomicalPriorAngles();
    Eigen::Vector3d w = stDirectionFromAngles(table[2].mean_deg, table[3].mean_deg);
    if (o.priorLeftAnkle) w.y() = -w.y();
    TwoAxisModel m = dataOnly->model;
    m.st.direction = detail::oriented(w, o.stReference);
    extra.push_back(m);
  }
  FitOptions mapOptions = o;
  mapOptions.noise_mm = sigma;
  mapOptions.serialCorrelation =
      o.serialCorrelation.value_or(dataOnly->diagnostics.serialCorrelation);
  mapOptions.progress = half(0.5);
  FitResult map = detail::fitPoe(poses, mapOptions, &terms, extra);
  if (!map.ok()) return map;
  // The prior may resolve what the data cannot tell apart (an axis refused because the other
  // collapsed onto it or lies too close), never what the data lack about the axis itself: an
  // axis the data-only fit refused for its own excitation, interval, sagittal point, ROM,
  // outliers or a second optimum stays refused with that reason. Measured: a prior one SD off
  // the truth made small-ROM subtalar axes "identifiable" more than 10° off (docs).
  for (auto [mapAxis, dataAxis] :
       {std::pair{&map.tc, &dataOnly->tc}, std::pair{&map.st, &dataOnly->st}}) {
    const AxisFailure f = dataAxis->failure;
    if (dataAxis->identifiable || f == AxisFailure::CollapsedOntoOtherAxis ||
        f == AxisFailure::NearParallel || !mapAxis->identifiable)
      continue;
    mapAxis->identifiable = false;
    mapAxis->failure = f;
    mapAxis->reason =
        dataAxis->reason + QStringLiteral(
                               " (the data alone; the anatomical prior does not make up for "
                               "what the data lack about an axis)");
  }
  detail::withholdRom(map);
  map.priorInformed = true;
  map.prior = priorReport;
  map.dataOnly = std::move(dataOnly);
  return map;
}

}  // namespace turmell::analysis
