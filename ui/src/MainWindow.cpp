#include "turmell/ui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include "turmell/Version.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/LiveView.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/ProgressView.h"
#include "turmell/ui/ReportView.h"
#include "turmell/ui/ResultsView.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(tr("Turmell %1").arg(QString::fromLatin1(kVersion)));

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  m_banner = new StatusBanner(central);
  m_banner->setAutoFillBackground(true);
  QPalette bannerPalette = m_banner->palette();
  bannerPalette.setColor(QPalette::Window, QColor(0xe8, 0xec, 0xf0));
  m_banner->setPalette(bannerPalette);
  m_notice = new NoticeBar(central);
  m_workspace = new QTabWidget(central);
  m_workspace->setObjectName(QStringLiteral("workspace"));
  m_workspace->setDocumentMode(true);
  m_live = new LiveView(m_workspace);
  m_capture = new CaptureView(m_workspace);
  m_results = new ResultsView(m_workspace);
  m_report = new ReportView(m_workspace);
  m_progress = new ProgressView(m_workspace);
  m_workspace->addTab(m_live, tr("Live"));
  m_workspace->addTab(m_capture, tr("Capture"));
  m_workspace->addTab(m_results, tr("Results"));
  m_workspace->addTab(m_report, tr("Report"));
  m_workspace->addTab(m_progress, tr("Progress"));
  layout->addWidget(m_banner);
  layout->addWidget(m_notice);
  layout->addWidget(m_workspace, 1);
  m_lockedNote = new QLabel(tr("Turmell is locked. Sign in again to see the records."), central);
  m_lockedNote->setObjectName(QStringLiteral("lockedNote"));
  m_lockedNote->setAlignment(Qt::AlignCenter);
  m_lockedNote->setVisible(false);
  layout->addWidget(m_lockedNote, 1);
  setCentralWidget(central);

  m_patients = new PatientPanel(this);
  m_dock = new QDockWidget(tr("Patients and sessions"), this);
  m_dock->setObjectName(QStringLiteral("patientsDock"));
  m_dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  m_dock->setWidget(m_patients);
  addDockWidget(Qt::LeftDockWidgetArea, m_dock);
  resizeDocks({m_dock}, {250}, Qt::Horizontal);

  createActions();
  createMenus();
  // The 3D view stays in sight during the capture: its pane moves to the Capture view while
  // that is shown and back to the Live view otherwise.
  connect(m_workspace, &QTabWidget::currentChanged, this, [this](int index) {
    if (static_cast<View>(index) == View::Capture) {
      m_capture->setCompanion(m_live->platformPane());
    } else if (m_capture->companion()) {
      m_capture->setCompanion(nullptr);
      m_live->takeBackPlatformPane();
    }
  });
  connect(m_patients, &PatientPanel::newPatientRequested, this, &MainWindow::newPatientRequested);
  connect(m_patients, &PatientPanel::newSessionRequested, this, &MainWindow::newSessionRequested);

  m_account = new QLabel(this);
  m_account->setObjectName(QStringLiteral("account"));
  statusBar()->addPermanentWidget(m_account);
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
  setContext({});
  setLinkStatus({});
}

QAction* MainWindow::addAction(Action id, const QString& text, const QKeySequence& shortcut,
                               const QString& tip) {
  auto* a = new QAction(text, this);
  a->setShortcut(shortcut);
  if (!tip.isEmpty()) {
    a->setStatusTip(tip);
    a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, shortcut.toString(QKeySequence::NativeText)));
  }
  m_actions[id] = a;
  return a;
}

