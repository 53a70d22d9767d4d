#include "SessionController.h"

#include <QDateTime>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "EnumMapping.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/NewSessionDialog.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/TrialReviewDialog.h"

// Guided capture: new sessions, arming, accepting and redoing trials, the review of a session's
// trials and the resumption of trials a crash interrupted.
namespace turmell::app {

namespace {

QString trialStatusText(storage::TrialStatus status) {
  switch (status) {
    case storage::TrialStatus::Recording:
      return SessionController::tr("recording");
    case storage::TrialStatus::Complete:
      return SessionController::tr("complete");
    case storage::TrialStatus::Interrupted:
      return SessionController::tr("interrupted");
    case storage::TrialStatus::Rejected:
      break;
  }
  return SessionController::tr("rejected");
}

// "Núria Soler, right ankle, session of 20/12/2026 14:05" (local time).
QString sessionTitle(const session::SessionWorkspace& w) {
  return SessionController::tr("%1, %2, session of %3")
      .arg(w.patient.name,
           w.session.side == storage::Side::Left ? SessionController::tr("left ankle")
                                                 : SessionController::tr("right ankle"),
           ui::formatLocalDateTime(w.session.startedAt));
}

}  // namespace

void SessionController::stopCapture() {
  // The link thread lets go of the writer before it is finished here.
  QMetaObject::invokeMethod(m_worker, &LinkWorker::disarm, Qt::BlockingQueuedConnection);
  if (m_writer) m_writer->finish(storage::TrialStatus::Interrupted);
  m_writer.reset();
  m_lastTrial.reset();
  m_armedTrial = 0;
}

void SessionController::reviewTrials() {
  if (!m_records || !m_workspace) return;
  if (m_writer) {
    m_window.notice()->showNotice(tr("Finish or stop the trial being captured first."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  refreshWorkspace();
  std::vector<ui::TrialReviewDialog::Row> rows;
  std::map<storage::TrialKind, int> repetition;
  for (const storage::Trial& t : m_workspace->trials) {
    ui::TrialReviewDialog::Row row;
    row.trialId = t.id;
    row.kind = toUi(t.kind);
    row.repetition = ++repetition[t.kind];
    row.status = trialStatusText(t.status);
    row.analysable = t.status == storage::TrialStatus::Complete;
    row.samples = t.sampleCount;
    row.started = ui::formatLocalDateTime(QDateTime::fromMSecsSinceEpoch(t.startedAt_ms));
    row.excluded = t.excluded;
    row.reason = t.exclusionReason;
    rows.push_back(std::move(row));
  }
  if (rows.empty()) {
    m_window.notice()->showNotice(tr("This session has no trials yet."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  ui::TrialReviewDialog dialog(sessionTitle(*m_workspace), std::move(rows), &m_window);
  if (dialog.exec() != QDialog::Accepted) return;
  int changed = 0;
  for (const ui::TrialReviewDialog::Decision& d : dialog.changes()) {
    const storage::WriteResult r = m_records->setTrialExclusion(d.trialId, d.excluded, d.reason);
    if (!r) {
      m_window.notice()->showNotice(r.error, ui::NoticeBar::Level::Error);
      break;
    }
    ++changed;
  }
  refreshWorkspace();
  m_window.captureView()->setSteps(planSteps());
  if (changed > 0)
    m_window.notice()->showNotice(
        tr("%n trial decision(s) stored; the next analysis uses the included trials only.", nullptr,
           changed),
        ui::NoticeBar::Level::Info);
}

void SessionController::offerResume(const std::vector<qint64>& recoveredTrials) {
  const std::optional<session::ResumeOffer> offer =
      session::resumeOfferFor(*m_records, recoveredTrials);
  if (!offer || m_demo) {
    m_window.notice()->showNotice(
        tr("%n interrupted trial(s) from the last run were kept and marked interrupted.", nullptr,
           static_cast<int>(recoveredTrials.size())),
        ui::NoticeBar::Level::Info);
    return;
  }
  const QString side = offer->side == storage::Side::Left ? tr("left ankle") : tr("right ankle");
  const QString step =
      tr("%1 %2").arg(ui::CaptureView::kindName(toUi(offer->kind))).arg(offer->repetition);
  const qint64 sessionId = offer->sessionId;
  m_window.notice()->showNotice(
      tr("The last run stopped during %1 of %2, %3 (%n sample(s) kept, the trial marked "
         "interrupted). Resume the session at that step?",
         nullptr, static_cast<int>(offer->samplesKept))
          .arg(step, offer->patientName, side),
      ui::NoticeBar::Level::Warning, tr("&Resume %1, %2").arg(offer->patientName, side),
      [this, sessionId] {
        if (!openSession(sessionId)) return;
        m_window.showView(ui::MainWindow::View::Capture);
        m_window.notice()->showNotice(
            tr("Resumed: the plan is rebuilt from the stored trials. Review them (Session ▸ "
               "Trials of this session) before you analyse."),
            ui::NoticeBar::Level::Info);
      });
}

void SessionController::newSession() {
  if (!m_records || !m_patient) return;
  QSettings store;
  if (m_examiner.isEmpty())
    m_examiner = store.value(QStringLiteral("session/last_examiner")).toString();
  ui::NewSessionDialog dialog(m_patient->name, m_examiner, &m_window);
  if (dialog.exec() != QDialog::Accepted || dialog.side() == ui::Side::Unknown) return;
  m_examiner = dialog.examiner();
  store.setValue(QStringLiteral("session/last_examiner"), m_examiner);
  createSession(toStorage(dialog.side()), m_examiner, {});
}

qint64 SessionController::createSession(storage::Side side, const QString& examiner,
                                        const QString& notes) {
  if (!m_records || !m_patient) return 0;
  storage::Session s;
  s.patientId = m_patient->id;
  s.side = side;
  s.startedAt = QDateTime::currentDateTimeUtc();
  s.notes = notes;
  if (!examiner.trimmed().isEmpty()) {
    const storage::WriteResult e = m_records->ensureExaminer(examiner.trimmed());
    if (e) s.examinerId = e.id;
  }
  const storage::WriteResult r = m_records->addSession(s);
  if (!r) {
    m_window.notice()->showNotice(r.error, ui::NoticeBar::Level::Error);
    return 0;
  }
  reloadSessions();
  for (int row = 0; row < m_sessions.rowCount(); ++row) {
    if (m_sessions.index(row, 0).data(model::RecordIdRole).toLongLong() == r.id)
      m_window.patientPanel()->selectSessionRow(row);
  }
  if (!m_workspace || m_workspace->session.id != r.id) selectSession(r.id);
  return r.id;
}

bool SessionController::confirmCapture() {
  if (!m_workspace || m_demo || m_captureConfirmed) return true;
  QStringList missing;
  if (!m_calibration.usable()) missing << tr("no calibration of this device is in use");
  if (!m_workspace->registration) missing << tr("the malleoli of this session are not registered");
  if (!missing.isEmpty()) {
    QMessageBox box(
        QMessageBox::Warning, tr("Capture without calibration or registration?"),
        tr("Capture anyway? %1. The report will say so.").arg(missing.join(QStringLiteral("; "))),
        QMessageBox::Yes | QMessageBox::No, &m_window);
    box.setObjectName(QStringLiteral("captureConfirmation"));
    box.setDefaultButton(QMessageBox::No);
    if (box.exec() != QMessageBox::Yes) return false;
  }
  m_captureConfirmed = true;
  return true;
}

void SessionController::onArm(int /*step*/, ui::TrialKind kind) {
  if (!confirmCapture()) {
    m_window.captureView()->setSteps(planSteps());  // back to "Begin capture"
    return;
  }
  resetLiveRange(kind);
  QMetaObject::invokeMethod(m_worker, &LinkWorker::disarm, Qt::BlockingQueuedConnection);
  if (m_writer) m_writer->finish(storage::TrialStatus::Rejected);
  m_writer.reset();
  m_armedTrial = 0;
  qint64 trialId = 0;
  if (m_records && m_workspace) {
    const qint64 sessionId = m_workspace->session.id;
    // Who measures with which device and calibration: recorded with the session as its
    // trials are captured.
    const storage::WriteResult e = session::recordSessionEquipment(
        *m_records, sessionId, m_workspace->examiner.isEmpty() ? m_examiner : QString(),
        m_deviceSerial, m_calibration.usableId());
    if (!e) m_window.notice()->showNotice(e.error, ui::NoticeBar::Level::Error);
    const storage::WriteResult r =
        m_records->beginTrial(sessionId, toStorage(kind), QDateTime::currentMSecsSinceEpoch());
    if (r) {
      trialId = r.id;
      m_writer = std::make_unique<storage::CaptureWriter>(m_databaseConfig, trialId);
      connect(m_writer.get(), &storage::CaptureWriter::failed, this, [this](const QString& m) {
        m_window.notice()->showNotice(tr("Storing the trial failed: %1").arg(m),
                                      ui::NoticeBar::Level::Error);
      });
    } else {
      m_window.notice()->showNotice(r.error, ui::NoticeBar::Level::Error);
    }
    refreshWorkspace();
  }
  m_armedTrial = trialId;
  storage::CaptureWriter* writer = m_writer.get();
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, kind, trialId, writer] { w->arm(kind, trialId, writer); });
}

void SessionController::setSimulatedFault(acquisition::InjectedFault fault, int sensor,
                                          ui::TrialKind trial) {
  QMetaObject::invokeMethod(m_worker, [w = m_worker, fault, sensor, trial] {
    w->setSimulatedFault(fault, sensor, trial);
  });
}

void SessionController::onTrialCaptured(const CapturedTrial& trial) {
  // A trial of a previous session (or a previous arm) that was still on its way is dropped.
  if (trial.trialId != m_armedTrial) return;
  m_lastTrial = trial;
  m_window.captureView()->trialFinished(trial.quality);
  if (m_demo) {
    QTimer::singleShot(400, m_window.captureView(), &ui::CaptureView::accept);
  }
}

void SessionController::onAccept(int /*step*/) {
  if (m_writer) m_writer->finish(storage::TrialStatus::Complete);
  m_writer.reset();
  m_armedTrial = 0;
  if (m_lastTrial) {
    m_accepted.insert(m_accepted.end(), m_lastTrial->poses.begin(), m_lastTrial->poses.end());
  }
  m_lastTrial.reset();
  refreshWorkspace();
}

void SessionController::onRedo(int /*step*/) {
  if (m_writer) m_writer->finish(storage::TrialStatus::Rejected);
  m_writer.reset();
  m_armedTrial = 0;
  m_lastTrial.reset();
}

}  // namespace turmell::app
