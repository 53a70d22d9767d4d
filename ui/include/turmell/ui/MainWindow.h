#pragma once

#include <QMainWindow>
#include <map>

#include "turmell/ui/ViewState.h"

QT_BEGIN_NAMESPACE
class QLabel;
class QAction;
class QTabWidget;
class QDockWidget;
QT_END_NAMESPACE

namespace turmell::ui {

class StatusBanner;
class NoticeBar;
class PatientPanel;
class LiveView;
class CaptureView;
class ResultsView;
class ReportView;
class ProgressView;

// The application's main window: the patients/sessions panel on the side, the session
// workspace (Live, Capture, Results, Report) and the patient's Progress over visits, the toolbar
// and menus, and the always-visible banner with patient, side, link and calibration. It shows what
// the core computes and owns no logic of its own; app/ connects its signals to the core objects.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  enum class View { Live = 0, Capture = 1, Results = 2, Report = 3, Progress = 4 };
  enum class Action {
    NewPatient,
    EditPatient,
    RemovePatient,
    NewSession,
    BackupDatabase,
    RestoreDatabase,
    Settings,
    Quit,
    Connect,
    Disconnect,
    Calibrate,
    Register,
    Capture,
    ReviewTrials,
    Analyse,
    Report,
    PrintReport,
    ExportC3d,
    ExportC3dPseudonymised,
    ExportOsim,
    ExportFhir,
    ExportFhirPseudonymised,
    ShowLive,
    ShowCapture,
    ShowResults,
    ShowReport,
    ShowProgress,
    Lock,
    About
  };

  explicit MainWindow(QWidget* parent = nullptr);

  QAction* action(Action a) const { return m_actions.at(a); }
  void showView(View view);
  View currentView() const;

  // Forwarded to the banner; also decide which actions make sense now.
  void setContext(const SessionContext& context);
  void setLinkStatus(const LinkStatus& status);
  const SessionContext& context() const { return m_context; }
  // The session has a stored result: Analyse becomes Re-analyse (which stores another one).
  void setAnalysed(bool analysed);
  // Said in the window title after the version (e.g. the demo's temporary database).
  void setDatabaseNote(const QString& note);
  // Who is signed in, shown at the right of the status bar ("alice (clinician)", "no accounts").
  void setAccountText(const QString& text);
  QString accountText() const;
  // Locked (the idle lock, issue 18): no patient data on screen and no action enabled until
  // unlocked. The work behind it (a capture, a fit) goes on.
  void setLocked(bool locked);
  bool isLocked() const { return m_locked; }
  const LinkStatus& linkStatus() const { return m_link; }

  StatusBanner* banner() const { return m_banner; }
  NoticeBar* notice() const { return m_notice; }
  PatientPanel* patientPanel() const { return m_patients; }
  LiveView* liveView() const { return m_live; }
  CaptureView* captureView() const { return m_capture; }
  ResultsView* resultsView() const { return m_results; }
  ReportView* reportView() const { return m_report; }
  ProgressView* progressView() const { return m_progress; }
  QTabWidget* workspace() const { return m_workspace; }

 signals:
  void newPatientRequested();
  void editPatientRequested();
  void removePatientRequested();
  void newSessionRequested();
  void backupRequested();
  void restoreRequested();
  void reviewTrialsRequested();
  void printReportRequested();
  void settingsRequested();
  void connectRequested();
  void disconnectRequested();
  void calibrateRequested();
  void registerRequested();
  void captureRequested();
  void analyseRequested();
  void reportRequested();
  // The accepted trials as C3D; pseudonymised: a stable pseudonym as the subject instead of the
  // patient's record number (the file never carries the name).
  void exportC3dRequested(bool pseudonymise);
  void exportOsimRequested();
  // The session's result as an HL7 FHIR R4 bundle; pseudonymised: without the patient's name,
  // birth date or record number (a stable pseudonym instead), for research.
  void exportFhirRequested(bool pseudonymise);
  void lockRequested();

 private:
  QAction* addAction(Action id, const QString& text, const QKeySequence& shortcut,
                     const QString& tip = {});
  void createActions();
  void createMenus();
  void updateActions();
  void showAbout();
  void updateTitle();

  std::map<Action, QAction*> m_actions;
  SessionContext m_context;
  LinkStatus m_link;
  QString m_databaseNote;
  bool m_locked = false;
  bool m_noticeWasShown = false;
  QLabel* m_account = nullptr;
  QLabel* m_lockedNote = nullptr;
  StatusBanner* m_banner = nullptr;
  NoticeBar* m_notice = nullptr;
  PatientPanel* m_patients = nullptr;
  QDockWidget* m_dock = nullptr;
  QTabWidget* m_workspace = nullptr;
  LiveView* m_live = nullptr;
  CaptureView* m_capture = nullptr;
  ResultsView* m_results = nullptr;
  ReportView* m_report = nullptr;
  ProgressView* m_progress = nullptr;
};

}  // namespace turmell::ui
