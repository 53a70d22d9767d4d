// Who uses the records in the application (issue 18, app/gui/SessionAccounts.cpp), in the real
// window and controller over a real SQLite database: the sign-in at start (a wrong password and
// a researcher's account are refused in the dialog, a clinician signs in), the reads of a patient
// in the audit log under the account, the lock (by the action and after the idle time: nothing
// of the records on screen, no action enabled, only a password opens it again), the first
// administrator of records without accounts, offered in the notice bar, the settings kept for
// an administrator, and the demo's records refusing the real device.
#include <gtest/gtest.h>

#include <QApplication>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "AnswerModal.h"
#include "SessionController.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/storage/Accounts.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/Database.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/ConnectionDialog.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/SettingsDialog.h"
#include "turmell/ui/SignInDialog.h"

namespace turmell::app {
namespace {

const QByteArray kAlice("alice's long password");
const QByteArray kRita("rita's long password");

// TURMELL_SIGNIN_SCREENSHOTS=<folder>: the screens as PNGs (signin-NN-name.png), to look at.
void screenshot(QWidget& widget, const QString& name) {
  const QString dir = qEnvironmentVariable("TURMELL_SIGNIN_SCREENSHOTS");
  if (dir.isEmpty()) return;
  QApplication::processEvents();
  widget.grab().save(QStringLiteral("%1/signin-%2.png").arg(dir, name));
}

// Types `name` and `password` into the dialog and presses its OK; returns what it says then
// (empty: accepted).
QString typeAndPress(ui::SignInDialog& d, const QString& name, const QByteArray& password) {
  if (auto* n = d.findChild<QLineEdit*>(QStringLiteral("name")); n && n->isEnabled())
    n->setText(name);
  d.findChild<QLineEdit*>(QStringLiteral("password"))->setText(QString::fromUtf8(password));
  d.accept();
  return d.isVisible() ? d.problem() : QString();
}

class SignIn : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(m_dir.isValid());
    m_config = storage::DatabaseConfig::sqlite(m_dir.filePath(QStringLiteral("records.sqlite")));
    m_config.actor = QStringLiteral("Test Examiner");
  }

  // Records with an administrator, a clinician, a researcher and one patient.
  void makeProtectedRecords() {
    auto db = storage::Database::open(m_config);
    ASSERT_TRUE(db);
    QString error;
    for (const storage::NewAccount& a :
         {storage::NewAccount{QStringLiteral("boss"),
                              {},
                              storage::Role::Administrator,
                              QByteArray("the boss's long password"),
                              false},
          storage::NewAccount{QStringLiteral("alice"), QStringLiteral("Alice Ortega"),
                              storage::Role::Clinician, kAlice, false},
          storage::NewAccount{QStringLiteral("rita"), {}, storage::Role::Researcher, kRita, false}})
      ASSERT_TRUE(storage::addAccount(*db, a, &error)) << error.toStdString();
    storage::Patient p;
    p.identifier = QStringLiteral("H-1");
    p.name = QStringLiteral("Ida Marsh");
    m_patient = storage::ClinicalRecords(*db).addPatient(p).id;
  }

  // The window and its controller over the records, opened as main.cpp opens them.
  void openWindow() {
    m_window = std::make_unique<ui::MainWindow>();
    m_controller = std::make_unique<SessionController>(*m_window, ui::AppSettings{}, m_config,
                                                       device::defaultDeviceProfile());
    QString message;
    ASSERT_TRUE(m_controller->openRecords(&message)) << message.toStdString();
  }

  void TearDown() override {
    m_controller.reset();
    m_window.reset();
  }

  QTemporaryDir m_dir;
  storage::DatabaseConfig m_config;
  qint64 m_patient = 0;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<SessionController> m_controller;
};

