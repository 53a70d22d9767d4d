#pragma once

#include <QFutureSynchronizer>
#include <QFutureWatcher>
#include <QIdentityProxyModel>
#include <QObject>
#include <QThread>
#include <QThreadPool>
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "LinkWorker.h"
#include "ResultPreparation.h"
#include "turmell/analysis/AxisFit.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/model/PatientListModel.h"
#include "turmell/model/SessionListModel.h"
#include "turmell/report/ProgressReport.h"
#include "turmell/report/ReportData.h"
#include "turmell/session/DeviceCalibration.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/session/SessionWorkspace.h"
#include "turmell/storage/Accounts.h"
#include "turmell/storage/CaptureWriter.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/Database.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/ConnectionDialog.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/SignInDialog.h"
#include "turmell/ui/ViewState.h"

class QTextDocument;

// Wires the main window to the core: records (patients, sessions, trials, results), the device
// link on its own thread, the guided capture and the axis fit in the background. This is the
// only place that knows both sides.
namespace turmell::app {

// One of the two reports, as read from the records: a session's or the progress of one side.
using LoadedReport = std::variant<report::ReportData, report::ProgressReportData>;

class SessionController : public QObject {
  Q_OBJECT

 public:
  SessionController(ui::MainWindow& window, ui::AppSettings settings,
                    storage::DatabaseConfig database, device::DeviceProfile profile,
                    QObject* parent = nullptr);
  ~SessionController() override;

  // False (with a message for the user) when the database could not be opened.
  bool openRecords(QString* message);

  // Who uses the records (issue 18, SessionAccounts.cpp), after openRecords. On a database with
  // accounts: the sign-in dialog until an account of a clinician or an administrator signs in
  // (false: the user chose to quit). A demo database: its own account. A database without
  // accounts: a notice that offers to create its administrator (`offerAdministrator`; not for
  // the temporary demo database).
  bool signInAtStart(bool offerAdministrator = true);
  // The idle lock (the Lock action, or no input for the settings' minutes) on a database with
  // accounts: the records leave the screen until a password is typed; returns when unlocked.
  // Another account may sign in at the lock, and then works on.
  void lock();
  // The signed-in account; none on a database without accounts.
  const std::optional<storage::Account>& account() const { return m_account; }
  // The idle lock's interval now, in ms (0: off); set from the settings' minutes, and in ms by
  // the tests.
  int idleLockInterval() const;
  void setIdleLockInterval(int ms);

  // The scripted demo session: demo patient, right ankle, simulated device, neutral, flexion and
  // inversion trials, analysis; ends on the Results view and emits demoFinished().
  void runDemo();
  // A demo patient followed over `visits` visits (1 to 12) of both ankles on the simulated device
  // (session::runDemoVisits: the involved left ankle's ROM catches up with the right one's),
  // made on a worker; then its newest session of the involved side is opened and the Progress
  // view shown, and demoFinished() emitted.
  void runDemoVisits(int visits);

  // Simulated device only: every later trial of kind `trial` carries an injected wire or base
  // fault (LinkWorker::setSimulatedFault; turmell --fault, the tests); None removes it.
  void setSimulatedFault(acquisition::InjectedFault fault, int sensor, ui::TrialKind trial);

  // Connects the link as the connection dialog would (turmell --port at start, the tests).
  void connectTo(const ui::ConnectionRequest& request);

  // Opens stored session `id` as choosing it in the panel does (turmell --session, tests):
  // its patient and session selected, its newest result shown. False when it cannot be read.
  bool openSession(qint64 id);
  // The session on screen (null: none), replaced whole when the patient, side or session
  // changes; every view shows only what it holds.
  std::shared_ptr<const session::SessionWorkspace> workspace() const { return m_workspace; }
  // The serial the connected device announced (empty until it has).
  QString announcedSerial() const { return m_deviceSerial; }

 signals:
  void demoFinished(bool ok);
  // The views are bound to a new workspace (after a session change) or show a new result.
  void workspaceBound();
  void resultShown(qint64 resultId);

 private:
  void signInAs(const storage::Account& account);
  // Nobody signed in, then what m_access gives without a dialog: a demo database's account, or
  // "No accounts".
  void takeAccessMode();
  // The sign-in or unlock dialog, prefilled with the account signed in; true when one signed in.
  bool askSignIn(ui::SignInDialog::Purpose purpose);
  // The sign-in dialog's check: the refusal, translated, or empty when `name` signed in.
  QString checkSignIn(const QString& name, const QByteArray& password);
  void offerAdministrator();
  void updateIdleLock();
  // True when the signed-in account may administer (or the records have no accounts); else says
  // in the notice bar that only an administrator may do `what` ("back up or restore the
  // records").
  bool administering(const QString& what);
  // After the records were replaced (restore): their accounts decide again who is signed in.
  void accountsChanged();
  // An audit entry for a read of patient data (opening a patient) on a database with accounts.
  void auditRead(qint64 patientId, const QString& what);

