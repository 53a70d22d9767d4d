#include "SessionController.h"

#include <QFutureWatcher>
#include <QLineEdit>
#include <QTableView>
#include <QTimer>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>

#include "EnumMapping.h"
#include "ProgressPreparation.h"
#include "WorkerPriority.h"
#include "turmell/acquisition/SerialTransport.h"
#include "turmell/analysis/Manifold.h"
#include "turmell/analysis/Registration.h"
#include "turmell/analysis/TrialQuality.h"
#include "turmell/storage/CalibrationInUse.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/LivePlots.h"
#include "turmell/ui/LiveView.h"
#include "turmell/ui/ManifoldChart.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/PlatformView.h"
#include "turmell/ui/ProgressView.h"
#include "turmell/ui/RegistrationWizard.h"
#include "turmell/ui/ReportView.h"
#include "turmell/ui/ResultsView.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::app {

namespace {

// A read-only connection of the calling thread (a worker's): the GUI thread's connection
// belongs to it alone.
std::unique_ptr<storage::Database> openReadOnly(const storage::DatabaseConfig& config,
                                                storage::OpenReport* report) {
  return storage::Database::open(config, storage::OpenOptions::asItIs(), report);
}

}  // namespace

// The session's accepted poses, read on a worker's own connection: reading a trial runs its
// IMU check (session::usedTrialPoses), some hundred milliseconds for a session not yet read in
// this process: too long for the GUI thread.
session::SessionInput SessionController::readInputOffGuiThread(
    const storage::DatabaseConfig& config, qint64 sessionId) {
  storage::OpenReport report;
  const auto db = openReadOnly(config, &report);
  if (!db) {
    session::SessionInput in;
    in.sessionId = sessionId;
    in.error = tr("The session cannot be read: %1").arg(report.message);
    return in;
  }
  storage::ClinicalRecords records(*db);
  return session::readSessionInput(records, sessionId);
}