TEST_F(SignIn, OnlyAClinicianOrAnAdministratorWithTheRightPasswordGetsIn) {
  makeProtectedRecords();
  ASSERT_NO_FATAL_FAILURE(openWindow());
  ui::MainWindow& window = *m_window;
  SessionController& controller = *m_controller;

  QString researcher, wrong, right;
  const auto answered = test::answerNextModal<ui::SignInDialog>([&](ui::SignInDialog& d) {
    researcher = typeAndPress(d, QStringLiteral("rita"), kRita);
    screenshot(d, QStringLiteral("01-researcher-refused"));
    wrong = typeAndPress(d, QStringLiteral("alice"), "not alice's password");
    right = typeAndPress(d, QStringLiteral("alice"), kAlice);
  });
  ASSERT_TRUE(controller.signInAtStart());
  ASSERT_TRUE(*answered);
  EXPECT_TRUE(researcher.contains(QStringLiteral("pseudonymised"))) << researcher.toStdString();
  EXPECT_EQ(wrong, QStringLiteral("The account name or the password is wrong."));
  EXPECT_TRUE(right.isEmpty()) << right.toStdString();
  ASSERT_TRUE(controller.account());
  EXPECT_EQ(controller.account()->name, QStringLiteral("alice"));
  EXPECT_EQ(window.accountText(), QStringLiteral("Signed in: alice (clinician)"));
  EXPECT_TRUE(window.action(ui::MainWindow::Action::Lock)->isVisible());
  EXPECT_EQ(controller.idleLockInterval(), 10 * 60 * 1000);  // the settings' default

  // Opening the patient is recorded under alice's account, and seals like every entry.
  window.show();
  window.patientPanel()->selectPatientRow(0);
  {
    auto db = storage::Database::open(m_config);
    ASSERT_TRUE(db);
    const auto entries = storage::auditEntries(*db, QStringLiteral("patients"), m_patient);
    ASSERT_FALSE(entries.empty());
    EXPECT_EQ(entries.back().operation, QStringLiteral("READ"));
    const storage::ActorParts who = storage::parseActor(entries.back().who);
    EXPECT_EQ(who.account, QStringLiteral("alice"));
    EXPECT_EQ(who.role, QStringLiteral("clinician"));
    EXPECT_TRUE(storage::verifyAuditChain(*db).ok);
    EXPECT_TRUE(storage::checkContent(*db).ok);  // a read changes no row
  }
}

// Five wrong passwords lock the account (storage/Accounts.h): the dialog then says so and until
// when, in local time, and not "wrong password", which would have the clinician keep trying.
TEST_F(SignIn, ALockedAccountIsToldItIsLockedAndUntilWhen) {
  makeProtectedRecords();
  ASSERT_NO_FATAL_FAILURE(openWindow());
  QStringList said;
  const auto answered = test::answerNextModal<ui::SignInDialog>([&](ui::SignInDialog& d) {
    for (int i = 0; i < storage::kMaxFailedSignIns; ++i)
      said << typeAndPress(d, QStringLiteral("alice"), "not alice's password");
    said << typeAndPress(d, QStringLiteral("alice"), kAlice);  // right, but locked
    screenshot(d, QStringLiteral("01b-account-locked"));
    said << typeAndPress(d, QStringLiteral("boss"), "the boss's long password");
  });
  ASSERT_TRUE(m_controller->signInAtStart());
  ASSERT_TRUE(*answered);
  ASSERT_EQ(said.size(), storage::kMaxFailedSignIns + 2);
  EXPECT_EQ(said[0], QStringLiteral("The account name or the password is wrong."));
  QDateTime until;
  {
    auto db = storage::Database::open(m_config);
    ASSERT_TRUE(db);
    until = storage::findAccount(*db, QStringLiteral("alice"))->lockedUntil;
  }
  ASSERT_TRUE(until.isValid());
  for (int i : {storage::kMaxFailedSignIns - 1, storage::kMaxFailedSignIns}) {
    EXPECT_TRUE(said[i].startsWith(QStringLiteral("The account alice is locked until ")))
        << said[i].toStdString();
    EXPECT_TRUE(said[i].contains(ui::formatLocalDateTime(until))) << said[i].toStdString();
    EXPECT_TRUE(said[i].contains(QStringLiteral("ask an administrator")));
  }
  EXPECT_TRUE(said.back().isEmpty()) << said.back().toStdString();  // another account gets in
  ASSERT_TRUE(m_controller->account());
  EXPECT_EQ(m_controller->account()->name, QStringLiteral("boss"));
}