void MainWindow::createActions() {
  QStyle* s = style();
  addAction(Action::NewPatient, tr("New &patient…"), QKeySequence(tr("Ctrl+N")),
            tr("Add a patient"));
  addAction(Action::EditPatient, tr("&Edit patient…"), QKeySequence(tr("Ctrl+E")),
            tr("Change the selected patient's record"));
  addAction(Action::RemovePatient, tr("Archive or de&lete patient…"), QKeySequence(),
            tr("Archive the selected patient (their records are kept), or delete a patient "
               "without sessions"));
  addAction(Action::NewSession, tr("New &session…"), QKeySequence(tr("Ctrl+Shift+N")),
            tr("Start a session for the selected patient"));
  addAction(Action::BackupDatabase, tr("&Back up database…"), QKeySequence(),
            tr("Write a checked copy of the records database"));
  addAction(Action::RestoreDatabase, tr("&Restore database…"), QKeySequence(),
            tr("Replace the records database with a checked backup"));
  addAction(Action::ReviewTrials, tr("&Trials of this session…"), QKeySequence(tr("Ctrl+T")),
            tr("Include or exclude trials from the analysis, with the reason"));
  addAction(Action::PrintReport, tr("Pr&int report…"), QKeySequence(tr("Ctrl+Shift+P")),
            tr("Print the session report, with a preview"))
      ->setIcon(s->standardIcon(QStyle::SP_FileDialogContentsView));
  addAction(Action::ExportC3d, tr("&C3D trajectories…"), QKeySequence(),
            tr("The accepted trials' platform points and both IMUs as a C3D file, for "
               "motion-analysis software"));
  addAction(Action::ExportC3dPseudonymised, tr("C3D trajectories, ps&eudonymised…"), QKeySequence(),
            tr("The same file with a stable pseudonym as the subject instead of the patient's "
               "record number, for research"));
  addAction(Action::ExportOsim, tr("&OpenSim model with the measured axes…"), QKeySequence(),
            tr("A copy of your OpenSim model whose ankle and subtalar joints turn about this "
               "session's measured axes"));
  addAction(Action::ExportFhir, tr("HL7 &FHIR observations for the health record…"), QKeySequence(),
            tr("The session's range of motion and axis angles, with their intervals and norms, as "
               "an HL7 FHIR R4 bundle for an electronic health record"));
  addAction(Action::ExportFhirPseudonymised, tr("HL7 FHIR observations, &pseudonymised…"),
            QKeySequence(),
            tr("The same bundle without the patient's name, birth date or record number: a "
               "stable pseudonym identifies the patient, for research"));
  addAction(Action::Settings, tr("&Settings…"), QKeySequence(tr("Ctrl+,")),
            tr("Language, thresholds, device profile, database"));
  addAction(Action::Lock, tr("&Lock"), QKeySequence(tr("Ctrl+Shift+L")),
            tr("Hide the records until the password is typed again"));
  addAction(Action::Quit, tr("&Quit"), QKeySequence::Quit);
  addAction(Action::Connect, tr("&Connect…"), QKeySequence(tr("Ctrl+K")),
            tr("Connect the device, the simulated device or a replay"))
      ->setIcon(s->standardIcon(QStyle::SP_DriveNetIcon));
  addAction(Action::Disconnect, tr("&Disconnect"), QKeySequence(tr("Ctrl+Shift+K")),
            tr("Close the device link"))
      ->setIcon(s->standardIcon(QStyle::SP_BrowserStop));
  addAction(Action::Calibrate, tr("Ca&librate…"), QKeySequence(tr("Ctrl+L")),
            tr("Calibrate the wire sensors and IMUs"))
      ->setIcon(s->standardIcon(QStyle::SP_FileDialogDetailedView));
  addAction(Action::Register, tr("&Register malleoli…"), QKeySequence(tr("Ctrl+G")),
            tr("Mark the medial and lateral malleoli"))
      ->setIcon(s->standardIcon(QStyle::SP_DialogApplyButton));
  addAction(Action::Capture, tr("&Capture trials"), QKeySequence(tr("Ctrl+R")),
            tr("Guided capture of neutral, flexion and inversion trials"))
      ->setIcon(s->standardIcon(QStyle::SP_MediaPlay));
  addAction(Action::Analyse, tr("&Analyse"), QKeySequence(tr("F5")),
            tr("Estimate the TC and ST axes and the range of motion"))
      ->setIcon(s->standardIcon(QStyle::SP_BrowserReload));
  addAction(Action::Report, tr("Re&port"), QKeySequence(tr("Ctrl+P")),
            tr("Preview and export the session report"))
      ->setIcon(s->standardIcon(QStyle::SP_FileIcon));
  addAction(Action::ShowLive, tr("&Live"), QKeySequence(tr("Ctrl+1")));
  addAction(Action::ShowCapture, tr("&Capture"), QKeySequence(tr("Ctrl+2")));
  addAction(Action::ShowResults, tr("&Results"), QKeySequence(tr("Ctrl+3")));
  addAction(Action::ShowReport, tr("Re&port"), QKeySequence(tr("Ctrl+4")));
  addAction(Action::ShowProgress, tr("Pro&gress"), QKeySequence(tr("Ctrl+5")),
            tr("The patient's results over visits, both sides"));
  addAction(Action::About, tr("&About Turmell"), QKeySequence());

  connect(action(Action::NewPatient), &QAction::triggered, this, &MainWindow::newPatientRequested);
  connect(action(Action::NewSession), &QAction::triggered, this, &MainWindow::newSessionRequested);
  connect(action(Action::EditPatient), &QAction::triggered, this,
          &MainWindow::editPatientRequested);
  connect(action(Action::RemovePatient), &QAction::triggered, this,
          &MainWindow::removePatientRequested);
  connect(action(Action::BackupDatabase), &QAction::triggered, this, &MainWindow::backupRequested);
  connect(action(Action::RestoreDatabase), &QAction::triggered, this,
          &MainWindow::restoreRequested);
  connect(action(Action::ReviewTrials), &QAction::triggered, this,
          &MainWindow::reviewTrialsRequested);
  connect(action(Action::PrintReport), &QAction::triggered, this, [this] {
    showView(View::Report);
    emit printReportRequested();
  });
  connect(action(Action::ExportC3d), &QAction::triggered, this,
          [this] { emit exportC3dRequested(false); });
  connect(action(Action::ExportC3dPseudonymised), &QAction::triggered, this,
          [this] { emit exportC3dRequested(true); });
  connect(action(Action::ExportOsim), &QAction::triggered, this, &MainWindow::exportOsimRequested);
  connect(action(Action::ExportFhir), &QAction::triggered, this,
          [this] { emit exportFhirRequested(false); });
  connect(action(Action::ExportFhirPseudonymised), &QAction::triggered, this,
          [this] { emit exportFhirRequested(true); });
  connect(action(Action::Settings), &QAction::triggered, this, &MainWindow::settingsRequested);
  connect(action(Action::Quit), &QAction::triggered, this, &QWidget::close);
  connect(action(Action::Lock), &QAction::triggered, this, &MainWindow::lockRequested);
  connect(action(Action::Connect), &QAction::triggered, this, &MainWindow::connectRequested);
  connect(action(Action::Disconnect), &QAction::triggered, this, &MainWindow::disconnectRequested);
  connect(action(Action::Calibrate), &QAction::triggered, this, &MainWindow::calibrateRequested);
  connect(action(Action::Register), &QAction::triggered, this, &MainWindow::registerRequested);
  connect(action(Action::Capture), &QAction::triggered, this, [this] {
    showView(View::Capture);
    emit captureRequested();
  });
  connect(action(Action::Analyse), &QAction::triggered, this, [this] {
    showView(View::Results);
    emit analyseRequested();
  });
  connect(action(Action::Report), &QAction::triggered, this, [this] {
    showView(View::Report);
    emit reportRequested();
  });
  connect(action(Action::ShowLive), &QAction::triggered, this, [this] { showView(View::Live); });
  connect(action(Action::ShowCapture), &QAction::triggered, this,
          [this] { showView(View::Capture); });
  connect(action(Action::ShowResults), &QAction::triggered, this,
          [this] { showView(View::Results); });
  connect(action(Action::ShowReport), &QAction::triggered, this,
          [this] { showView(View::Report); });
  connect(action(Action::ShowProgress), &QAction::triggered, this,
          [this] { showView(View::Progress); });
  connect(action(Action::About), &QAction::triggered, this, &MainWindow::showAbout);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action(Action::NewPatient));
  file->addAction(action(Action::EditPatient));
  file->addAction(action(Action::RemovePatient));
  file->addAction(action(Action::NewSession));
  file->addSeparator();
  file->addAction(action(Action::BackupDatabase));
  file->addAction(action(Action::RestoreDatabase));
  file->addSeparator();
  file->addAction(action(Action::Settings));
  file->addSeparator();
  file->addAction(action(Action::Lock));
  file->addAction(action(Action::Quit));

  QMenu* device = menuBar()->addMenu(tr("&Device"));
  device->addAction(action(Action::Connect));
  device->addAction(action(Action::Disconnect));
  device->addSeparator();
  device->addAction(action(Action::Calibrate));
  device->addAction(action(Action::Register));

  QMenu* session = menuBar()->addMenu(tr("&Session"));
  session->addAction(action(Action::Capture));
  session->addAction(action(Action::ReviewTrials));
  session->addAction(action(Action::Analyse));
  session->addAction(action(Action::Report));
  session->addAction(action(Action::PrintReport));
  QMenu* exports = session->addMenu(tr("E&xport for other software"));
  exports->setObjectName(QStringLiteral("exportMenu"));
  exports->addAction(action(Action::ExportC3d));
  exports->addAction(action(Action::ExportC3dPseudonymised));
  exports->addAction(action(Action::ExportOsim));
  exports->addSeparator();
  exports->addAction(action(Action::ExportFhir));
  exports->addAction(action(Action::ExportFhirPseudonymised));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(action(Action::ShowLive));
  view->addAction(action(Action::ShowCapture));
  view->addAction(action(Action::ShowResults));
  view->addAction(action(Action::ShowReport));
  view->addAction(action(Action::ShowProgress));
  view->addSeparator();
  view->addAction(m_dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(action(Action::About));

  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName(QStringLiteral("mainToolBar"));
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  for (Action a : {Action::Connect, Action::Disconnect}) bar->addAction(action(a));
  bar->addSeparator();
  for (Action a : {Action::Calibrate, Action::Register}) bar->addAction(action(a));
  bar->addSeparator();
  for (Action a : {Action::Capture, Action::Analyse, Action::Report}) bar->addAction(action(a));
}

