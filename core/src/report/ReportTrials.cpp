#include <QTextDocument>
#include <cmath>

#include "ReportHtml.h"
#include "ReportSections.h"

// The session report's trials: one row per trial with its quality, IMU check and faults, and
// the IMU cross-check's line under the axes.
namespace turmell::report {

namespace sections {

namespace {

using namespace html;

QString statusName(const ReportText& t, storage::TrialStatus s) {
  switch (s) {
    case storage::TrialStatus::Recording:
      return t(QT_TRANSLATE_NOOP("Report", "recording"));
    case storage::TrialStatus::Complete:
      return t(QT_TRANSLATE_NOOP("Report", "accepted"));
    case storage::TrialStatus::Interrupted:
      return t(QT_TRANSLATE_NOOP("Report", "interrupted"));
    case storage::TrialStatus::Rejected:
      break;
  }
  return t(QT_TRANSLATE_NOOP("Report", "rejected"));
}

// The first failed check of a trial's quality, in the report's language.
QString qualityVerdict(const ReportText& t, const analysis::TrialQuality& q) {
  if (q.acceptable) return t(QT_TRANSLATE_NOOP("Report", "acceptable"));
  if (q.samples < q.minSamples) return t(QT_TRANSLATE_NOOP("Report", "too few samples"));
  if (q.trial != analysis::Trial::Neutral && q.rangeCovered_deg < q.limits.minRange_deg)
    return t(QT_TRANSLATE_NOOP("Report", "range too small"));
  if (q.residual_mm > q.limits.maxResidual_mm)
    return t(QT_TRANSLATE_NOOP("Report", "pose residual too large"));
  if (q.otherJointMoved_deg > q.limits.maxOtherJoint_deg)
    return q.trial == analysis::Trial::Neutral
               ? t(QT_TRANSLATE_NOOP("Report", "foot moved during the neutral trial"))
               : t(QT_TRANSLATE_NOOP("Report", "the other joint moved too much"));
  return t(QT_TRANSLATE_NOOP("Report", "not acceptable"));
}

QString faultName(const ReportText& t, const session::StoredFault& f) {
  switch (f.fault.kind) {
    case device::ImuFaultKind::WireSlack:
      return t(QT_TRANSLATE_NOOP("Report", "slack wire %1")).arg(esc(f.sensorId));
    case device::ImuFaultKind::WireSnag:
      return t(QT_TRANSLATE_NOOP("Report", "snagged wire %1")).arg(esc(f.sensorId));
    case device::ImuFaultKind::BaseSlip:
      return t(QT_TRANSLATE_NOOP("Report", "base slipped on the shank"));
    case device::ImuFaultKind::ImuDisagreement:
      break;
  }
  return t(QT_TRANSLATE_NOOP("Report", "wires and IMUs disagree"));
}

QString faultNames(const ReportText& t, const std::vector<session::StoredFault>& faults,
                   bool withTimes) {
  QStringList names;
  for (const session::StoredFault& f : faults) {
    QString name = faultName(t, f);
    if (withTimes)
      name += QStringLiteral(" (%1–%2 s)").arg(t.number(f.first_s, 1), t.number(f.last_s, 1));
    names << name;
  }
  return names.join(QStringLiteral(", "));
}

// The trial table's IMU-check cell: what the stored result's analysis recorded.
QString imuCheckCell(const ReportText& t, const TrialReport& tr) {
  if (!tr.imuCheck) return QStringLiteral("—");
  const session::TrialImuSummary& c = *tr.imuCheck;
  if (!c.checked) return t(QT_TRANSLATE_NOOP("Report", "not checked"));
  if (c.faults.empty()) return t(QT_TRANSLATE_NOOP("Report", "clean"));
  QString what = faultNames(t, c.faults, false);
  if (c.repairedSamples > 0)
    what += QStringLiteral("; ") + t(QT_TRANSLATE_NOOP("Report",
                                                       "re-solved without wire %1 for "
                                                       "%2 samples"))
                                       .arg(c.repairedWithout)
                                       .arg(c.repairedSamples);
  if (c.reframedSamples > 0)
    what += QStringLiteral("; ") +
            t(QT_TRANSLATE_NOOP("Report",
                                "%1 samples turned back by the base's %2° (its shift "
                                "fitted)"))
                .arg(c.reframedSamples)
                .arg(t.number(c.slipRotation_deg, 1));
  if ((c.repairedSamples == 0 && c.reframedSamples == 0) || c.excludedSamples > 0)
    what += QStringLiteral("; ") +
            t(QT_TRANSLATE_NOOP("Report", "%1 samples left out")).arg(c.excludedSamples);
  return QStringLiteral("<span style=\"color: %1;\">%2</span>").arg(QLatin1String(kAlert), what);
}

}  // namespace

// The IMU check of the stored result, as one sentence.
QString imuCheckLine(const ReportText& t, const ReportData& d) {
  if (!d.imuCheckRecorded)
    return t(QT_TRANSLATE_NOOP("Report",
                               "IMU check: not recorded with this result (computed by a version "
                               "without it)."));
  QStringList faulted;
  QStringList unchecked;
  int excluded = 0;
  int repaired = 0;
  int reframed = 0;
  int fused = 0;
  int n = 0;
  for (const TrialReport& tr : d.trials) {
    ++n;
    if (!tr.imuCheck) continue;
    fused += tr.usedInFit ? tr.imuCheck->fusedSamples : 0;
    excluded += tr.imuCheck->excludedSamples;
    repaired += tr.imuCheck->repairedSamples;
    reframed += tr.imuCheck->reframedSamples;
    if (!tr.imuCheck->checked) unchecked << QString::number(n);
    if (!tr.imuCheck->faults.empty())
      faulted << t(QT_TRANSLATE_NOOP("Report", "trial %1, %2"))
                     .arg(n)
                     .arg(faultNames(t, tr.imuCheck->faults, true));
  }
  QString line;
  if (faulted.isEmpty())
    line = t(QT_TRANSLATE_NOOP("Report", "IMU check: no fault found, no sample left out."));
  else {
    QStringList parts;
    if (repaired > 0)
      parts << t(QT_TRANSLATE_NOOP("Report", "%1 samples re-solved without the faulty wire"))
                   .arg(repaired);
    if (reframed > 0)
      parts << t(QT_TRANSLATE_NOOP("Report",
                                   "%1 samples turned back into the base's frame before it "
                                   "slipped (the slip's shift fitted with the axes)"))
                   .arg(reframed);
    parts << t(QT_TRANSLATE_NOOP("Report", "%1 samples left out of the fit")).arg(excluded);
    line = t(QT_TRANSLATE_NOOP("Report", "IMU check: %1; %2."))
               .arg(faulted.join(QStringLiteral("; ")), parts.join(QStringLiteral(", ")));
  }
  if (fused > 0)
    line += QLatin1Char(' ') +
            t(QT_TRANSLATE_NOOP("Report",
                                "The poses of %1 samples combine the wires with the IMUs' "
                                "rotation."))
                .arg(fused);
  if (!unchecked.isEmpty())
    line += QLatin1Char(' ') +
            t(QT_TRANSLATE_NOOP("Report", "Not checked by the IMUs and used whole: trials %1."))
                .arg(unchecked.join(QStringLiteral(", ")));
  return line;
}

QString trialsSection(const ReportText& t, const ReportData& d) {
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Trials and their quality")));
  h += tableStart(
      {QStringLiteral("#"), t(QT_TRANSLATE_NOOP("Report", "Trial")),
       t(QT_TRANSLATE_NOOP("Report", "Status")), t(QT_TRANSLATE_NOOP("Report", "Samples")),
       t(QT_TRANSLATE_NOOP("Report", "Range")), t(QT_TRANSLATE_NOOP("Report", "Other joint")),
       t(QT_TRANSLATE_NOOP("Report", "Pose residual")),
       t(QT_TRANSLATE_NOOP("Report", "Model residual")), t(QT_TRANSLATE_NOOP("Report", "Quality")),
       t(QT_TRANSLATE_NOOP("Report", "IMU check"))},
      QStringLiteral("3,9,9,10,8,10,10,10,14,17"));
  int n = 0;
  QStringList excluded;
  for (const TrialReport& tr : d.trials) {
    const analysis::TrialQuality& q = tr.quality;
    const bool neutral = tr.trial.kind == storage::TrialKind::Neutral;
    ++n;
    // A trial that is not analysed is never rated: an interrupted trial's samples may look
    // acceptable, but it did not end as planned (issue 15).
    QString verdict = qualityVerdict(t, q);
    QString status = statusName(t, tr.trial.status);
    if (tr.trial.excluded) {
      status = t(QT_TRANSLATE_NOOP("Report", "excluded"));
      verdict = t(QT_TRANSLATE_NOOP("Report", "not analysed (excluded)"));
      excluded << QStringLiteral("%1 (%2): %3")
                      .arg(n)
                      .arg(kindName(t, tr.trial.kind), esc(tr.trial.exclusionReason));
    } else if (!tr.usedInFit) {
      verdict = t(QT_TRANSLATE_NOOP("Report", "not analysed"));
    } else if (q.acceptable && tr.imuCheck && !tr.imuCheck->faults.empty()) {
      // Never "acceptable" beside a fault the IMUs found: the IMU check says what was done.
      verdict = QStringLiteral("<span style=\"color: %1;\">%2</span>")
                    .arg(QLatin1String(kAlert),
                         t(QT_TRANSLATE_NOOP("Report", "IMU fault (see the IMU check)")));
    }
    h += row(
        {QString::number(n), kindName(t, tr.trial.kind), status, QString::number(tr.storedSamples),
         neutral ? QStringLiteral("—") : deg(t, q.rangeCovered_deg), deg(t, q.otherJointMoved_deg),
         mm(t, q.samples > 0 ? std::optional(q.residual_mm) : std::nullopt, 2),
         mm(t, tr.modelResidual_mm, 2), verdict, imuCheckCell(t, tr)},
        false);
  }
  h += QStringLiteral("</table>");
  if (!excluded.isEmpty())
    h += QStringLiteral("<p style=\"font-size: 8pt; margin-top: 3px;\">%1 %2</p>")
             .arg(t(QT_TRANSLATE_NOOP("Report", "Excluded by the examiner, with the reason:")),
                  excluded.join(QStringLiteral("; ")));
  h +=
      QStringLiteral("<p style=\"font-size: 7.5pt; color: %2; margin-top: 3px;\">%1</p>")
          .arg(t(QT_TRANSLATE_NOOP(
                   "Report",
                   "Samples: stored device samples. Range: the rotation the trial covered along "
                   "its main direction; other joint: the largest rotation off it (for the "
                   "neutral trial, any rotation from its mean). Pose residual: RMS wire "
                   "residual of the platform poses; model residual: RMS distance of the "
                   "vertices to the two-axis model. Only accepted trials that the examiner did not "
                   "exclude enter the analysis.")),
               QLatin1String(kLabel));
  h += note(t(QT_TRANSLATE_NOOP("Report",
                                "IMU check: the two IMUs against the wires, per trial. A faulty "
                                "wire's samples are re-solved from the six other wires, a slipped "
                                "base's turned back by the base's own rotation; what neither "
                                "mends is left out of the fit. Model residual: of the poses as "
                                "the fit used them.")));
  return h;
}

}  // namespace sections

}  // namespace turmell::report