SessionController::SessionController(ui::MainWindow& window, ui::AppSettings settings,
                                     storage::DatabaseConfig database,
                                     device::DeviceProfile profile, QObject* parent)
    : QObject(parent),
      m_window(window),
      m_settings(std::move(settings)),
      m_databaseConfig(std::move(database)),
      m_profile(std::move(profile)) {
  qRegisterMetaType<LiveBatch>();
  qRegisterMetaType<CapturedTrial>();
  qRegisterMetaType<ui::TrialKind>();
  qRegisterMetaType<ui::TrialQuality>();
  qRegisterMetaType<ui::ImuCheck>();

  m_window.patientPanel()->setPatientsModel(&m_patients);
  m_window.patientPanel()->setSessionsModel(&m_sessions);
  m_window.banner()->setCalibrationMaxAgeDays(m_settings.calibrationMaxAgeDays);

  ui::LivePlots* plots = m_window.liveView()->plots();
  QStringList ids;
  for (const auto& s : m_profile.sensors) ids << s.id;
  plots->setWireIds(ids);
  plots->setWindow(m_settings.plotWindow_s);
  plots->setJerkThreshold(m_settings.jerkThreshold);
  m_window.captureView()->setPlan(m_settings.neutralTrials, m_settings.trialsPerKind);

  // The device link lives on its own thread.
  acquisition::JerkTriggerOptions trigger;
  trigger.startThreshold_gps = m_settings.jerkThreshold;
  trigger.stopThreshold_gps = std::min(trigger.stopThreshold_gps, m_settings.jerkThreshold);
  trigger.hold_ms = m_settings.jerkHold_ms;
  m_worker = new LinkWorker(m_profile, trigger);
  m_worker->moveToThread(&m_linkThread);
  connect(&m_linkThread, &QThread::finished, m_worker, &QObject::deleteLater);
  m_linkThread.setObjectName(QStringLiteral("turmell-link"));
  m_linkThread.start();

  connect(m_worker, &LinkWorker::batch, this, [this](const LiveBatch& b) {
    ui::LivePlots* p = m_window.liveView()->plots();
    for (const ui::LiveSample& s : b.samples) p->addSample(s);
    m_window.liveView()->platformView()->setState(b.view);
    if (m_armedTrial != 0) updateLiveAngles(b.view);
    m_linkStatus = b.link;
    m_window.setLinkStatus(b.link);
  });
  connect(m_worker, &LinkWorker::trialStarted, this, [this](double t) {
    m_window.liveView()->plots()->addTrialMark(t, true);
    resetLiveRange(m_liveKind);
    m_window.captureView()->trialStarted();
  });
  connect(m_worker, &LinkWorker::trialEnded, this,
          [this](double t) { m_window.liveView()->plots()->addTrialMark(t, false); });
  connect(m_worker, &LinkWorker::trialRecording, m_window.captureView(),
          &ui::CaptureView::setRecordingProgress);
  connect(m_worker, &LinkWorker::trialImuCheck, m_window.captureView(),
          &ui::CaptureView::setLiveImuCheck);
  connect(m_worker, &LinkWorker::trialCaptured, this, &SessionController::onTrialCaptured);
  connect(m_worker, &LinkWorker::deviceIdentified, this, [this](const QString& serial) {
    if (serial.isEmpty() || serial == m_deviceSerial) return;
    m_deviceSerial = serial;
    loadCalibrationInUse(true);  // the calibration in use is this device's
  });
  connect(m_worker, &LinkWorker::linkProblem, this, [this](const QString& message, bool lost) {
    m_window.notice()->showNotice(
        message, lost ? ui::NoticeBar::Level::Warning : ui::NoticeBar::Level::Info);
    if (lost) m_window.captureView()->interrupt(message);
  });
  connect(m_worker, &LinkWorker::linkRestored, this, [this] {
    m_window.notice()->showNotice(tr("The device link is back."), ui::NoticeBar::Level::Info);
  });

  // Window actions.
  connect(&m_window, &ui::MainWindow::connectRequested, this, [this] {
    ui::ConnectionDialog dialog(acquisition::SerialTransport::availablePorts(), m_lastConnection,
                                &m_window);
    if (dialog.exec() == QDialog::Accepted) connectTo(dialog.request());
  });
  connect(&m_window, &ui::MainWindow::disconnectRequested, this, [this] {
    QMetaObject::invokeMethod(m_worker, &LinkWorker::close, Qt::QueuedConnection);
  });
  connect(&m_window, &ui::MainWindow::newPatientRequested, this, &SessionController::newPatient);
  connect(&m_window, &ui::MainWindow::editPatientRequested, this, &SessionController::editPatient);
  connect(&m_window, &ui::MainWindow::removePatientRequested, this,
          &SessionController::removeOrArchivePatient);
  connect(&m_window, &ui::MainWindow::reviewTrialsRequested, this,
          &SessionController::reviewTrials);
  connect(&m_window, &ui::MainWindow::backupRequested, this, &SessionController::backupDatabase);
  connect(&m_window, &ui::MainWindow::restoreRequested, this, &SessionController::restoreDatabase);
  connect(&m_window, &ui::MainWindow::printReportRequested, this, &SessionController::printReport);
  connect(&m_window, &ui::MainWindow::exportC3dRequested, this, &SessionController::exportC3d);
  connect(&m_window, &ui::MainWindow::exportOsimRequested, this, &SessionController::exportOsim);
  connect(&m_window, &ui::MainWindow::exportFhirRequested, this, &SessionController::exportFhir);
  connect(&m_window, &ui::MainWindow::newSessionRequested, this, &SessionController::newSession);
  connect(&m_window, &ui::MainWindow::settingsRequested, this, &SessionController::editSettings);
  connect(&m_window, &ui::MainWindow::calibrateRequested, this,
          &SessionController::openCalibrationWizard);
  connect(&m_window, &ui::MainWindow::registerRequested, this,
          &SessionController::openRegistrationWizard);
  connect(&m_window, &ui::MainWindow::analyseRequested, this,
          [this] { analyse(analysis::FitMethod::Poe, false); });
  connect(&m_window, &ui::MainWindow::reportRequested, this, &SessionController::showReportPreview);
  connect(m_window.reportView(), &ui::ReportView::refreshRequested, this,
          &SessionController::showReportPreview);
  connect(m_window.reportView(), &ui::ReportView::exportRequested, this,
          &SessionController::exportFromReportView);
  connect(m_window.progressView(), &ui::ProgressView::progressReportRequested, this,
          &SessionController::exportProgressReport);

  // Patients and sessions.
  connect(m_window.patientPanel(), &ui::PatientPanel::patientSelected, this,
          [this](const QModelIndex& index) {
            selectPatient(index.siblingAtColumn(0).data(model::RecordIdRole).toLongLong());
          });
  connect(m_window.patientPanel(), &ui::PatientPanel::sessionSelected, this,
          [this](const QModelIndex& index) {
            selectSession(index.siblingAtColumn(0).data(model::RecordIdRole).toLongLong());
          });
  connect(m_window.patientPanel()->searchField(), &QLineEdit::textChanged, &m_patients,
          &model::PatientFilterModel::setSearchText);

  // Guided capture.
  ui::CaptureView* capture = m_window.captureView();
  connect(capture, &ui::CaptureView::armRequested, this, &SessionController::onArm);
  connect(capture, &ui::CaptureView::manualStartRequested, m_worker, &LinkWorker::manualStart);
  connect(capture, &ui::CaptureView::manualStopRequested, m_worker, &LinkWorker::manualStop);
  connect(capture, &ui::CaptureView::acceptRequested, this, &SessionController::onAccept);
  connect(capture, &ui::CaptureView::redoRequested, this, &SessionController::onRedo);
  connect(capture, &ui::CaptureView::captureFinished, this, [this] {
    if (!m_demo) return;
    // As the Analyse action does: the Results view shows (its one-time first show, its own Qt3D
    // window, see docs/gui.md "Speed") while the fit runs, not when the result arrives.
    m_window.showView(ui::MainWindow::View::Results);
    analyse(analysis::FitMethod::Poe, false);
  });

  // Analysis.
  connect(&m_fit, &QFutureWatcher<PreparedResult>::finished, this, &SessionController::onFitDone);
  connect(m_window.resultsView(), &ui::ResultsView::cancelFitRequested, this,
          [this] { m_cancelFit = true; });
  connect(m_window.resultsView(), &ui::ResultsView::compareMethodRequested, this,
          [this](const QString& method) {
            analyse(analysis::parseFitMethod(method).value_or(analysis::FitMethod::Circles), true);
          });
  connect(m_window.resultsView()->chart(), &ui::ManifoldChart::geodesicRequested, this,
          &SessionController::showGeodesic);
  connect(m_window.resultsView(), &ui::ResultsView::historyResultRequested, this,
          &SessionController::showStoredResult);
  auto* progressTimer = new QTimer(this);
  progressTimer->setInterval(100);
  connect(progressTimer, &QTimer::timeout, this, [this] {
    if (m_fit.isRunning()) {
      m_window.resultsView()->setFitProgress(m_fitProgress_permille.load() / 1000.0);
    }
  });
  progressTimer->start();
}

