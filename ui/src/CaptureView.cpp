#include "turmell/ui/CaptureView.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>
#include <cmath>

namespace turmell::ui {

namespace {

void setVerdict(QLabel* label, const QString& text, bool ok) {
  label->setText((ok ? QStringLiteral("✔ ") : QStringLiteral("✖ ")) + text);
  label->setStyleSheet(ok ? QStringLiteral("color: #2e7d32;")
                          : QStringLiteral("color: #c62828; font-weight: bold;"));
}

bool hasFault(const TrialQuality& q) { return q.imu && q.imu->available && !q.imu->faults.empty(); }

// The fault's samples all re-solved without the faulty wire: nothing is left out.
bool repairedWhole(const TrialQuality& q) {
  return hasFault(q) && q.imu->repairedSamples > 0 && q.imu->excludedSamples == 0;
}

// A slipped base's samples all turned back by the base gyro: nothing is left out.
bool reframedWhole(const TrialQuality& q) {
  return hasFault(q) && q.imu->reframedSamples > 0 && q.imu->excludedSamples == 0;
}

// Whether a trial's flagged samples are left out rather than all re-solved or turned back.
bool leavesOut(const ImuCheck& imu) {
  return imu.excludedSamples > 0 || (imu.repairedSamples == 0 && imu.reframedSamples == 0);
}

}  // namespace

CaptureView::CaptureView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("CaptureView"));
  auto* layout = new QHBoxLayout(this);
  m_layout = layout;

  auto* left = new QVBoxLayout();
  auto* planLabel = new QLabel(tr("<b>Trials</b>"), this);
  left->addWidget(planLabel);
  m_list = new QListWidget(this);
  m_list->setObjectName(QStringLiteral("captureSteps"));
  m_list->setSelectionMode(QAbstractItemView::NoSelection);
  m_list->setFocusPolicy(Qt::NoFocus);
  m_list->setMinimumWidth(230);
  m_list->setMaximumWidth(340);
  // Long summaries (and Spanish) wrap instead of running under the 3D pane beside the list.
  m_list->setWordWrap(true);
  m_list->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  QFont listFont = m_list->font();
  listFont.setPointSizeF(listFont.pointSizeF() * 1.15);
  m_list->setFont(listFont);
  left->addWidget(m_list, 1);
  m_progress = new QProgressBar(this);
  m_progress->setMaximumWidth(340);
  m_progress->setFormat(tr("%v of %m accepted"));
  left->addWidget(m_progress);
  layout->addLayout(left, 0);

  auto* right = new QVBoxLayout();
  m_title = new QLabel(this);
  QFont big = m_title->font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  m_title->setFont(big);
  right->addWidget(m_title);
  m_instruction = new QLabel(this);
  m_instruction->setWordWrap(true);
  QFont medium = m_instruction->font();
  medium.setPointSizeF(medium.pointSizeF() * 1.2);
  m_instruction->setFont(medium);
  right->addWidget(m_instruction);
  m_state = new QLabel(this);
  m_state->setObjectName(QStringLiteral("captureState"));
  m_state->setFont(medium);
  m_state->setMinimumHeight(40);
  m_state->setWordWrap(true);
  right->addWidget(m_state);
  m_live = new QLabel(this);
  m_live->setObjectName(QStringLiteral("liveAngles"));
  m_live->setFont(medium);
  m_live->setWordWrap(true);
  right->addWidget(m_live);

  auto* buttons = new QHBoxLayout();
  m_begin = new QPushButton(tr("&Begin capture"), this);
  m_begin->setObjectName(QStringLiteral("beginCapture"));
  m_start = new QPushButton(tr("Start &now"), this);
  m_start->setObjectName(QStringLiteral("startNow"));
  m_start->setToolTip(tr("Start the trial without waiting for the movement trigger"));
  m_stop = new QPushButton(tr("S&top now"), this);
  m_stop->setObjectName(QStringLiteral("stopNow"));
  m_stop->setToolTip(tr("End the trial without waiting for the foot to rest"));
  for (QPushButton* b : {m_begin, m_start, m_stop}) buttons->addWidget(b);
  buttons->addStretch(1);
  right->addLayout(buttons);

  auto* qualityBox = new QGroupBox(tr("Trial quality"), this);
  auto* form = new QFormLayout(qualityBox);
  m_samples = new QLabel(qualityBox);
  m_range = new QLabel(qualityBox);
  m_residual = new QLabel(qualityBox);
  m_other = new QLabel(qualityBox);
  m_note = new QLabel(qualityBox);
  m_note->setWordWrap(true);
  m_imu = new QLabel(qualityBox);
  m_imu->setObjectName(QStringLiteral("imuCheck"));
  m_imu->setWordWrap(true);
  m_imu->setToolTip(
      tr("The two IMUs measure the platform's rotation relative to the base without the wires, "
         "and the base IMU sees the base move on the shank: a slack or snagged wire, or a base "
         "that slips, shows as a disagreement."));
  form->addRow(tr("Samples:"), m_samples);
  form->addRow(tr("Range covered:"), m_range);
  form->addRow(tr("Pose residual:"), m_residual);
  form->addRow(tr("Other joint moved:"), m_other);
  form->addRow(tr("IMU check:"), m_imu);
  form->addRow(QString(), m_note);
  right->addWidget(qualityBox);

  auto* review = new QHBoxLayout();
  m_accept = new QPushButton(tr("&Accept trial"), this);
  m_accept->setObjectName(QStringLiteral("acceptTrial"));
  m_redo = new QPushButton(tr("&Redo trial"), this);
  m_redo->setObjectName(QStringLiteral("redoTrial"));
  review->addWidget(m_accept);
  review->addWidget(m_redo);
  review->addStretch(1);
  right->addLayout(review);
  right->addStretch(1);
  layout->addLayout(right, 1);

  connect(m_begin, &QPushButton::clicked, this, &CaptureView::begin);
  connect(m_start, &QPushButton::clicked, this, &CaptureView::manualStartRequested);
  connect(m_stop, &QPushButton::clicked, this, &CaptureView::manualStopRequested);
  connect(m_accept, &QPushButton::clicked, this, &CaptureView::accept);
  connect(m_redo, &QPushButton::clicked, this, &CaptureView::redo);
  setPlan(1, 2);
  setLiveAngles(std::nullopt);
}