void MainWindow::showView(View view) { m_workspace->setCurrentIndex(static_cast<int>(view)); }

MainWindow::View MainWindow::currentView() const {
  return static_cast<View>(m_workspace->currentIndex());
}

void MainWindow::setContext(const SessionContext& context) {
  m_context = context;
  m_banner->setContext(context);
  updateActions();
  updateTitle();
}

void MainWindow::setLinkStatus(const LinkStatus& status) {
  const bool titleChanges =
      (status.kind == LinkKind::Simulated) != (m_link.kind == LinkKind::Simulated);
  m_link = status;
  m_banner->setLinkStatus(status);
  updateActions();
  if (titleChanges) updateTitle();
}

void MainWindow::setDatabaseNote(const QString& note) {
  m_databaseNote = note;
  updateTitle();
}

void MainWindow::updateTitle() {
  QString title = tr("Turmell %1").arg(QString::fromLatin1(kVersion));
  if (m_link.kind == LinkKind::Simulated || m_context.simulated)
    title += QStringLiteral(" — ") + tr("SIMULATED DEVICE");
  if (!m_databaseNote.isEmpty()) title += QStringLiteral(" — ") + m_databaseNote;
  setWindowTitle(title);
}

void MainWindow::setAnalysed(bool analysed) {
  QAction* a = action(Action::Analyse);
  a->setText(analysed ? tr("Re-&analyse") : tr("&Analyse"));
  const QString tip = analysed ? tr("Analyse the session again and store a new result; the "
                                    "earlier ones stay in the history")
                               : tr("Estimate the TC and ST axes and the range of motion");
  a->setStatusTip(tip);
  a->setToolTip(
      QStringLiteral("%1 (%2)").arg(tip, a->shortcut().toString(QKeySequence::NativeText)));
}