SessionController::~SessionController() {
  m_cancelFit = true;
  m_stopDemo = true;
  m_fit.waitForFinished();
  m_contentCheck.waitForFinished();
  if (m_writer) m_writer->finish(storage::TrialStatus::Interrupted);
  QMetaObject::invokeMethod(m_worker, &LinkWorker::close, Qt::BlockingQueuedConnection);
  m_linkThread.quit();
  m_linkThread.wait();
}

bool SessionController::openRecords(QString* message) {
  storage::OpenReport report;
  m_database = storage::Database::open(m_databaseConfig, &report);
  if (!m_database) {
    if (message) *message = report.message;
    return false;
  }
  m_records = std::make_unique<storage::ClinicalRecords>(*m_database);
  reloadPatients();
  loadCalibrationInUse();
  if (!report.recoveredTrials.empty()) offerResume(report.recoveredTrials);
  checkRecordsContent();
  return true;
}

void SessionController::checkRecordsContent() {
  // On a connection of its own, off the GUI thread: reading every sealed trial's samples takes a
  // while in a large clinic, and nothing waits for it. A database changed behind Turmell's back
  // is said before anyone relies on a number from it.
  disconnect(&m_contentCheck, nullptr, this, nullptr);
  connect(&m_contentCheck, &QFutureWatcherBase::finished, this, [this] {
    const storage::ContentReport r = m_contentCheck.result();
    if (r.ok) return;
    if (!r.error.isEmpty()) {
      m_window.notice()->showNotice(
          tr("The records could not be checked against their audit log: %1").arg(r.error),
          ui::NoticeBar::Level::Warning);
    } else if (!r.mismatches.empty()) {
      m_window.notice()->showNotice(
          tr("These records were changed outside Turmell: %n row(s) no longer match the audit "
             "log (first: %1). Do not rely on them before `turmell-cli db check` has been read.",
             "", static_cast<int>(r.mismatches.size()))
              .arg(r.mismatches.front().detail),
          ui::NoticeBar::Level::Error);
    } else {
      m_window.notice()->showNotice(
          tr("%n change(s) to these records were made outside Turmell (direct SQL); "
             "`turmell-cli db check` lists them.",
             "", static_cast<int>(r.directSql.size())),
          ui::NoticeBar::Level::Warning);
    }
  });
  const storage::DatabaseConfig config = m_databaseConfig;
  m_contentCheck.setFuture(QtConcurrent::run([config] {
    // Batch work: at start-up it reads every sealed row while the window first shows.
    runBelowGuiPriority();
    storage::OpenReport report;
    const auto db = openReadOnly(config, &report);
    if (!db) {
      storage::ContentReport r;
      r.error = report.message;
      return r;
    }
    return storage::checkContent(*db);
  }));
}