void CaptureView::setLiveAngles(const std::optional<LiveAngles>& a, const QString& why) {
  if (!a) {
    m_live->setText(
        why.isEmpty()
            ? QString()
            : QStringLiteral("<span style='color:#6b6b6b;'>%1</span>").arg(why.toHtmlEscaped()));
    return;
  }
  const QLocale l;
  const auto deg = [&](double v) {
    // No "-0.0": a value that rounds to zero is shown as 0.0.
    const double shown = std::abs(v) < 0.05 ? 0.0 : v;
    return l.toString(shown, 'f', 1) + QStringLiteral("°");
  };
  const double reached = a->reachedMax_deg - a->reachedMin_deg;
  const bool enough = a->targetRange_deg <= 0.0 || reached >= a->targetRange_deg;
  QString text = tr("θ1 (dorsi-/plantarflexion) <b>%1</b> &nbsp; θ2 (inversion/eversion) <b>%2</b>")
                     .arg(deg(a->theta1_deg), deg(a->theta2_deg));
  text += QStringLiteral("<br>");
  if (a->targetRange_deg > 0.0)
    text += tr("Range reached in this trial: %1 to %2 = <b><span style='color:%5;'>%3</span></b> "
               "(needs %4)")
                .arg(deg(a->reachedMin_deg), deg(a->reachedMax_deg), deg(reached),
                     deg(a->targetRange_deg),
                     enough ? QStringLiteral("#2e7d32") : QStringLiteral("#b26a00"));
  else
    text += tr("Movement in this trial: %1 (the foot stays still in a neutral trial)")
                .arg(deg(reached));
  text += QStringLiteral("<br><span style='color:#6b6b6b; font-size:small;'>%1</span>")
              .arg(tr("angles from the %1").arg(a->source.toHtmlEscaped()));
  m_live->setText(text);
}

QString CaptureView::liveAnglesText() const { return m_live->text(); }

void CaptureView::setCompanion(QWidget* widget) {
  if (widget == m_companion) return;
  if (m_companion) m_layout->removeWidget(m_companion);
  m_companion = widget;
  if (widget) {
    m_layout->addWidget(widget, 1);
    widget->show();
  }
}

QString CaptureView::kindName(TrialKind kind) {
  switch (kind) {
    case TrialKind::Neutral:
      return tr("Neutral");
    case TrialKind::Flexion:
      return tr("Flexion");
    case TrialKind::Inversion:
      return tr("Inversion");
  }
  return {};
}

