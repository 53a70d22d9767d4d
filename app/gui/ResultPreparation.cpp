#include "ResultPreparation.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <span>
#include <tuple>

#include "turmell/analysis/AnatomicalAngles.h"
#include "turmell/analysis/ClinicalComparison.h"
#include "turmell/analysis/Manifold.h"
#include "turmell/analysis/TrialQuality.h"
#include "turmell/report/ReportDocument.h"
#include "turmell/session/PatientProgress.h"

namespace turmell::app {

namespace {

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

ui::AxisResult axisToUi(const analysis::AxisEstimate& a) {
  ui::AxisResult r;
  r.direction = a.line.direction;
  r.sagittalPoint_mm = a.line.point_mm;
  r.plucker = a.plucker.asVector();
  r.directionCi95_deg = std::isfinite(a.directionCi95_deg) ? a.directionCi95_deg : 0.0;
  r.pointCi95_mm = std::isfinite(a.pointCi95_mm) ? a.pointCi95_mm : 0.0;
  r.identifiable = a.identifiable;
  r.reason = a.reason;
  return r;
}

ui::AxisResult axisToUi(const storage::AxisResult& a) {
  ui::AxisResult r;
  r.direction = a.direction;
  r.sagittalPoint_mm = a.point_mm;
  if (a.plucker) {
    r.plucker = *a.plucker;
  } else {
    r.plucker.head<3>() = a.direction;
    r.plucker.tail<3>() = a.point_mm.cross(a.direction);
  }
  r.directionCi95_deg = a.directionCi95_deg.value_or(0.0);
  r.pointCi95_mm = a.pointCi95_mm.value_or(0.0);
  r.identifiable = a.identifiable.value_or(true);
  r.reason = a.reason;
  return r;
}

// At most about kDrawnPoints of a trajectory, for drawing only (the stored result and the report
// keep every sample): evenly spaced samples, the first and the last, and the samples at the
// extremes of θ1 and θ2 so the drawn path still reaches the range of motion.
constexpr std::size_t kDrawnPoints = 300;

QVector<QPointF> decimatedForDrawing(const std::vector<Eigen::Vector2d>& path_deg) {
  QVector<QPointF> drawn;
  const std::size_t n = path_deg.size();
  if (n <= kDrawnPoints) {
    drawn.reserve(static_cast<qsizetype>(n));
    for (const Eigen::Vector2d& a : path_deg) drawn.append(QPointF(a.x(), a.y()));
    return drawn;
  }
  std::vector<std::size_t> keep;
  keep.reserve(kDrawnPoints + 6);
  for (std::size_t k = 0; k < kDrawnPoints; ++k) keep.push_back(k * (n - 1) / (kDrawnPoints - 1));
  for (int axis = 0; axis < 2; ++axis) {
    const auto [lo, hi] = std::minmax_element(
        path_deg.begin(), path_deg.end(),
        [axis](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a[axis] < b[axis]; });
    keep.push_back(static_cast<std::size_t>(lo - path_deg.begin()));
    keep.push_back(static_cast<std::size_t>(hi - path_deg.begin()));
  }
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  drawn.reserve(static_cast<qsizetype>(keep.size()));
  for (std::size_t i : keep) drawn.append(QPointF(path_deg[i].x(), path_deg[i].y()));
  return drawn;
}

// The chart, the surface and the demo's picks from a model, the (θ1, θ2) of each pose of
// `poses` (NaN where unknown) and the range of motion (degrees, all ≥ 0).
void prepareViews(PreparedResult& out, const analysis::TwoAxisModel& model,
                  const std::vector<analysis::LabelledPose>& poses,
                  const std::vector<Eigen::Vector2d>& angles_deg, double dorsiflexion_deg,
                  double plantarflexion_deg, double inversion_deg, double eversion_deg) {
  // Chart: the trajectories of the non-neutral trials and the region they visited (from every
  // sample), the trajectories decimated for drawing.
  std::vector<Eigen::Vector2d> angles;
  std::vector<std::pair<ui::TrialKind, std::vector<Eigen::Vector2d>>> trajectories;
  double maxFlexion = -1.0, maxInversion = -1.0;
  for (std::size_t i = 0; i < poses.size() && i < angles_deg.size(); ++i) {
    const analysis::Trial t = poses[i].trial;
    if (t == analysis::Trial::Neutral) continue;
    const Eigen::Vector2d& a = angles_deg[i];
    if (!a.allFinite()) continue;
    const ui::TrialKind kind =
        t == analysis::Trial::Flexion ? ui::TrialKind::Flexion : ui::TrialKind::Inversion;
    if (trajectories.empty() || trajectories.back().first != kind ||
        (i > 0 && poses[i - 1].trial != t)) {
      trajectories.push_back({kind, {}});
    }
    trajectories.back().second.push_back(a);
    angles.push_back(a);
    // The demo's geodesic ends: the flexion sample farthest from neutral in θ1 and the
    // inversion sample farthest in θ2, both on the visited region by construction.
    if (kind == ui::TrialKind::Flexion && std::abs(a.x()) > maxFlexion) {
      maxFlexion = std::abs(a.x());
      out.demoPickFlexion_deg = QPointF(a.x(), a.y());
    }
    if (kind == ui::TrialKind::Inversion && std::abs(a.y()) > maxInversion) {
      maxInversion = std::abs(a.y());
      out.demoPickInversion_deg = QPointF(a.x(), a.y());
    }
  }
  for (const Eigen::Vector2d& p : analysis::romOutline(angles)) {
    out.chart.romOutline_deg.append(QPointF(p.x(), p.y()));
  }
  for (const auto& [kind, path] : trajectories) {
    out.chart.trajectories.push_back({kind, decimatedForDrawing(path)});
  }

  // PM surface over the visited region, with the (drawn) trajectories on it.
  analysis::ChartRange range;
  range.theta1Min_deg = -plantarflexion_deg - 5.0;
  range.theta1Max_deg = dorsiflexion_deg + 5.0;
  range.theta2Min_deg = -eversion_deg - 5.0;
  range.theta2Max_deg = inversion_deg + 5.0;
  const analysis::CentreSurface surface = analysis::sampleCentreSurface(model, range, 25, 25);
  out.surface.rows = static_cast<int>(surface.theta1_deg.size());
  out.surface.cols = static_cast<int>(surface.theta2_deg.size());
  out.surface.points_base_mm = surface.points_mm;
  for (const auto& t : out.chart.trajectories) {
    std::vector<Eigen::Vector3d> path;
    path.reserve(static_cast<std::size_t>(t.theta_deg.size()));
    for (const QPointF& p : t.theta_deg) path.push_back(model.platformAt(p.x(), p.y()).PM);
    out.surface.trajectories_base_mm.push_back(std::move(path));
    out.surface.trajectoryKinds.push_back(t.kind);
  }
  out.model = model;
}

}  // namespace

ui::AnalysisResult toUi(const analysis::FitResult& fit) {
  ui::AnalysisResult r;
  r.method = analysis::fitMethodName(fit.method);
  r.tc = axisToUi(fit.tc);
  r.st = axisToUi(fit.st);
  r.rom.dorsiflexion_deg = fit.rom.dorsiflexion.value_deg;
  r.rom.plantarflexion_deg = fit.rom.plantarflexion.value_deg;
  r.rom.inversion_deg = fit.rom.inversion.value_deg;
  r.rom.eversion_deg = fit.rom.eversion.value_deg;
  r.rom.ci95_deg = {finite(fit.rom.dorsiflexion.ci95_deg), finite(fit.rom.plantarflexion.ci95_deg),
                    finite(fit.rom.inversion.ci95_deg), finite(fit.rom.eversion.ci95_deg)};
  r.rms_mm = fit.rms_mm;
  return r;
}

ui::AnalysisResult toUi(const storage::Result& stored) {
  ui::AnalysisResult r;
  r.method = stored.method;
  r.tc = axisToUi(stored.tc);
  r.st = axisToUi(stored.st);
  r.rom.dorsiflexion_deg = stored.dorsiflexion_deg.value_or(0.0);
  r.rom.plantarflexion_deg = stored.plantarflexion_deg.value_or(0.0);
  r.rom.inversion_deg = stored.inversion_deg.value_or(0.0);
  r.rom.eversion_deg = stored.eversion_deg.value_or(0.0);
  r.rom.ci95_deg = {stored.dorsiflexionCi95_deg, stored.plantarflexionCi95_deg,
                    stored.inversionCi95_deg, stored.eversionCi95_deg};
  r.rms_mm = stored.rms_mm.value_or(0.0);
  r.resultId = stored.id;
  r.computedAt = stored.computedAt;
  r.softwareVersion = stored.softwareVersion;
  return r;
}

std::pair<std::optional<double>, QString> clinicalReference(analysis::ClinicalQuantity q) {
  using analysis::ClinicalQuantity;
  const report::RomReference norm = report::romReference();
  const QString romSource =
      QCoreApplication::translate("turmell::ui::ResultsView", "ROM: AAOS 1965 normal values");
  switch (q) {
    case ClinicalQuantity::Dorsiflexion:
      return {norm.dorsiflexion_deg, romSource};
    case ClinicalQuantity::Plantarflexion:
      return {norm.plantarflexion_deg, romSource};
    case ClinicalQuantity::Inversion:
      return {norm.inversion_deg, romSource};
    case ClinicalQuantity::Eversion:
      return {norm.eversion_deg, romSource};
    default:
      break;
  }
  const QString key = analysis::clinicalQuantityKey(q);
  for (const analysis::PublishedAngle& p : analysis::publishedAxisAngles()) {
    if (key != QLatin1String(p.key)) continue;
    return {p.mean_deg,
            p.spread_deg
                ? QCoreApplication::translate("turmell::ui::ResultsView", "axis angles: %1")
                      .arg(QLatin1String(p.source))
                : QCoreApplication::translate(
                      "turmell::ui::ResultsView",
                      "axis angles: Isman & Inman 1969, means only (no spread published)")};
  }
  return {std::nullopt, QString()};
}

ui::ClinicalView clinicalView(const storage::Result& result, storage::Side side,
                              const std::optional<storage::Result>& otherSide,
                              std::optional<storage::Side> involved) {
  using analysis::ClinicalQuantity;
  ui::ClinicalView view;
  view.side = side == storage::Side::Left ? ui::Side::Left : ui::Side::Right;
  view.frame = QStringLiteral("device");
  const analysis::ClinicalSummary summary = session::clinicalSummaryOf(result, side);
  for (const ClinicalQuantity q : analysis::kClinicalQuantities) {
    ui::ClinicalLine line;
    line.key = analysis::clinicalQuantityKey(q);
    line.rangeOfMotion = analysis::isRangeOfMotion(q);
    const analysis::ClinicalValue& v = summary[q];
    if (v.known()) line.value_deg = v.value_deg;
    if (v.hasInterval()) line.ci95_deg = v.ci95_deg;
    std::tie(line.reference_deg, line.referenceSource) = clinicalReference(q);
    view.lines.push_back(line);
  }
  if (otherSide && involved) {
    const storage::Side other =
        side == storage::Side::Left ? storage::Side::Right : storage::Side::Left;
    const analysis::ClinicalSummary otherSummary = session::clinicalSummaryOf(*otherSide, other);
    const analysis::ClinicalSummary& left = side == storage::Side::Left ? summary : otherSummary;
    const analysis::ClinicalSummary& right = side == storage::Side::Left ? otherSummary : summary;
    analysis::SymmetryOptions options;
    options.involved = session::ankleSide(*involved);
    view.involved = *involved == storage::Side::Left ? ui::Side::Left : ui::Side::Right;
    view.lsiThreshold_percent = options.lsiThreshold_percent;
    for (const analysis::SymmetryRow& row : analysis::compareSides(left, right, options)) {
      if (!std::isfinite(row.lsi_percent)) continue;
      ui::SymmetryLine line;
      line.name = analysis::clinicalQuantityKey(row.quantity);
      line.lsi_percent = row.lsi_percent;
      if (std::isfinite(row.lsiCi95_percent)) line.ci95_percent = row.lsiCi95_percent;
      line.belowThreshold = row.belowThreshold.value_or(false);
      view.symmetry.push_back(line);
    }
  }
  return view;
}

PreparedResult prepareFit(analysis::FitResult fit, const session::SessionInput& input,
                          const analysis::FitOptions& options, bool comparison) {
  PreparedResult out;
  out.fit = std::move(fit);
  const analysis::FitResult& f = *out.fit;
  if (!f.ok()) return out;
  out.shown = toUi(f);
  if (comparison) return out;
  prepareViews(out, f.model, input.poses, f.angles_deg, f.rom.dorsiflexion.value_deg,
               f.rom.plantarflexion.value_deg, f.rom.inversion.value_deg, f.rom.eversion.value_deg);
  // The result as session::analyseSession stores it (stored on the GUI thread, which owns the
  // database connection).
  if (input.sessionId != 0) out.toStore = session::makeResult(input, f, options);
  return out;
}

PreparedResult prepareStored(const storage::Result& result, const session::SessionInput& input) {
  PreparedResult out;
  out.shown = toUi(result);
  std::vector<kinematics::PlatformPoints> neutral;
  for (const analysis::LabelledPose& p : input.poses)
    if (p.trial == analysis::Trial::Neutral) neutral.push_back(p.points);
  const std::optional<kinematics::PlatformPoints> neutralMean = analysis::meanPose(neutral);
  if (!neutralMean) return out;  // tables only: no neutral platform to solve θ against
  analysis::TwoAxisModel model;
  model.tc.point_mm = result.tc.point_mm;
  model.tc.direction = result.tc.direction.normalized();
  model.st.point_mm = result.st.point_mm;
  model.st.direction = result.st.direction.normalized();
  model.neutral = *neutralMean;
  // θ of each pose, warm-started from the previous pose of the same trial kind.
  std::vector<Eigen::Vector2d> angles(input.poses.size(), Eigen::Vector2d::Constant(std::nan("")));
  Eigen::Vector2d start(0.0, 0.0);
  for (std::size_t i = 0; i < input.poses.size(); ++i) {
    if (i > 0 && input.poses[i - 1].trial != input.poses[i].trial) start.setZero();
    if (input.poses[i].trial == analysis::Trial::Neutral) continue;
    const auto ik = analysis::inverseKinematics(model, input.poses[i].points, start);
    if (!ik) continue;
    angles[i] = Eigen::Vector2d(ik->theta1_deg, ik->theta2_deg);
    start = angles[i];
  }
  prepareViews(out, model, input.poses, angles, out.shown.rom.dorsiflexion_deg,
               out.shown.rom.plantarflexion_deg, out.shown.rom.inversion_deg,
               out.shown.rom.eversion_deg);
  return out;
}

}  // namespace turmell::app