void SessionController::reloadPatients() {
  if (!m_records) return;
  if (m_modelRecords != m_records.get()) {
    // New records (the database opened): models over them, shown by the panel.
    m_patients.setSourceModel(nullptr);
    m_sessions.setSourceModel(nullptr);
    m_patientModel = std::make_unique<model::PatientListModel>(*m_records);
    m_sessionModel = std::make_unique<model::SessionListModel>(*m_records);
    m_modelRecords = m_records.get();
    m_patients.setSourceModel(m_patientModel.get());
    m_sessions.setSourceModel(m_sessionModel.get());
    QTableView* view = m_window.patientPanel()->patientsView();
    for (int c = 0; c < model::PatientListModel::ColumnCount; ++c) {
      view->setColumnHidden(
          c, c != model::PatientListModel::Name && c != model::PatientListModel::Identifier);
    }
  } else {
    m_patientModel->refresh();
  }
}

void SessionController::reloadSessions() {
  refreshProgress();
  if (!m_sessionModel) return;
  if (m_patient && m_sessionModel->patientId() == m_patient->id) {
    m_sessionModel->refresh();
  } else {
    m_sessionModel->setPatient(m_patient ? m_patient->id : 0);
  }
}

void SessionController::refreshProgress() {
  ui::ProgressView* view = m_window.progressView();
  if (!m_records || !m_patient) {
    view->setProgress({});
    return;
  }
  analysis::Repeatability repeatability;
  repeatability.rom_deg = m_settings.romRepeatability_deg;
  view->setProgress(progressViewState(*m_records, *m_patient, repeatability));
}

QVariant SessionController::SessionLabels::data(const QModelIndex& index, int role) const {
  const auto* sessions = qobject_cast<const model::SessionListModel*>(sourceModel());
  if (!sessions || role != Qt::DisplayRole || index.column() != 0)
    return QIdentityProxyModel::data(index, role);
  // One line per session: when (local time) and which ankle.
  const storage::Session& s = sessions->sessionAt(index.row());
  return SessionController::tr("%1 · %2").arg(ui::formatLocalDateTime(s.startedAt),
                                              ui::StatusBanner::sideName(toUi(s.side)));
}

void SessionController::selectPatient(qint64 id) {
  if (!m_records) return;
  m_patient = m_records->patient(id);
  if (m_patient) auditRead(m_patient->id, QStringLiteral("opened in the application"));
  reloadSessions();
  setWorkspace(nullptr);  // no session of this patient is chosen yet
}

void SessionController::selectSession(qint64 id) {
  if (!m_records) return;
  QString error;
  std::shared_ptr<const session::SessionWorkspace> w =
      session::loadSessionWorkspace(*m_records, id, &error);
  if (!w) {
    m_window.notice()->showNotice(error, ui::NoticeBar::Level::Error);
    setWorkspace(nullptr);
    return;
  }
  if (!m_patient || m_patient->id != w->patient.id) {
    m_patient = w->patient;
    auditRead(m_patient->id, QStringLiteral("opened in the application"));
    reloadSessions();
  }
  setWorkspace(std::move(w));
}