QString CaptureView::instruction(TrialKind kind) {
  switch (kind) {
    case TrialKind::Neutral:
      return tr("Place the foot at rest in the neutral position and keep it still.");
    case TrialKind::Flexion:
      return tr(
          "Move the foot slowly up and down (dorsiflexion and plantarflexion) through the "
          "whole comfortable range, then let it rest.");
    case TrialKind::Inversion:
      return tr(
          "Turn the sole slowly inwards and outwards (inversion and eversion) through the "
          "whole comfortable range, then let it rest.");
  }
  return {};
}

void CaptureView::setPlan(int neutral, int perKind) {
  m_steps.clear();
  for (int i = 1; i <= neutral; ++i)
    m_steps.push_back({TrialKind::Neutral, i, StepState::Pending, QString()});
  for (int i = 1; i <= perKind; ++i)
    m_steps.push_back({TrialKind::Flexion, i, StepState::Pending, QString()});
  for (int i = 1; i <= perKind; ++i) {
    m_steps.push_back({TrialKind::Inversion, i, StepState::Pending, QString()});
  }
  m_current = -1;
  m_hasQuality = false;
  refresh();
}

void CaptureView::setSteps(std::vector<Step> steps) {
  m_steps = std::move(steps);
  m_current = -1;
  m_hasQuality = false;
  m_note->clear();
  refresh();
}

int CaptureView::acceptedCount() const {
  int n = 0;
  for (const Step& s : m_steps) n += s.state == StepState::Accepted ? 1 : 0;
  return n;
}

void CaptureView::begin() {
  m_current = 0;
  while (m_current < static_cast<int>(m_steps.size()) &&
         m_steps[m_current].state == StepState::Accepted) {
    ++m_current;
  }
  arm();
}

void CaptureView::arm() {
  if (finished()) {  // the last trial's quality stays in sight
    refresh();
    emit captureFinished();
    return;
  }
  m_hasQuality = false;
  m_steps[m_current].state = StepState::Waiting;
  refresh();
  emit armRequested(m_current, m_steps[m_current].kind);
}

void CaptureView::trialStarted() {
  if (m_current < 0 || finished()) return;
  m_steps[m_current].state = StepState::Recording;
  m_samples->setText(QStringLiteral("0"));
  m_imu->setText(tr("checking…"));
  m_imu->setStyleSheet({});
  refresh();
}

void CaptureView::setRecordingProgress(int samples, double seconds) {
  if (m_current < 0 || finished() || m_steps[m_current].state != StepState::Recording) return;
  m_state->setText(
      tr("● Recording… %1 samples, %2 s").arg(samples).arg(QLocale().toString(seconds, 'f', 1)));
  m_samples->setText(QString::number(samples));  // live: the count being stored
  m_samples->setStyleSheet({});
}

QString CaptureView::faultText(const ImuFaultView& f) {
  const QLocale l;
  const QString from = l.toString(f.from_s, 'f', 1);
  const QString to = l.toString(f.to_s, 'f', 1);
  switch (f.kind) {
    case ImuFaultKind::WireSlack:
      return tr("wire %1 read short by up to %2 mm (slack), %3–%4 s")
          .arg(f.sensor, l.toString(f.size, 'f', 1), from, to);
    case ImuFaultKind::WireSnag:
      return tr("wire %1 read long by up to %2 mm (snagged), %3–%4 s")
          .arg(f.sensor, l.toString(f.size, 'f', 1), from, to);
    case ImuFaultKind::BaseSlip:
      return tr("the base moved on the shank by %1°, from %2 s")
          .arg(l.toString(f.size, 'f', 1), from);
    case ImuFaultKind::Disagreement:
      break;
  }
  return tr("the wires and the IMUs disagree, %1–%2 s (no single wire explains it)").arg(from, to);
}

void CaptureView::setLiveImuCheck(const ImuCheck& check) {
  if (m_current < 0 || finished() || m_steps[m_current].state != StepState::Recording) return;
  if (!check.available) {
    m_imu->setText(tr("checking…"));
    m_imu->setStyleSheet({});
    return;
  }
  if (check.faults.empty()) {
    setVerdict(m_imu, tr("clean so far"), true);
    return;
  }
  QStringList faults;
  for (const ImuFaultView& f : check.faults) faults << faultText(f);
  setVerdict(m_imu, faults.join(QStringLiteral("; ")), false);
}

void CaptureView::trialFinished(const TrialQuality& quality) {
  if (m_current < 0 || finished()) return;
  m_quality = quality;
  m_hasQuality = true;
  m_steps[m_current].state = StepState::Review;
  refresh();
}