  // The session's accepted poses, read on a worker's own read-only connection (see the .cpp).
  static session::SessionInput readInputOffGuiThread(const storage::DatabaseConfig& config,
                                                     qint64 sessionId);
  void reloadPatients();
  void reloadSessions();  // also the Progress view (the patient's visits)
  void refreshProgress();
  void selectPatient(qint64 id);
  void selectSession(qint64 id);
  void updateContext();
  void newPatient();
  void editPatient();
  // Archives the selected patient when they have sessions (records kept; or takes them out of
  // the archive), deletes one without sessions; both after confirmation, both audited.
  void removeOrArchivePatient();
  // The trials of the session: include or exclude each, with the reason (audited); the capture
  // plan and the next analysis follow.
  void reviewTrials();
  // After a capture that stopped mid-trial (Database::open recovered it): a notice offering to
  // resume that session at the step the trial was.
  void offerResume(const std::vector<qint64>& recoveredTrials);
  // Live θ1/θ2 of the latest pose while a trial records, and the range reached in the trial.
  void updateLiveAngles(const ui::PlatformViewState& view);
  void resetLiveRange(ui::TrialKind kind);
  // The model the live angles come from: the shown result's, else the registration's initial
  // axes with the session's neutral pose (cached per workspace); none with the reason.
  const analysis::TwoAxisModel* liveModel(QString* source, QString* why);
  void backupDatabase();
  void restoreDatabase();
  // Reports (SessionReports.cpp): the Report view's choice, the open session's report or the
  // progress of its side, previewed, printed or exported; the Progress view's progress report.
  void printReport();
  void exportFromReportView(const QString& format, const QString& language);
  void exportProgressReport(ui::Side side);
  // Session ▸ Export for other software ▸ C3D, OpenSim (SessionExports.cpp).
  void exportC3d(bool pseudonymise);
  void exportOsim();
  void exportFhir(bool pseudonymise);
  // The report the Report view asks for. None, with *problem saying why, when it cannot be
  // shown; *nothingYet when that is only because there is no stored result yet.
  std::optional<LoadedReport> loadReportOfView(QString* problem, bool* nothingYet);
  // The progress report data of a side with the settings' repeatability.
  std::optional<report::ProgressReportData> loadProgressReport(qint64 patientId, storage::Side side,
                                                               QString* error);
  void newSession();
  // A session of the selected patient, created and opened; its id, 0 on failure (noticed).
  qint64 createSession(storage::Side side, const QString& examiner, const QString& notes);
  void editSettings();
  // Before the first trial of a session without a usable calibration or registration: asks
  // (modal) whether to capture anyway. False when the user declines.
  bool confirmCapture();
  void onArm(int step, ui::TrialKind kind);
  void onTrialCaptured(const CapturedTrial& trial);
  void onAccept(int step);
  void onRedo(int step);
  void analyse(analysis::FitMethod method, bool comparison);
  void onFitDone();
  void showResult(const PreparedResult& prepared, bool comparison);
  // Replaces the workspace (a capture in progress ends interrupted, a running fit's result is
  // dropped) and binds every view to it.
  void setWorkspace(std::shared_ptr<const session::SessionWorkspace> workspace);
  // Every view back to the workspace: banner, capture plan, results, report, 3D overlay.
  void bindViews();
  // Re-reads the same session (a new trial or result) without resetting the views.
  void refreshWorkspace();
  // Prepares stored result `id` of the workspace on a worker and shows it.
  void showStoredResult(qint64 id);
  void applyPrepared(const PreparedResult& prepared);
  // The newest result of the patient's other ankle (none: not measured), read once per shown
  // result; a stored result of the session on screen as a clinician reads it (with the symmetry
  // index against `other`); and `other` in the left/right table.
  std::optional<storage::Result> otherSideResult() const;
  ui::ClinicalView clinicalFor(const storage::Result& result,
                               const std::optional<storage::Result>& other) const;
  void showOtherSide(const std::optional<storage::Result>& other);
  void stopCapture();
  std::vector<ui::CaptureView::Step> planSteps() const;
  QString deviceSerial() const;  // announced, else the profile's
  void showReportPreview();
  void showGeodesic(const QPointF& from, const QPointF& to);
  // The calibration in use (session::findCalibrationInUse of the announced device, before it
  // announced itself the profile's; else the newest of another device, shown with a warning and
  // not applied): applied to the profile in use and the link, its age and device in the
  // banner, a notice when it is too old or foreign.
  // In --demo mode the simulated device gets its true calibration stored when it has none.
  // `connecting`: called for a new connection (says so when the device is not calibrated).
  void loadCalibrationInUse(bool connecting = false);
  void storeDemoCalibration(const QString& serial);
  void openCalibrationWizard();
  void openRegistrationWizard();