void MainWindow::setAccountText(const QString& text) { m_account->setText(text); }

QString MainWindow::accountText() const { return m_account->text(); }

void MainWindow::setLocked(bool locked) {
  if (locked == m_locked) return;
  m_locked = locked;
  if (locked) m_noticeWasShown = m_notice->isVisible();
  m_banner->setVisible(!locked);
  m_notice->setVisible(!locked && m_noticeWasShown);
  m_workspace->setVisible(!locked);
  m_dock->setVisible(!locked);
  m_lockedNote->setVisible(locked);
  menuBar()->setEnabled(!locked);
  updateActions();
}

void MainWindow::updateActions() {
  if (m_locked) {
    for (auto& [id, a] : m_actions) a->setEnabled(false);
    return;
  }
  for (auto& [id, a] : m_actions) a->setEnabled(true);
  const bool linked = m_link.kind != LinkKind::Disconnected;
  const bool patient = !m_context.patientName.isEmpty();
  const bool sided = patient && m_context.side != Side::Unknown;
  action(Action::Disconnect)->setEnabled(linked || m_link.reconnecting);
  action(Action::Calibrate)->setEnabled(linked);
  action(Action::Register)->setEnabled(linked && sided);
  action(Action::Capture)->setEnabled(linked && sided);
  action(Action::NewSession)->setEnabled(patient);
  action(Action::EditPatient)->setEnabled(patient);
  action(Action::RemovePatient)->setEnabled(patient);
  action(Action::ReviewTrials)->setEnabled(sided);
  action(Action::PrintReport)->setEnabled(sided);
  action(Action::ExportC3d)->setEnabled(sided);
  action(Action::ExportC3dPseudonymised)->setEnabled(sided);
  action(Action::ExportOsim)->setEnabled(sided);
  action(Action::ExportFhir)->setEnabled(sided);
  action(Action::ExportFhirPseudonymised)->setEnabled(sided);
  action(Action::Analyse)->setEnabled(sided);
  action(Action::Report)->setEnabled(sided);
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About Turmell"),
      tr("<p><b>Turmell %1</b></p><p>Measures the talocrural and subtalar axes of the ankle "
         "and its range of motion with the Turmell-Meter.</p>")
          .arg(QString::fromLatin1(kVersion)));
}

}  // namespace turmell::ui