void CaptureView::accept() {
  if (m_current < 0 || finished() || m_steps[m_current].state != StepState::Review) return;
  m_steps[m_current].state = StepState::Accepted;
  m_steps[m_current].summary =
      m_quality.kind == TrialKind::Neutral
          ? tr("%1 samples").arg(m_quality.samples)
          : tr("%1 samples · %2°")
                .arg(m_quality.samples)
                .arg(QLocale().toString(m_quality.rangeCovered_deg, 'f', 0));
  // Accepted with a fault: the step keeps saying so.
  if (hasFault(m_quality)) {
    const ImuCheck& imu = *m_quality.imu;
    QStringList what;
    if (imu.repairedSamples > 0)
      what << tr("wire %1 left out of %n sample(s)", "", imu.repairedSamples)
                  .arg(imu.repairedWithout);
    if (imu.reframedSamples > 0)
      what << tr("%n sample(s) turned back by the base's rotation", "", imu.reframedSamples);
    if (leavesOut(imu)) what << tr("%n sample(s) left out", "", imu.excludedSamples);
    m_steps[m_current].summary +=
        QStringLiteral(" · ") + tr("IMU fault: %1").arg(what.join(QStringLiteral(", ")));
  }
  emit acceptRequested(m_current);
  ++m_current;
  arm();
}

void CaptureView::redo() {
  if (m_current < 0 || finished() || m_steps[m_current].state != StepState::Review) return;
  emit redoRequested(m_current);
  arm();
}

void CaptureView::interrupt(const QString& reason) {
  if (m_current < 0 || finished()) return;
  m_note->setText(reason);
  arm();
}

