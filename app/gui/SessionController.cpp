#include "SessionController.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QLineEdit>
#include <QLocale>
#include <QLoggingCategory>
#include <QMessageBox>
#include <QPageLayout>
#include <QPageSize>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QPushButton>
#include <QSettings>
#include <QTableView>
#include <QTextDocument>
#include <QTimer>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>

#include "EnumMapping.h"
#include "ProgressPreparation.h"
#include "SaveDialog.h"
#include "WizardSource.h"
#include "WorkerPriority.h"
#include "turmell/Version.h"
#include "turmell/acquisition/SerialTransport.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/analysis/Manifold.h"
#include "turmell/analysis/Registration.h"
#include "turmell/analysis/TrialQuality.h"
#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/kinematics/Anthropometry.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportDocument.h"
#include "turmell/report/ReportExport.h"
#include "turmell/session/DeviceCalibration.h"
#include "turmell/storage/Backup.h"
#include "turmell/storage/CalibrationInUse.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/LivePlots.h"
#include "turmell/ui/LiveView.h"
#include "turmell/ui/ManifoldChart.h"
#include "turmell/ui/ManifoldSurfaceView.h"
#include "turmell/ui/NewSessionDialog.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/PatientDialog.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/PlatformView.h"
#include "turmell/ui/ProgressView.h"
#include "turmell/ui/RegistrationWizard.h"
#include "turmell/ui/ReportView.h"
#include "turmell/ui/ResultsView.h"
#include "turmell/ui/SettingsDialog.h"
#include "turmell/ui/StatusBanner.h"
#include "turmell/ui/TrialReviewDialog.h"