// The settings hold the clinic's limits: a clinician is told that only an administrator may
// change them and no dialog opens; the administrator gets the dialog.
TEST_F(SignIn, OnlyAnAdministratorOpensTheSettings) {
  makeProtectedRecords();
  // The administrator first: a clinician's dialog never comes, and its answerer stays armed.
  for (const bool administrator : {true, false}) {
    SCOPED_TRACE(administrator ? "boss" : "alice");
    ASSERT_NO_FATAL_FAILURE(openWindow());
    const auto signedIn = test::answerNextModal<ui::SignInDialog>([&](ui::SignInDialog& d) {
      if (administrator)
        typeAndPress(d, QStringLiteral("boss"), "the boss's long password");
      else
        typeAndPress(d, QStringLiteral("alice"), kAlice);
    });
    ASSERT_TRUE(m_controller->signInAtStart());
    ASSERT_TRUE(*signedIn);
    m_window->show();
    auto shown = std::make_shared<bool>(false);
    test::answerNextModal<ui::SettingsDialog>([shown](ui::SettingsDialog& d) {
      *shown = true;
      d.reject();
    });
    m_window->action(ui::MainWindow::Action::Settings)->trigger();  // exec() returns on reject
    QApplication::processEvents();
    EXPECT_EQ(*shown, administrator);
    const QString notice = m_window->notice()->text();
    if (administrator) {
      EXPECT_FALSE(notice.contains(QStringLiteral("Only an administrator")))
          << notice.toStdString();
    } else {
      EXPECT_EQ(notice, QStringLiteral("Only an administrator may change the settings; alice is a "
                                       "clinician's account."));
      screenshot(*m_window, QStringLiteral("05-settings-refused"));
    }
    TearDown();
  }
}

// The demo's records (one single-user administrator with a published password) take the
// simulated device only: connecting the real device is refused with the reason.
TEST_F(SignIn, TheDemoRecordsRefuseTheRealDevice) {
  {
    auto db = storage::Database::open(m_config);
    ASSERT_TRUE(db);
    QString error;
    ASSERT_TRUE(
        storage::addAccount(*db,
                            storage::NewAccount{QString::fromLatin1(storage::kDemoAccountName),
                                                {},
                                                storage::Role::Administrator,
                                                QByteArray(storage::kDemoAccountPassword),
                                                true},
                            &error))
        << error.toStdString();
  }
  ASSERT_NO_FATAL_FAILURE(openWindow());
  ASSERT_TRUE(m_controller->signInAtStart());  // single-user: nobody is asked
  m_window->show();
  ui::ConnectionRequest device;
  device.kind = ui::LinkKind::Device;
  device.port = m_dir.filePath(QStringLiteral("ttyUSB0"));
  m_controller->connectTo(device);
  EXPECT_TRUE(m_window->notice()->text().startsWith(
      QStringLiteral("These are the demo's records, for the simulated device only")))
      << m_window->notice()->text().toStdString();
  screenshot(*m_window, QStringLiteral("06-demo-refuses-device"));
  ui::ConnectionRequest simulated;
  simulated.kind = ui::LinkKind::Simulated;
  m_controller->connectTo(simulated);
  EXPECT_FALSE(m_window->notice()->text().contains(QStringLiteral("demo's records")))
      << m_window->notice()->text().toStdString();
}

TEST_F(SignIn, QuittingAtTheSignInOpensNothing) {
  makeProtectedRecords();
  ASSERT_NO_FATAL_FAILURE(openWindow());
  SessionController& controller = *m_controller;
  const auto answered =
      test::answerNextModal<ui::SignInDialog>([](ui::SignInDialog& d) { d.reject(); });
  EXPECT_FALSE(controller.signInAtStart());
  EXPECT_TRUE(*answered);
  EXPECT_FALSE(controller.account());
  EXPECT_TRUE(m_window->accountText().isEmpty());  // nobody signed in
}