void CaptureView::refresh() {
  m_list->clear();
  for (std::size_t i = 0; i < m_steps.size(); ++i) {
    const Step& s = m_steps[i];
    QString mark;
    switch (s.state) {
      case StepState::Pending:
        mark = QStringLiteral("○");
        break;
      case StepState::Waiting:
      case StepState::Recording:
      case StepState::Review:
        mark = QStringLiteral("▶");
        break;
      case StepState::Accepted:
        mark = QStringLiteral("✔");
        break;
    }
    QString text = tr("%1  %2 %3").arg(mark, kindName(s.kind)).arg(s.repetition);
    // The accepted trial's summary on its own line under the step, indented past the mark.
    if (!s.summary.isEmpty()) text += QStringLiteral("\n      ") + s.summary;
    auto* item = new QListWidgetItem(text, m_list);
    if (static_cast<int>(i) == m_current) {
      QFont f = item->font();
      f.setBold(true);
      item->setFont(f);
    }
  }
  m_progress->setRange(0, static_cast<int>(m_steps.size()));
  m_progress->setValue(acceptedCount());

  const bool running = m_current >= 0 && !finished();
  const StepState state = running ? m_steps[m_current].state : StepState::Pending;
  if (m_current < 0) {
    m_title->setText(tr("Guided capture"));
    m_instruction->setText(
        tr("Check the patient, the side and the calibration above, then "
           "begin. Each trial starts when the foot moves and ends when it "
           "rests."));
    m_state->clear();
  } else if (finished()) {
    m_title->setText(tr("Capture complete"));
    m_instruction->setText(tr("All trials are stored. Analyse the session to see the axes."));
    m_state->clear();
  } else {
    const Step& s = m_steps[m_current];
    m_title->setText(tr("Step %1 of %2 — %3 %4")
                         .arg(m_current + 1)
                         .arg(m_steps.size())
                         .arg(kindName(s.kind))
                         .arg(s.repetition));
    m_instruction->setText(instruction(s.kind));
    switch (state) {
      case StepState::Waiting:
        m_state->setText(tr("Waiting for the movement to start…"));
        m_state->setStyleSheet(QStringLiteral("color: #1565c0;"));
        break;
      case StepState::Recording:
        m_state->setText(tr("● Recording…"));
        m_state->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
        break;
      case StepState::Review:
        if (m_hasQuality && repairedWhole(m_quality)) {
          m_state->setText(
              tr("The IMUs found a fault on wire %1: redo the trial (check the wire first), or "
                 "accept it and the analysis solves those samples from the six other wires.")
                  .arg(m_quality.imu->repairedWithout));
          m_state->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
        } else if (m_hasQuality && reframedWhole(m_quality)) {
          m_state->setText(
              tr("The IMUs found that the base slipped on the shank (%1°): redo the trial "
                 "(tighten the strap first), or accept it and the analysis turns those samples "
                 "back by the base's rotation and fits its shift.")
                  .arg(QLocale().toString(m_quality.imu->slipRotation_deg, 'f', 1)));
          m_state->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
        } else if (m_hasQuality && hasFault(m_quality)) {
          m_state->setText(
              tr("The IMUs found a fault in this trial: redo it (check the wire or the base "
                 "strap first), or accept it and the analysis leaves the flagged samples out."));
          m_state->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
        } else {
          m_state->setText(tr("Trial finished: check its quality, then accept or redo it."));
          m_state->setStyleSheet(QStringLiteral("color: #000000;"));
        }
        break;
      default:
        break;
    }
  }
  m_begin->setText(m_current < 0 ? tr("&Begin capture") : tr("&Restart from first open trial"));
  // Nothing to restart once every trial is accepted (the session goes on to its analysis).
  m_begin->setEnabled((!running || state == StepState::Waiting) &&
                      acceptedCount() < static_cast<int>(m_steps.size()));
  m_start->setEnabled(running && state == StepState::Waiting);
  m_stop->setEnabled(running && state == StepState::Recording);
  m_accept->setEnabled(running && state == StepState::Review);
  m_accept->setText(
      state == StepState::Review && m_hasQuality && repairedWhole(m_quality)
          ? tr("&Accept, re-solved without wire %1").arg(m_quality.imu->repairedWithout)
      : state == StepState::Review && m_hasQuality && reframedWhole(m_quality)
          ? tr("&Accept, turned back by the base's rotation")
      : state == StepState::Review && m_hasQuality && hasFault(m_quality)
          ? tr("&Accept without %n flagged sample(s)", "", m_quality.imu->excludedSamples)
          : tr("&Accept trial"));
  m_redo->setEnabled(running && state == StepState::Review);

  if (m_hasQuality) {
    const TrialQuality& q = m_quality;
    const QLocale l;
    setVerdict(m_samples, tr("%1 (at least %2)").arg(q.samples).arg(q.minSamples),
               q.samples >= q.minSamples);
    if (q.kind == TrialKind::Neutral) {
      m_range->setText(tr("— (foot at rest)"));
      m_range->setStyleSheet({});
    } else {
      setVerdict(
          m_range,
          tr("%1° (at least %2°)")
              .arg(l.toString(q.rangeCovered_deg, 'f', 1), l.toString(q.minRange_deg, 'f', 0)),
          q.rangeCovered_deg >= q.minRange_deg);
    }
    setVerdict(m_residual,
               tr("%1 mm RMS (at most %2 mm)")
                   .arg(l.toString(q.residual_mm, 'f', 2), l.toString(q.maxResidual_mm, 'f', 1)),
               q.residual_mm <= q.maxResidual_mm);
    setVerdict(m_other,
               tr("%1° (at most %2°)")
                   .arg(l.toString(q.otherJointMoved_deg, 'f', 1),
                        l.toString(q.maxOtherJoint_deg, 'f', 0)),
               q.otherJointMoved_deg <= q.maxOtherJoint_deg);
    m_note->setText(q.note);
    if (!q.imu) {
      m_imu->setText(QStringLiteral("—"));
      m_imu->setStyleSheet({});
    } else if (!q.imu->available) {
      m_imu->setText(tr("not checked: %1").arg(q.imu->reason));
      m_imu->setStyleSheet(QStringLiteral("color: #6d4c00;"));
    } else if (q.imu->faults.empty()) {
      setVerdict(m_imu,
                 tr("clean: the wires agree with the IMUs (%n sample(s) checked)", "",
                    q.imu->checkedSamples),
                 true);
    } else {
      QStringList faults;
      for (const ImuFaultView& f : q.imu->faults) faults << faultText(f);
      QStringList use;
      if (q.imu->repairedSamples > 0)
        use << tr("%n sample(s) re-solved without wire %1", "", q.imu->repairedSamples)
                   .arg(q.imu->repairedWithout);
      if (q.imu->reframedSamples > 0)
        use << tr("%n sample(s) turned back by the base's %1°", "", q.imu->reframedSamples)
                   .arg(QLocale().toString(q.imu->slipRotation_deg, 'f', 1));
      if (leavesOut(*q.imu))
        use << tr("%n sample(s) left out of the analysis", "", q.imu->excludedSamples);
      setVerdict(m_imu,
                 faults.join(QStringLiteral("; ")) + QStringLiteral(" — ") +
                     use.join(QStringLiteral(", ")),
                 false);
    }
  } else if (state != StepState::Recording) {
    for (QLabel* l : {m_samples, m_range, m_residual, m_other, m_imu}) {
      l->setText(QStringLiteral("—"));
      l->setStyleSheet({});
    }
  }
}

}  // namespace turmell::ui