  ui::MainWindow& m_window;
  ui::AppSettings m_settings;
  std::optional<storage::Account> m_account;
  storage::AccessMode m_access = storage::AccessMode::Unprotected;
  class IdleWatcher* m_idle = nullptr;
  storage::DatabaseConfig m_databaseConfig;
  device::DeviceProfile m_profile;
  std::unique_ptr<storage::Database> m_database;
  std::unique_ptr<storage::ClinicalRecords> m_records;

  // The patient browser: the records' item models (built over m_records when it opens), the
  // name/identifier search, and the sessions as one labelled column for the list.
  class SessionLabels : public QIdentityProxyModel {
   public:
    QVariant data(const QModelIndex& index, int role) const override;
  };
  std::unique_ptr<model::PatientListModel> m_patientModel;
  std::unique_ptr<model::SessionListModel> m_sessionModel;
  const storage::ClinicalRecords* m_modelRecords = nullptr;
  model::PatientFilterModel m_patients;
  SessionLabels m_sessions;
  std::optional<storage::Patient> m_patient;
  std::shared_ptr<const session::SessionWorkspace> m_workspace;
  // Bumped whenever the workspace is replaced: work started for an older one (a fit, a stored
  // result's preparation, a report preview, a geodesic) is dropped when it finishes.
  quint64 m_generation = 0;
  session::CalibrationChoice m_calibration;
  QString m_deviceSerial;  // as the connected device announced it
  QString m_examiner;      // of the sessions created here
  qint64 m_armedTrial = 0;
  bool m_captureConfirmed = false;                        // for this workspace
  std::optional<device::DeviceProfile> m_nominalProfile;  // the profile before any calibration

  QThread m_linkThread;
  LinkWorker* m_worker = nullptr;
  ui::ConnectionRequest m_lastConnection;
  ui::LinkStatus m_linkStatus;

  // Trials of the current capture: the writer of the trial being captured, and the poses of
  // accepted (and the last captured) trials.
  std::unique_ptr<storage::CaptureWriter> m_writer;
  std::optional<CapturedTrial> m_lastTrial;
  std::vector<analysis::LabelledPose> m_accepted;

  // The fit, its preparation, the report preview and the geodesics run on this pool, whose
  // threads are batch work (SCHED_BATCH on Linux): the GUI thread preempts them when it wakes,
  // they keep the normal share of the CPU against other processes.
  QThreadPool m_background;
  QFutureWatcher<PreparedResult> m_fit;
  // The records against the audit log (storage::checkContent), run once they are opened.
  QFutureWatcher<storage::ContentReport> m_contentCheck;
  void checkRecordsContent();
  // The report preview's documents being built (images and layout) on workers: the newest
  // request wins, older ones are deleted when they finish; waited for on destruction.
  int m_previewRequest = 0;
  QFutureSynchronizer<QTextDocument*> m_previewTasks;
  std::atomic<bool> m_cancelFit{false};
  std::atomic<bool> m_stopDemo{false};  // the demo visits' worker stops at its next step
  std::atomic<int> m_fitProgress_permille{0};
  bool m_fitIsComparison = false;
  // What the running (or last) fit was given: the session's stored poses and the ids its result
  // refers to, and the options; showResult stores the result from them.
  qint64 m_fitSessionId = 0;  // the session the running fit is of
  analysis::FitOptions m_fitOptions;
  std::optional<analysis::TwoAxisModel> m_model;  // of the result shown (geodesics)
  // Live angles: the registration-based model of the workspace (built once per generation),
  // the last solution (the next solve's start) and the range of this trial's angle.
  std::optional<analysis::TwoAxisModel> m_registrationModel;
  quint64 m_registrationModelGeneration = ~quint64{0};
  Eigen::Vector2d m_liveStart_deg = Eigen::Vector2d::Zero();
  ui::TrialKind m_liveKind = ui::TrialKind::Neutral;
  std::optional<std::pair<double, double>> m_liveRange_deg;

  bool m_demo = false;
};

}  // namespace turmell::app