TEST_F(SignIn, TheLockHidesTheRecordsUntilAPasswordIsTyped) {
  makeProtectedRecords();
  ASSERT_NO_FATAL_FAILURE(openWindow());
  ui::MainWindow& window = *m_window;
  SessionController& controller = *m_controller;
  auto signedIn = test::answerNextModal<ui::SignInDialog>(
      [&](ui::SignInDialog& d) { typeAndPress(d, QStringLiteral("alice"), kAlice); });
  ASSERT_TRUE(controller.signInAtStart());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

  // By the action: while locked nothing of the records shows and nothing can be done.
  bool lockedWhileAsked = false, actionsOff = false, escaped = true;
  QString wrong, prefilled;
  auto unlocked = test::answerNextModal<ui::SignInDialog>([&](ui::SignInDialog& d) {
    lockedWhileAsked = window.isLocked() && !window.workspace()->isVisible() &&
                       !window.patientPanel()->isVisible();
    actionsOff = !window.action(ui::MainWindow::Action::ExportFhir)->isEnabled() &&
                 !window.action(ui::MainWindow::Action::NewPatient)->isEnabled();
    prefilled = d.name();
    screenshot(window, QStringLiteral("02-locked-window"));
    screenshot(d, QStringLiteral("03-unlock"));
    d.reject();  // Escape does not get past the lock
    escaped = !d.isVisible();
    wrong = typeAndPress(d, QStringLiteral("alice"), "not alice's password");
    typeAndPress(d, QStringLiteral("alice"), kAlice);
  });
  window.action(ui::MainWindow::Action::Lock)->trigger();
  EXPECT_TRUE(*unlocked);
  EXPECT_TRUE(lockedWhileAsked);
  EXPECT_TRUE(actionsOff);
  EXPECT_FALSE(escaped);
  EXPECT_EQ(prefilled, QStringLiteral("alice"));
  EXPECT_EQ(wrong, QStringLiteral("The account name or the password is wrong."));
  EXPECT_FALSE(window.isLocked());
  EXPECT_TRUE(window.workspace()->isVisible());
  EXPECT_TRUE(window.action(ui::MainWindow::Action::NewPatient)->isEnabled());

  // After the idle time, another account may sign in at the lock and work on.
  auto byIdle = test::answerNextModal<ui::SignInDialog>([&](ui::SignInDialog& d) {
    typeAndPress(d, QStringLiteral("boss"), "the boss's long password");
  });
  controller.setIdleLockInterval(300);
  ASSERT_TRUE(QTest::qWaitFor([&] { return *byIdle; }, 20000));
  EXPECT_FALSE(window.isLocked());
  ASSERT_TRUE(controller.account());
  EXPECT_EQ(controller.account()->name, QStringLiteral("boss"));
  EXPECT_EQ(window.accountText(), QStringLiteral("Signed in: boss (administrator)"));
  screenshot(window, QStringLiteral("06-signed-in"));
  controller.setIdleLockInterval(0);
}

TEST_F(SignIn, RecordsWithoutAccountsOfferToCreateTheAdministrator) {
  {
    auto db = storage::Database::open(m_config);
    ASSERT_TRUE(db);
  }
  ASSERT_NO_FATAL_FAILURE(openWindow());
  ui::MainWindow& window = *m_window;
  SessionController& controller = *m_controller;
  ASSERT_TRUE(controller.signInAtStart());  // no dialog: nothing to sign in to yet
  EXPECT_FALSE(controller.account());
  EXPECT_EQ(window.accountText(), QStringLiteral("No accounts"));
  EXPECT_FALSE(window.action(ui::MainWindow::Action::Lock)->isVisible());
  EXPECT_TRUE(window.notice()->text().contains(QStringLiteral("no accounts")))
      << window.notice()->text().toStdString();
  ASSERT_EQ(window.notice()->actionText(), QStringLiteral("Create the administrator…"));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  screenshot(window, QStringLiteral("04-no-accounts"));

  QString differ, weak, made;
  const auto answered = test::answerNextModal<ui::SignInDialog>([&](ui::SignInDialog& d) {
    d.findChild<QLineEdit*>(QStringLiteral("fullName"))->setText(QStringLiteral("Ana Ruiz"));
    d.findChild<QLineEdit*>(QStringLiteral("repeat"))->setText(QStringLiteral("something else"));
    differ = typeAndPress(d, QStringLiteral("ana"), "a long enough password");
    screenshot(d, QStringLiteral("05-create-administrator"));
    d.findChild<QLineEdit*>(QStringLiteral("repeat"))->setText(QStringLiteral("short"));
    weak = typeAndPress(d, QStringLiteral("ana"), "short");
    d.findChild<QLineEdit*>(QStringLiteral("repeat"))
        ->setText(QStringLiteral("a long enough password"));
    made = typeAndPress(d, QStringLiteral("ana"), "a long enough password");
  });
  window.notice()->actionButton()->click();
  EXPECT_TRUE(*answered);
  EXPECT_EQ(differ, QStringLiteral("The two passwords differ."));
  EXPECT_TRUE(weak.contains(QStringLiteral("10 characters"))) << weak.toStdString();
  EXPECT_TRUE(made.isEmpty()) << made.toStdString();
  ASSERT_TRUE(controller.account());
  EXPECT_EQ(controller.account()->role, storage::Role::Administrator);
  EXPECT_EQ(window.accountText(), QStringLiteral("Signed in: ana (administrator)"));
  EXPECT_TRUE(window.action(ui::MainWindow::Action::Lock)->isVisible());
  auto db = storage::Database::open(m_config);
  ASSERT_TRUE(db);
  EXPECT_EQ(storage::accessMode(*db), storage::AccessMode::Accounts);
  const auto ana = storage::findAccount(*db, QStringLiteral("ana"));
  ASSERT_TRUE(ana);
  EXPECT_EQ(ana->fullName, QStringLiteral("Ana Ruiz"));
}

}  // namespace
}  // namespace turmell::app