namespace turmell::app {

Q_LOGGING_CATEGORY(lcResults, "turmell.gui.results")

namespace {

// A read-only connection of the calling thread (a worker's): the GUI thread's connection
// belongs to it alone.
std::unique_ptr<storage::Database> openReadOnly(const storage::DatabaseConfig& config,
                                                storage::OpenReport* report) {
  return storage::Database::open(config, storage::OpenOptions::asItIs(), report);
}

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

void SessionController::stopCapture() {
  // The link thread lets go of the writer before it is finished here.
  QMetaObject::invokeMethod(m_worker, &LinkWorker::disarm, Qt::BlockingQueuedConnection);
  if (m_writer) m_writer->finish(storage::TrialStatus::Interrupted);
  m_writer.reset();
  m_lastTrial.reset();
  m_armedTrial = 0;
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

void SessionController::showStoredResult(qint64 id) {
  if (!m_records || !m_workspace) return;
  const storage::Result* result = nullptr;
  for (const storage::Result& r : m_workspace->results)
    if (r.id == id) result = &r;
  if (!result) return;
  // The tables at once; the chart and the surface (θ by inverse kinematics of every pose) from
  // a worker. The poses are read here, on the thread that owns the connection.
  ui::ResultsView* view = m_window.resultsView();
  ui::AnalysisResult shown = toUi(*result);
  const std::optional<storage::Result> other = otherSideResult();
  shown.clinical = clinicalFor(*result, other);
  view->setResult(shown);
  std::vector<ui::ResultHistoryEntry> history;
  for (const storage::Result& r : m_workspace->results)
    history.push_back({r.id, r.computedAt, r.softwareVersion, r.method});
  view->setHistory(history, id);
  showOtherSide(other);
  m_window.reportView()->setExportEnabled(true);
  if (id == m_workspace->newestResult()->id) showReportPreview();
  const storage::DatabaseConfig config = m_databaseConfig;
  const qint64 sessionId = m_workspace->session.id;
  const quint64 generation = m_generation;
  auto* watcher = new QFutureWatcher<PreparedResult>(this);
  connect(watcher, &QFutureWatcher<PreparedResult>::finished, this, [this, watcher] {
    const PreparedResult prepared = watcher->result();
    watcher->deleteLater();
    if (prepared.generation != m_generation) return;  // another session is on screen
    applyPrepared(prepared);
  });
  watcher->setFuture(
      QtConcurrent::run(&m_background, [stored = *result, config, sessionId, generation] {
        runBelowGuiPriority();
        const session::SessionInput input = readInputOffGuiThread(config, sessionId);
        if (!input.ok()) qCWarning(lcResults) << "stored result without its poses:" << input.error;
        PreparedResult p = prepareStored(stored, input);
        p.generation = generation;
        return p;
      }));
}

void SessionController::applyPrepared(const PreparedResult& prepared) {
  ui::ResultsView* view = m_window.resultsView();
  ui::AnalysisResult shown = prepared.shown;
  const std::optional<storage::Result> other = otherSideResult();
  if (m_workspace) {
    for (const storage::Result& r : m_workspace->results)
      if (r.id == shown.resultId) shown.clinical = clinicalFor(r, other);
  }
  view->setResult(shown);
  view->chart()->clearPicks();
  view->chart()->setData(prepared.chart);
  view->surface()->setData(prepared.surface);
  m_model = prepared.model;
  std::optional<ui::AxisLine> tc, st;
  if (prepared.model) {
    tc = ui::AxisLine{prepared.model->tc.point_mm, prepared.model->tc.direction};
    st = ui::AxisLine{prepared.model->st.point_mm, prepared.model->st.direction};
  }
  std::optional<Eigen::Vector3d> mmp, mlp;
  if (m_workspace && m_workspace->registration) {
    mmp = m_workspace->registration->mmp_mm;
    mlp = m_workspace->registration->mlp_mm;
  }
  QMetaObject::invokeMethod(m_worker,
                            [w = m_worker, mmp, mlp, tc, st] { w->setOverlay(mmp, mlp, tc, st); });
  showOtherSide(other);
  emit resultShown(prepared.shown.resultId);
}

std::optional<storage::Result> SessionController::otherSideResult() const {
  // The newest result of the patient's sessions of the other ankle.
  if (!m_records || !m_workspace) return std::nullopt;
  std::optional<storage::Result> other;
  for (const storage::Session& s : m_records->sessionsOfPatient(m_workspace->patient.id)) {
    if (s.side == m_workspace->session.side) continue;
    for (const storage::Result& r : m_records->resultsOfSession(s.id))
      if (!other || r.computedAt > other->computedAt) other = r;
  }
  return other;
}

ui::ClinicalView SessionController::clinicalFor(const storage::Result& result,
                                                const std::optional<storage::Result>& other) const {
  return clinicalView(result, m_workspace->session.side, other, m_workspace->patient.involvedSide);
}

void SessionController::showOtherSide(const std::optional<storage::Result>& other) {
  // Left/right: the newest result of the patient's sessions of the other ankle.
  if (!m_records || !m_workspace || !m_window.resultsView()->hasResult()) return;
  std::optional<ui::AnalysisResult> otherShown;
  if (other) {
    otherShown = toUi(*other);
    otherShown->clinical =
        clinicalView(*other,
                     m_workspace->session.side == storage::Side::Left ? storage::Side::Right
                                                                      : storage::Side::Left,
                     std::nullopt, std::nullopt);
  }
  m_window.resultsView()->setOtherSide(toUi(m_workspace->session.side), otherShown);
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

void SessionController::connectTo(const ui::ConnectionRequest& request) {
  // The demo's records (one single-user administrator, a published password) are for the
  // simulated device: a patient measured on the real device belongs in records with accounts,
  // as `turmell-cli capture --port` refuses too.
  if (request.kind == ui::LinkKind::Device && m_access == storage::AccessMode::SingleUser) {
    m_window.notice()->showNotice(
        tr("These are the demo's records, for the simulated device only: measure patients on "
           "the device in records with accounts (choose them in File ▸ Settings…, then start "
           "Turmell again)."),
        ui::NoticeBar::Level::Warning);
    return;
  }
  m_lastConnection = request;
  m_window.notice()->clearNotice();
  m_deviceSerial.clear();  // until the device announces itself (then the calibration is found)
  switch (request.kind) {
    case ui::LinkKind::Simulated:
      QMetaObject::invokeMethod(m_worker, [w = m_worker] { w->openSimulated(false); });
      break;
    case ui::LinkKind::Device:
      m_settings.lastPort = request.port;
      m_settings.lastBaud = request.baud;
      QMetaObject::invokeMethod(
          m_worker, [w = m_worker, request] { w->openSerial(request.port, request.baud); });
      break;
    case ui::LinkKind::Replay:
      QMetaObject::invokeMethod(m_worker,
                                [w = m_worker, request] { w->openReplay(request.replayFile); });
      break;
    case ui::LinkKind::Disconnected:
      break;
  }
  if (request.kind == ui::LinkKind::Replay) loadCalibrationInUse(true);
}

QString SessionController::deviceSerial() const {
  if (!m_deviceSerial.isEmpty()) return m_deviceSerial;
  return m_nominalProfile ? m_nominalProfile->serial : m_profile.serial;
}

Q_LOGGING_CATEGORY(lcCalibration, "turmell.gui.calibration")

void SessionController::loadCalibrationInUse(bool connecting) {
  if (!m_nominalProfile) m_nominalProfile = m_profile;
  const QString serial = deviceSerial();
  m_calibration = {};
  m_calibration.deviceSerial = serial;
  if (m_records) {
    const QDateTime now = QDateTime::currentDateTimeUtc();
    // Nothing connected: the serial is the profile's, the device expected here.
    const bool connected =
        !m_deviceSerial.isEmpty() || m_linkStatus.kind != ui::LinkKind::Disconnected;
    m_calibration = session::findCalibrationInUse(*m_records, serial, now,
                                                  m_settings.calibrationMaxAgeDays, connected);
    if (!m_calibration.usable() && m_demo && connecting &&
        m_lastConnection.kind == ui::LinkKind::Simulated) {
      storeDemoCalibration(serial);
      m_calibration =
          session::findCalibrationInUse(*m_records, serial, now, m_settings.calibrationMaxAgeDays);
    }
  }
  QString problem;
  std::optional<device::DeviceProfile> profile =
      session::profileForChoice(*m_nominalProfile, m_calibration, &problem);
  if (!profile) {
    m_window.notice()->showNotice(
        tr("The stored calibration cannot be used (%1); the device is not calibrated.")
            .arg(problem),
        ui::NoticeBar::Level::Warning);
    m_calibration.calibration.reset();
    profile = *m_nominalProfile;
  }
  m_profile = *profile;
  QMetaObject::invokeMethod(m_worker, [w = m_worker, p = *profile] { w->setProfile(p); });
  // The IMU rest check of the same calibration: the cross-check's gyro biases.
  std::array<Eigen::Vector3d, 2> biases{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (m_calibration.usable()) {
    for (std::size_t k = 0; k < biases.size(); ++k) {
      if (m_calibration.calibration->imus[k])
        biases[k] = m_calibration.calibration->imus[k]->gyroBias_dps;
    }
  }
  QMetaObject::invokeMethod(m_worker, [w = m_worker, biases] { w->setGyroBiases(biases); });

  if (m_calibration.calibration) {
    const storage::CalibrationWarning& warning = m_calibration.warning;
    if (warning.any()) qCWarning(lcCalibration).noquote() << warning.message;
    if (warning.otherDevice) {
      m_window.notice()->showNotice(
          tr("The only calibration on record belongs to device %1, not to %2: calibrate this "
             "device (Device ▸ Calibrate) before measuring.")
              .arg(m_calibration.calibrationSerial, serial),
          ui::NoticeBar::Level::Warning);
    } else if (warning.tooOld) {
      m_window.notice()->showNotice(
          tr("The calibration in use is %n day(s) old, older than the %1-day limit: recalibrate "
             "the device (Device ▸ Calibrate).",
             nullptr, warning.ageDays)
              .arg(m_settings.calibrationMaxAgeDays),
          ui::NoticeBar::Level::Warning);
    }
  } else if (connecting) {
    qCWarning(lcCalibration).noquote() << "device" << serial << "is not calibrated";
    m_window.notice()->showNotice(tr("Device %1 is not calibrated: run Device ▸ Calibrate before "
                                     "measuring.")
                                      .arg(serial),
                                  ui::NoticeBar::Level::Warning);
  }
  updateContext();
}

void SessionController::storeDemoCalibration(const QString& serial) {
  // The demo's simulated device has the sensors of acquisition::simulatedTrueCalibration; a
  // real calibration with the wizard finds the same values (tests/ui/CalibrationWizardTest).
  device::DeviceProfile truth = *m_nominalProfile;
  const auto calibration =
      acquisition::simulatedTrueCalibration(*m_nominalProfile, LinkWorker::kSimulatorSeed);
  for (std::size_t i = 0; i < truth.sensors.size(); ++i) {
    truth.sensors[i].calibration = calibration[i];
  }
  const auto device = m_records->ensureDevice(serial, QString::fromUtf8(device::toJson(truth)));
  if (!device) return;
  storage::Calibration c = storage::calibrationRecord(truth);
  c.deviceId = device.id;
  if (const auto examiner = m_records->ensureExaminer(tr("Demo examiner")))
    c.examinerId = examiner.id;
  c.calibratedAt = QDateTime::currentDateTimeUtc();
  const auto biases = acquisition::simulatedGyroBiases(LinkWorker::kSimulatorSeed);
  for (std::size_t k = 0; k < 2; ++k) {
    storage::ImuCalibration imu;
    imu.gyroBias_dps = biases[k];
    imu.gravity_g = 1.0;
    c.imus[k] = imu;
  }
  const auto w = m_records->addCalibration(c);
  if (!w) m_window.notice()->showNotice(w.error, ui::NoticeBar::Level::Error);
}

void SessionController::openCalibrationWizard() {
  if (m_linkStatus.kind == ui::LinkKind::Disconnected) {
    m_window.notice()->showNotice(tr("Connect the device (or the simulated device) first: the "
                                     "calibration reads its sensors."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  if (!m_nominalProfile) m_nominalProfile = m_profile;
  auto* wizard = new ui::CalibrationWizard(
      *new WizardSource(m_worker, m_linkStatus.kind == ui::LinkKind::Simulated, deviceSerial()),
      m_profile, &m_window);
  wizard->source().setParent(wizard);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->setRecords(m_records.get());
  connect(wizard, &ui::CalibrationWizard::calibrationStored, this,
          [this](const ui::CalibrationOutcome& outcome) {
            if (m_records) {
              loadCalibrationInUse();
            } else {
              m_profile = outcome.calibratedProfile;
              const device::DeviceProfile p = m_profile;
              QMetaObject::invokeMethod(m_worker, [w = m_worker, p] { w->setProfile(p); });
              storage::Calibration c;
              c.calibratedAt = outcome.calibratedAt;
              m_calibration = {};
              m_calibration.deviceSerial = outcome.deviceSerial;
              m_calibration.calibrationSerial = outcome.deviceSerial;
              m_calibration.calibration = c;
              updateContext();
            }
            m_window.notice()->showNotice(tr("The new calibration is stored and in use."),
                                          ui::NoticeBar::Level::Info);
          });
  wizard->open();
}

void SessionController::openRegistrationWizard() {
  if (!m_workspace) {
    m_window.notice()->showNotice(tr("Select or create a session first: the registration "
                                     "belongs to the session."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  if (m_linkStatus.kind == ui::LinkKind::Disconnected) {
    m_window.notice()->showNotice(tr("Connect the device (or the simulated device) first: the "
                                     "registration reads its sensors."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  if (!m_nominalProfile) m_nominalProfile = m_profile;
  kinematics::Anthropometry anthropometry;
  if (m_patient && m_patient->height_mm) anthropometry.height_mm = *m_patient->height_mm;
  auto* wizard = new ui::RegistrationWizard(
      *new WizardSource(m_worker, m_linkStatus.kind == ui::LinkKind::Simulated, deviceSerial()),
      m_profile, anthropometry, &m_window);
  wizard->source().setParent(wizard);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->setRecords(m_records.get(), m_workspace->session.id);
  connect(wizard, &ui::RegistrationWizard::registrationStored, this,
          [this](const ui::RegistrationOutcome& o) {
            const auto mmp = o.registration->mmp_base_mm;
            const auto mlp = o.registration->mlp_base_mm;
            const auto tc = o.tcInitial;
            const auto st = o.stInitial;
            QMetaObject::invokeMethod(
                m_worker, [w = m_worker, mmp, mlp, tc, st] { w->setOverlay(mmp, mlp, tc, st); });
            refreshWorkspace();
            m_window.notice()->showNotice(tr("The malleoli are registered with this session."),
                                          ui::NoticeBar::Level::Info);
          });
  wizard->open();
}

void SessionController::newPatient() {
  if (!m_records) return;
  ui::PatientDialog dialog(storage::Patient{}, &m_window);
  // Through the model: one row is inserted (a full reload of a large clinic's list would
  // block the UI). A refusal (a duplicate identifier) keeps the form open with the reason.
  if (m_modelRecords != m_records.get()) reloadPatients();  // models over these records
  while (dialog.exec() == QDialog::Accepted) {
    const storage::WriteResult r = m_patientModel->addPatient(dialog.patient());
    if (r) {
      selectPatient(r.id);
      return;
    }
    dialog.showStoreError(r.error);
  }
}

void SessionController::editPatient() {
  if (!m_records || !m_patient) return;
  const std::optional<storage::Patient> current = m_records->patient(m_patient->id);
  if (!current) return;
  ui::PatientDialog dialog(*current, &m_window);
  while (dialog.exec() == QDialog::Accepted) {
    const storage::WriteResult r = m_records->updatePatient(dialog.patient());
    if (r) {
      m_patient = m_records->patient(current->id);
      reloadPatients();
      refreshWorkspace();
      updateContext();
      refreshProgress();  // the involved side may have changed
      m_window.notice()->showNotice(tr("The record of %1 is saved.").arg(m_patient->name),
                                    ui::NoticeBar::Level::Info);
      return;
    }
    dialog.showStoreError(r.error);
  }
}

void SessionController::removeOrArchivePatient() {
  if (!m_records || !m_patient) return;
  const storage::Patient patient = *m_patient;
  const std::size_t sessions = m_records->sessionsOfPatient(patient.id).size();
  QMessageBox box(&m_window);
  box.setObjectName(QStringLiteral("removePatientBox"));
  box.setIcon(QMessageBox::Question);
  box.setWindowTitle(tr("Archive or delete patient"));
  storage::WriteResult r;
  QString done;
  if (patient.archivedAt.isValid()) {
    box.setText(tr("%1 is archived since %2. Take the patient out of the archive?")
                    .arg(patient.name, ui::formatLocalDateTime(patient.archivedAt)));
    box.setStandardButtons(QMessageBox::Yes | QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Yes) return;
    r = m_records->archivePatient(patient.id, false);
    done = tr("%1 is out of the archive.").arg(patient.name);
  } else if (sessions > 0) {
    box.setText(tr("%1 has %n session(s). A patient with sessions is never deleted: archive the "
                   "patient? Every record is kept and the archive can be undone.",
                   nullptr, static_cast<int>(sessions))
                    .arg(patient.name));
    box.setStandardButtons(QMessageBox::Yes | QMessageBox::Cancel);
    box.button(QMessageBox::Yes)->setText(tr("&Archive"));
    if (box.exec() != QMessageBox::Yes) return;
    r = m_records->archivePatient(patient.id, true);
    done = tr("%1 is archived.").arg(patient.name);
  } else {
    box.setIcon(QMessageBox::Warning);
    box.setText(tr("Delete %1 (%2)? The patient has no session. This cannot be undone; it is "
                   "recorded in the audit log.")
                    .arg(patient.name, patient.identifier));
    box.setStandardButtons(QMessageBox::Yes | QMessageBox::Cancel);
    box.button(QMessageBox::Yes)->setText(tr("&Delete"));
    box.setDefaultButton(QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Yes) return;
    r = m_records->removePatient(patient.id);
    done = tr("%1 is deleted.").arg(patient.name);
  }
  if (!r) {
    m_window.notice()->showNotice(r.error, ui::NoticeBar::Level::Error);
    return;
  }
  reloadPatients();
  if (m_records->patient(patient.id))
    selectPatient(patient.id);
  else {
    m_patient.reset();
    reloadSessions();
    setWorkspace(nullptr);
  }
  m_window.notice()->showNotice(done, ui::NoticeBar::Level::Info);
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

void SessionController::resetLiveRange(ui::TrialKind kind) {
  m_liveKind = kind;
  m_liveRange_deg.reset();
  QString source, why;
  if (!liveModel(&source, &why)) m_window.captureView()->setLiveAngles(std::nullopt, why);
}

const analysis::TwoAxisModel* SessionController::liveModel(QString* source, QString* why) {
  if (m_model) {
    *source = tr("last fit of this session");
    return &*m_model;
  }
  if (!m_workspace) {
    *why = tr("Live angles need a session.");
    return nullptr;
  }
  if (m_registrationModelGeneration != m_generation) {
    m_registrationModelGeneration = m_generation;
    m_registrationModel.reset();
    if (m_workspace->registration && m_records) {
      // The neutral pose: the mean of the session's first included neutral trial.
      std::vector<kinematics::PlatformPoints> neutral;
      for (const storage::Trial& t : m_workspace->trials) {
        if (t.kind != storage::TrialKind::Neutral || t.status != storage::TrialStatus::Complete ||
            t.excluded)
          continue;
        for (const storage::PoseRecord& p : m_records->poses(t.id)) {
          if (p.status != storage::PoseStatus::Ok) continue;
          kinematics::PlatformPoints pts;
          pts.A = p.A_mm;
          pts.B = p.B_mm;
          pts.C = p.C_mm;
          pts.PM = (p.A_mm + p.B_mm + p.C_mm) / 3.0;
          neutral.push_back(pts);
        }
        break;
      }
      const std::optional<kinematics::PlatformPoints> mean = analysis::meanPose(neutral);
      const analysis::RegistrationResult r = analysis::computeRegistration(
          m_workspace->registration->mmp_mm, m_workspace->registration->mlp_mm,
          kinematics::Anthropometry{});
      if (mean && r.ok) {
        analysis::TwoAxisModel m;
        m.tc = geometry::Line{r.estimate.r1, r.estimate.omega1.normalized()};
        m.st = geometry::Line{r.estimate.r2, r.estimate.omega2.normalized()};
        m.neutral = *mean;
        m_registrationModel = m;
      }
    }
  }
  if (m_registrationModel) {
    *source = tr("registration's initial axes (before the first fit)");
    return &*m_registrationModel;
  }
  *why = !m_workspace->registration
             ? tr("Live angles appear once the malleoli are registered (or after a fit).")
             : tr("Live angles appear after the neutral trial.");
  return nullptr;
}

void SessionController::updateLiveAngles(const ui::PlatformViewState& view) {
  if (!view.platform_base_mm) return;
  QString source, why;
  const analysis::TwoAxisModel* model = liveModel(&source, &why);
  if (!model) return;
  const auto& v = *view.platform_base_mm;
  kinematics::PlatformPoints observed;
  observed.A = v[0];
  observed.B = v[1];
  observed.C = v[2];
  observed.PM = v[3];
  const std::optional<analysis::JointAngles> a =
      analysis::inverseKinematics(*model, observed, m_liveStart_deg);
  if (!a) return;
  m_liveStart_deg = {a->theta1_deg, a->theta2_deg};
  const double along = m_liveKind == ui::TrialKind::Inversion ? a->theta2_deg : a->theta1_deg;
  if (!m_liveRange_deg)
    m_liveRange_deg = std::pair{along, along};
  else
    m_liveRange_deg = std::pair{std::min(m_liveRange_deg->first, along),
                                std::max(m_liveRange_deg->second, along)};
  ui::CaptureView::LiveAngles live;
  live.theta1_deg = a->theta1_deg;
  live.theta2_deg = a->theta2_deg;
  live.reachedMin_deg = m_liveRange_deg->first;
  live.reachedMax_deg = m_liveRange_deg->second;
  live.targetRange_deg =
      m_liveKind == ui::TrialKind::Neutral ? 0.0 : ui::TrialQuality{}.minRange_deg;
  live.source = source;
  m_window.captureView()->setLiveAngles(live);
}

void SessionController::backupDatabase() {
  if (!m_database || !administering(tr("back up or restore the records"))) return;
  QFileDialog dialog(&m_window, tr("Back up the records database"));
  dialog.setObjectName(QStringLiteral("backupDialog"));
  dialog.setOption(QFileDialog::DontUseNativeDialog);
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setNameFilter(tr("Turmell databases (*.sqlite)"));
  dialog.setDefaultSuffix(QStringLiteral("sqlite"));
  dialog.selectFile(
      QStringLiteral("turmell-backup-%1.sqlite").arg(QDate::currentDate().toString(Qt::ISODate)));
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
  const QString path = dialog.selectedFiles().constFirst();
  const storage::BackupReport r = storage::backupDatabase(*m_database, path);
  if (r.ok)
    m_window.notice()->showNotice(
        tr("Backed up to %1 (checked).").arg(QDir::toNativeSeparators(path)),
        ui::NoticeBar::Level::Info);
  else
    m_window.notice()->showNotice(tr("No backup written: %1").arg(r.message),
                                  ui::NoticeBar::Level::Error);
}

void SessionController::restoreDatabase() {
  if (!m_database || !administering(tr("back up or restore the records"))) return;
  if (m_databaseConfig.backend != storage::Backend::Sqlite) {
    m_window.notice()->showNotice(
        tr("A clinic server database is backed up and restored on the server (pg_dump)."),
        ui::NoticeBar::Level::Info);
    return;
  }
  if (m_writer) {
    m_window.notice()->showNotice(tr("Finish or stop the trial being captured first."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  const QString backup = askOpenPath(&m_window, tr("Restore the records database from a backup"),
                                     tr("Turmell databases (*.sqlite *.bak);;All files (*)"),
                                     QStringLiteral("restoreDialog"));
  if (backup.isEmpty()) return;
  QMessageBox confirm(QMessageBox::Warning, tr("Restore database"),
                      tr("Replace every record of %1 with the backup %2? The current file is "
                         "kept as %1.before-restore.")
                          .arg(QDir::toNativeSeparators(m_databaseConfig.sqlitePath),
                               QDir::toNativeSeparators(backup)),
                      QMessageBox::Yes | QMessageBox::Cancel, &m_window);
  confirm.setObjectName(QStringLiteral("restoreConfirmBox"));
  confirm.setDefaultButton(QMessageBox::Cancel);
  if (confirm.exec() != QMessageBox::Yes) return;
  // Closed here before the file is replaced (the restore refuses an open target), then opened
  // again: every view starts from the restored records.
  setWorkspace(nullptr);
  m_patient.reset();
  refreshProgress();
  m_patients.setSourceModel(nullptr);
  m_sessions.setSourceModel(nullptr);
  m_patientModel.reset();
  m_sessionModel.reset();
  m_modelRecords = nullptr;
  m_records.reset();
  m_database.reset();
  const storage::BackupReport r = storage::restoreDatabase(backup, m_databaseConfig.sqlitePath);
  QString message;
  const bool reopened = openRecords(&message);
  if (!r.ok)
    m_window.notice()->showNotice(tr("Nothing restored: %1").arg(r.message),
                                  ui::NoticeBar::Level::Error);
  else if (!reopened)
    m_window.notice()->showNotice(
        tr("Restored, but the database cannot be opened: %1").arg(message),
        ui::NoticeBar::Level::Error);
  else
    m_window.notice()->showNotice(
        tr("Restored from %1; the replaced file is kept as .before-restore.")
            .arg(QDir::toNativeSeparators(backup)),
        ui::NoticeBar::Level::Info);
  if (reopened) accountsChanged();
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

void SessionController::editSettings() {
  // The settings hold the clinic's limits (calibration age, trial quality, the idle lock): an
  // administrator's (issue 18).
  if (!administering(tr("change the settings"))) return;
  ui::SettingsDialog dialog(m_settings, &m_window);
  if (dialog.exec() != QDialog::Accepted) return;
  const QString oldLanguage = m_settings.language;
  m_settings = dialog.settings();
  QSettings store;
  m_settings.save(store);
  m_window.banner()->setCalibrationMaxAgeDays(m_settings.calibrationMaxAgeDays);
  m_window.liveView()->plots()->setWindow(m_settings.plotWindow_s);
  m_window.liveView()->plots()->setJerkThreshold(m_settings.jerkThreshold);
  refreshProgress();  // the repeatability may have changed
  updateIdleLock();
  if (m_settings.language != oldLanguage) {
    m_window.notice()->showNotice(tr("The new language is used from the next start."),
                                  ui::NoticeBar::Level::Info);
  }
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

void SessionController::analyse(analysis::FitMethod method, bool comparison) {
  if (m_fit.isRunning()) return;
  // session::analyseSession split across threads: a worker reads the stored poses of the
  // session's accepted trials on a connection of its own (with their IMU checks) and fits them;
  // showResult stores the result, on the GUI thread that owns the database connection. Without a
  // database the in-memory poses of the accepted trials are fitted and nothing is stored.
  std::optional<session::SessionInput> given;
  if (!m_records || !m_workspace) {
    if (m_accepted.empty()) {
      m_window.notice()->showNotice(tr("No accepted trials in this session yet: capture first."),
                                    ui::NoticeBar::Level::Info);
      return;
    }
    given.emplace();
    given->poses = m_accepted;
  }
  m_cancelFit = false;
  m_fitProgress_permille = 0;
  m_fitIsComparison = comparison;
  m_window.resultsView()->setFitProgress(0.0);
  analysis::FitOptions options;
  options.method = method;
  options.progress = [this](double fraction, const QString&) {
    m_fitProgress_permille = static_cast<int>(fraction * 1000.0);
    return !m_cancelFit.load();
  };
  m_fitSessionId = m_workspace ? m_workspace->session.id : 0;
  // The worker fits and then prepares everything heavy the views need (prepareFit), so the
  // GUI thread only copies finished data into them.
  const quint64 generation = m_generation;
  const storage::DatabaseConfig config = m_databaseConfig;
  const qint64 sessionId = m_fitSessionId;
  m_fit.setFuture(QtConcurrent::run(&m_background, [given, config, sessionId, options, comparison,
                                                    generation] {
    runBelowGuiPriority();
    const session::SessionInput input = given ? *given : readInputOffGuiThread(config, sessionId);
    PreparedResult p;
    if (!input.ok()) {
      p.inputProblem = input.error;
    } else if (input.poses.empty()) {
      p.inputProblem =
          SessionController::tr("No accepted trials in this session yet: capture first.");
      p.inputProblemIsInfo = true;
    } else {
      p = prepareFit(analysis::fitAnkleAxes(input.poses, options), input, options, comparison);
    }
    p.generation = generation;
    return p;
  }));
}

void SessionController::onFitDone() {
  const PreparedResult prepared = m_fit.result();
  if (prepared.generation != m_generation) return;  // fitted for a session no longer shown
  m_window.resultsView()->setFitProgress(std::nullopt);
  if (!prepared.inputProblem.isEmpty()) {
    m_window.notice()->showNotice(prepared.inputProblem, prepared.inputProblemIsInfo
                                                             ? ui::NoticeBar::Level::Info
                                                             : ui::NoticeBar::Level::Error);
    if (m_demo) emit demoFinished(false);
    return;
  }
  if (!prepared.fit || !prepared.fit->ok()) {
    m_window.notice()->showNotice(
        prepared.fit && prepared.fit->status == analysis::FitStatus::Cancelled
            ? tr("The fit was cancelled.")
            : tr("The fit failed: %1").arg(prepared.fit ? prepared.fit->message : QString()),
        ui::NoticeBar::Level::Warning);
    if (m_demo) emit demoFinished(false);
    return;
  }
  showResult(prepared, m_fitIsComparison);
}

void SessionController::showResult(const PreparedResult& prepared, bool comparison) {
  ui::ResultsView* view = m_window.resultsView();
  if (comparison) {
    view->setComparisonMethodResult(prepared.shown);
    return;
  }
  PreparedResult shown = prepared;
  // The result is part of the session's record: what session::analyseSession stores. Earlier
  // results stay, listed in the history.
  if (m_records && m_workspace && prepared.toStore && m_fitSessionId == m_workspace->session.id) {
    const storage::WriteResult w = m_records->addResult(*prepared.toStore);
    if (!w) {
      m_window.notice()->showNotice(w.error, ui::NoticeBar::Level::Error);
    } else {
      shown.shown.resultId = w.id;
      shown.shown.computedAt = prepared.toStore->computedAt;
      shown.shown.softwareVersion = prepared.toStore->softwareVersion;
      refreshWorkspace();
      refreshProgress();
      std::vector<ui::ResultHistoryEntry> history;
      for (const storage::Result& r : m_workspace->results)
        history.push_back({r.id, r.computedAt, r.softwareVersion, r.method});
      view->setHistory(history, w.id);
    }
  }
  applyPrepared(shown);
  m_window.reportView()->setExportEnabled(true);
  showReportPreview();

  if (m_demo) {
    m_window.showView(ui::MainWindow::View::Results);
    // Show a geodesic across the visited region, as a physiotherapist's two clicks would: from
    // the extreme flexion sample to the extreme inversion sample of the trials.
    ui::ManifoldChart* c = view->chart();
    if (prepared.demoPickFlexion_deg && prepared.demoPickInversion_deg) {
      c->pick(*prepared.demoPickFlexion_deg);
      c->pick(*prepared.demoPickInversion_deg);
    } else {
      emit demoFinished(true);  // no trajectories of both kinds: nothing to click
    }
  }
}

void SessionController::showGeodesic(const QPointF& from, const QPointF& to) {
  if (!m_model) return;
  const analysis::TwoAxisModel model = *m_model;
  const quint64 generation = m_generation;
  auto* watcher = new QFutureWatcher<std::optional<analysis::Geodesic>>(this);
  connect(watcher, &QFutureWatcher<std::optional<analysis::Geodesic>>::finished, this,
          [this, watcher, generation] {
            const std::optional<analysis::Geodesic> g = watcher->result();
            watcher->deleteLater();
            if (generation != m_generation) return;  // another session is on screen
            if (!g) {
              m_window.notice()->showNotice(tr("No geodesic found between these points."),
                                            ui::NoticeBar::Level::Info);
            } else {
              QVector<QPointF> path;
              for (const Eigen::Vector2d& p : g->chart_deg) path.append(QPointF(p.x(), p.y()));
              m_window.resultsView()->chart()->setGeodesic(path, g->length_mm);
            }
            if (m_demo) emit demoFinished(true);
          });
  watcher->setFuture(QtConcurrent::run(&m_background, [model, from, to] {
    runBelowGuiPriority();
    return analysis::geodesic(model, Eigen::Vector2d(from.x(), from.y()),
                              Eigen::Vector2d(to.x(), to.y()));
  }));
}

}  // namespace turmell::app