bool SessionController::openSession(qint64 id) {
  if (!m_records) return false;
  const std::optional<storage::Session> s = m_records->session(id);
  if (!s) {
    m_window.notice()->showNotice(tr("Session %1 does not exist.").arg(id),
                                  ui::NoticeBar::Level::Error);
    return false;
  }
  if (m_modelRecords != m_records.get()) reloadPatients();
  m_window.patientPanel()->searchField()->clear();
  const QModelIndex source = m_patientModel->index(m_patientModel->rowOf(s->patientId), 0);
  const QModelIndex row = m_patients.mapFromSource(source);
  if (row.isValid()) m_window.patientPanel()->selectPatientRow(row.row());
  m_patient = m_records->patient(s->patientId);
  reloadSessions();
  for (int r = 0; r < m_sessions.rowCount(); ++r) {
    if (m_sessions.index(r, 0).data(model::RecordIdRole).toLongLong() == id)
      m_window.patientPanel()->selectSessionRow(r);
  }
  if (!m_workspace || m_workspace->session.id != id) selectSession(id);
  return m_workspace && m_workspace->session.id == id;
}

void SessionController::setWorkspace(std::shared_ptr<const session::SessionWorkspace> workspace) {
  stopCapture();
  ++m_generation;
  if (m_fit.isRunning()) m_cancelFit = true;  // its result belongs to the previous session
  m_workspace = std::move(workspace);
  m_accepted.clear();
  m_model.reset();
  m_captureConfirmed = false;
  bindViews();
}

std::vector<ui::CaptureView::Step> SessionController::planSteps() const {
  std::vector<ui::CaptureView::Step> steps;
  const std::vector<storage::Trial> none;
  for (const session::PlanStep& p :
       session::capturePlan(m_settings.neutralTrials, m_settings.trialsPerKind,
                            m_workspace ? m_workspace->trials : none)) {
    ui::CaptureView::Step s;
    s.kind = p.kind == storage::TrialKind::Flexion     ? ui::TrialKind::Flexion
             : p.kind == storage::TrialKind::Inversion ? ui::TrialKind::Inversion
                                                       : ui::TrialKind::Neutral;
    s.repetition = p.repetition;
    if (p.trialId) {
      s.state = ui::CaptureView::StepState::Accepted;
      s.summary = tr("%n sample(s)", nullptr, static_cast<int>(p.samples.value_or(0)));
    }
    steps.push_back(s);
  }
  return steps;
}

void SessionController::bindViews() {
  const session::SessionWorkspace* w = m_workspace.get();
  updateContext();
  m_window.captureView()->setSteps(planSteps());
  ui::ResultsView* results = m_window.resultsView();
  results->clear();
  results->setFitProgress(std::nullopt);
  m_window.reportView()->clearPreview();
  m_window.setAnalysed(w && !w->results.empty());
  // The live 3D view: this session's registration markers, no axes until a result is shown.
  std::optional<Eigen::Vector3d> mmp, mlp;
  if (w && w->registration) {
    mmp = w->registration->mmp_mm;
    mlp = w->registration->mlp_mm;
  }
  // The simulated device measures the ankle of the session on screen.
  const bool left = w && w->session.side == storage::Side::Left;
  QMetaObject::invokeMethod(m_worker, [wk = m_worker, mmp, mlp, left] {
    wk->setSimulatedSide(left);
    wk->setOverlay(mmp, mlp, std::nullopt, std::nullopt);
  });
  emit workspaceBound();
  if (w && w->newestResult()) showStoredResult(w->newestResult()->id);
}

void SessionController::refreshWorkspace() {
  if (!m_records || !m_workspace) return;
  QString error;
  auto w = session::loadSessionWorkspace(*m_records, m_workspace->session.id, &error);
  if (!w) {
    m_window.notice()->showNotice(error, ui::NoticeBar::Level::Error);
    return;
  }
  m_workspace = std::move(w);
  m_registrationModelGeneration = ~quint64{0};  // a new neutral trial or registration
  updateContext();
  m_window.setAnalysed(!m_workspace->results.empty());
}

void SessionController::updateContext() {
  ui::SessionContext c;
  if (m_workspace) {
    c.patientName = m_workspace->patient.name;
    c.patientIdentifier = m_workspace->patient.identifier;
    c.side = toUi(m_workspace->session.side);
    c.examiner = m_workspace->examiner;
    c.simulated = m_workspace->simulated();
  } else if (m_patient) {
    c.patientName = m_patient->name;
    c.patientIdentifier = m_patient->identifier;
  }
  if (m_calibration.calibration) {
    c.calibrationDate = m_calibration.calibration->calibratedAt.toLocalTime();
    c.calibrationDevice = m_calibration.calibrationSerial;
    c.calibrationFromOtherDevice = m_calibration.warning.otherDevice;
  }
  m_window.setContext(c);
}

}  // namespace turmell::app
