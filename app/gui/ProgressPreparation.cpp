#include "ProgressPreparation.h"

#include <cmath>

#include "EnumMapping.h"
#include "ResultPreparation.h"
#include "turmell/session/PatientProgress.h"

namespace turmell::app {
namespace {

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

}  // namespace

ui::ProgressViewState progressViewState(storage::ClinicalRecords& records,
                                        const storage::Patient& patient,
                                        const analysis::Repeatability& repeatability) {
  ui::ProgressViewState state;
  state.patientId = patient.id;
  state.patient = QStringLiteral("%1 (%2)").arg(patient.name, patient.identifier);
  if (patient.involvedSide) state.involved = toUi(*patient.involvedSide);
  state.romRepeatability_deg = repeatability.rom_deg;
  state.angleRepeatabilityKnown = std::isfinite(repeatability.angle_deg);
  state.lsiThreshold_percent = analysis::kLsiThreshold_percent;
  for (const analysis::ClinicalQuantity q : analysis::kClinicalQuantities) {
    ui::ProgressSeries s;
    s.key = analysis::clinicalQuantityKey(q);
    s.rangeOfMotion = analysis::isRangeOfMotion(q);
    s.reference_deg = clinicalReference(q).first;
    state.series.push_back(s);
  }

  bool symmetryTaken = false;
  for (const storage::Side side : {storage::Side::Right, storage::Side::Left}) {
    session::ProgressOptions options;
    options.side = side;
    options.repeatability = repeatability;
    const session::PatientProgress p = session::patientProgress(records, patient.id, options);
    if (!p.ok() && p.reason != QLatin1String("no_results")) {
      state.error = p.error;
      return state;
    }
    const ui::Side uiSide = toUi(side);
    (side == storage::Side::Left ? state.leftVisits : state.rightVisits) =
        static_cast<int>(p.visits.size());
    for (std::size_t qi = 0; qi < analysis::kClinicalQuantities.size(); ++qi) {
      std::vector<ui::ProgressPoint>& points =
          side == storage::Side::Left ? state.series[qi].left : state.series[qi].right;
      for (const session::ProgressVisit& v : p.visits) {
        ui::ProgressPoint point;
        point.sessionId = v.sessionId;
        point.date = v.date;
        const analysis::ClinicalValue& value = v.clinical.values[qi];
        point.value_deg = finite(value.value_deg);
        point.ci95_deg = finite(value.ci95_deg);
        points.push_back(point);
      }
    }
    for (const analysis::VisitChange& c : p.changes) {
      const auto qi = static_cast<std::size_t>(c.quantity);
      ui::ProgressChange change;
      change.side = uiSide;
      change.key = analysis::clinicalQuantityKey(c.quantity);
      change.from = p.visits[static_cast<std::size_t>(c.from)].date;
      change.to = p.visits[static_cast<std::size_t>(c.to)].date;
      change.sinceFirst = c.from == 0 && c.to > 1;
      change.delta_deg = c.delta_deg;
      change.ci95_deg = finite(c.ci95_deg);
      change.repeatabilityIncluded = c.repeatabilityIncluded;
      change.beyondError = c.beyondError;
      state.changes.push_back(change);
      if (c.to == c.from + 1) {
        std::vector<ui::ProgressPoint>& points =
            side == storage::Side::Left ? state.series[qi].left : state.series[qi].right;
        points[static_cast<std::size_t>(c.to)].beyondPrevious = c.beyondError;
      }
    }
    // The same days with both sides whichever side is followed: once.
    if (symmetryTaken || p.symmetry.empty()) continue;
    symmetryTaken = true;
    for (const session::SymmetryVisit& day : p.symmetry) {
      for (const analysis::SymmetryRow& row : day.rows) {
        ui::ProgressSymmetry s;
        s.date = day.date;
        s.key = analysis::clinicalQuantityKey(row.quantity);
        s.left_deg = finite(row.left.value_deg);
        s.right_deg = finite(row.right.value_deg);
        s.difference_deg = finite(row.difference.value_deg);
        s.differenceCi95_deg = finite(row.difference.ci95_deg);
        s.lsi_percent = finite(row.lsi_percent);
        s.lsiCi95_percent = finite(row.lsiCi95_percent);
        s.belowThreshold = row.belowThreshold.value_or(false);
        state.symmetry.push_back(s);
      }
    }
  }
  return state;
}

}  // namespace turmell::app
