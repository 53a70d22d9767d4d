// Who uses the records in the application (issue 18, docs/security.md): the sign-in at start,
// the idle lock, the first administrator of a database without accounts, and the reads of
// patient data in the audit log.
#include <QJsonObject>

#include "IdleWatcher.h"
#include "SessionController.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/SignInDialog.h"

namespace turmell::app {

int SessionController::idleLockInterval() const { return m_idle ? m_idle->interval() : 0; }

void SessionController::setIdleLockInterval(int ms) {
  if (m_idle && m_access == storage::AccessMode::Accounts) m_idle->setInterval(ms);
}

void SessionController::signInAs(const storage::Account& account) {
  m_account = account;
  storage::actAs(*m_database, account);
  // The connections of the workers and the capture writer are opened from this configuration.
  m_databaseConfig.account = account.name;
  m_databaseConfig.accountRole = storage::toString(account.role);
  const QString role = account.role == storage::Role::Administrator ? tr("administrator")
                       : account.role == storage::Role::Clinician   ? tr("clinician")
                                                                    : tr("researcher");
  m_window.setAccountText(account.singleUser ? tr("Demo database (account %1)").arg(account.name)
                                             : tr("Signed in: %1 (%2)").arg(account.name, role));
}

QString SessionController::checkSignIn(const QString& name, const QByteArray& password) {
  const storage::SignIn in = storage::authenticate(*m_database, name, password);
  if (!in.account) {
    if (in.lockedUntil.isValid())
      return tr("The account %1 is locked until %2 after %3 wrong passwords in a row: try again "
                "then, or ask an administrator to unlock it.")
          .arg(name, ui::formatLocalDateTime(in.lockedUntil))
          .arg(storage::kMaxFailedSignIns);
    if (in.message.contains(QLatin1String("disabled")))
      return tr("The account %1 is disabled: ask an administrator.").arg(name);
    if (in.message.startsWith(QLatin1String("cannot read")))
      return tr("The accounts cannot be read: %1").arg(in.message);
    return tr("The account name or the password is wrong.");
  }
  if (in.account->role == storage::Role::Researcher)
    return tr(
        "A researcher account reads pseudonymised data only, with turmell-cli export "
        "--pseudonymise; the application is for clinicians and administrators.");
  signInAs(*in.account);
  return {};
}

bool SessionController::signInAtStart(bool offerAdministratorNow) {
  if (!m_database) return true;  // nothing to protect: the records did not open
  QString error;
  const auto mode = storage::accessMode(*m_database, &error);
  if (!mode) {
    m_window.notice()->showNotice(tr("The accounts cannot be read: %1").arg(error),
                                  ui::NoticeBar::Level::Error);
    return false;
  }
  m_access = *mode;
  if (!m_idle) {
    m_idle = new IdleWatcher(this);
    connect(m_idle, &IdleWatcher::idle, this, &SessionController::lock);
    connect(&m_window, &ui::MainWindow::lockRequested, this, &SessionController::lock);
  }
  takeAccessMode();
  if (m_access == storage::AccessMode::Accounts && !askSignIn(ui::SignInDialog::Purpose::SignIn))
    return false;
  if (m_access == storage::AccessMode::Unprotected && offerAdministratorNow)
    m_window.notice()->showNotice(
        tr("These records have no accounts: anyone who can open them can read and change every "
           "patient."),
        ui::NoticeBar::Level::Warning, tr("Create the administrator…"),
        [this] { offerAdministrator(); });
  updateIdleLock();  // after the sign-in: the lock does not ask over it
  return true;
}

void SessionController::takeAccessMode() {
  m_account.reset();
  m_databaseConfig.account.clear();
  m_databaseConfig.accountRole.clear();
  m_window.setAccountText(QString());
  if (m_access == storage::AccessMode::SingleUser) {
    if (const auto demo = storage::singleUserAccount(*m_database)) signInAs(*demo);
  } else if (m_access == storage::AccessMode::Unprotected) {
    m_window.setAccountText(tr("No accounts"));
  }
}

bool SessionController::askSignIn(ui::SignInDialog::Purpose purpose) {
  ui::SignInDialog dialog(
      purpose, m_databaseConfig.describe(),
      [this](const QString& name, const QString&, const QByteArray& password) {
        return checkSignIn(name, password);
      },
      &m_window);
  if (m_account) dialog.setName(m_account->name);
  return dialog.exec() == QDialog::Accepted;
}

void SessionController::offerAdministrator() {
  ui::SignInDialog dialog(
      ui::SignInDialog::Purpose::CreateAdministrator, m_databaseConfig.describe(),
      [this](const QString& name, const QString& fullName, const QByteArray& password) {
        if (const QString why = storage::checkAccountName(name); !why.isEmpty())
          return tr(
              "The account name may have 1 to 32 lower-case letters, digits, '.', '_' or "
              "'-', starting with a letter.");
        if (const QString why = storage::checkPassword(password); !why.isEmpty())
          return tr("The password needs at least 10 characters, not all the same.");
        QString error;
        const auto added = storage::addAccount(
            *m_database, {name, fullName, storage::Role::Administrator, password, false}, &error);
        if (!added) return tr("The account could not be created: %1").arg(error);
        m_access = storage::AccessMode::Accounts;
        signInAs(*added);
        return QString();
      },
      &m_window);
  if (dialog.exec() != QDialog::Accepted) return;
  updateIdleLock();
  m_window.notice()->showNotice(
      tr("The administrator %1 was created and is signed in. From now on Turmell asks for an "
         "account at start; add the others with turmell-cli account add.")
          .arg(dialog.name()),
      ui::NoticeBar::Level::Info);
}

void SessionController::updateIdleLock() {
  if (!m_idle) return;
  const bool lockable = m_access == storage::AccessMode::Accounts;
  m_window.action(ui::MainWindow::Action::Lock)->setVisible(lockable);
  m_idle->setInterval(lockable ? m_settings.idleLockMinutes * 60 * 1000 : 0);
}

void SessionController::lock() {
  if (m_access != storage::AccessMode::Accounts || m_window.isLocked()) return;
  m_window.setLocked(true);
  askSignIn(ui::SignInDialog::Purpose::Unlock);  // no way around it but a password
  m_window.setLocked(false);
  if (m_idle) m_idle->restart();
}

bool SessionController::administering(const QString& what) {
  if (m_access != storage::AccessMode::Accounts || !m_account ||
      storage::allows(m_account->role, storage::Permission::Administer))
    return true;
  m_window.notice()->showNotice(
      tr("Only an administrator may %1; %2 is a clinician's account.").arg(what, m_account->name),
      ui::NoticeBar::Level::Warning);
  return false;
}

void SessionController::accountsChanged() {
  // Accounts that cannot be read are taken as accounts: the lock then asks.
  m_access = storage::accessMode(*m_database).value_or(storage::AccessMode::Accounts);
  takeAccessMode();
  updateIdleLock();
  // The restored records' own accounts: whoever works on signs in to them.
  lock();
}

void SessionController::auditRead(qint64 patientId, const QString& what) {
  if (m_access != storage::AccessMode::Accounts || !m_database) return;
  QString error;
  const storage::AuditEvent event{m_database->actor(), QStringLiteral("patients"), patientId,
                                  QStringLiteral("READ"),
                                  QJsonObject{{QStringLiteral("read"), what}}};
  if (!m_database->write(
          [&](QSqlDatabase& c, QString* e) { return storage::appendAuditEvent(c, event, e); },
          &error))
    m_window.notice()->showNotice(
        tr("The audit log could not record who opened this patient: %1").arg(error),
        ui::NoticeBar::Level::Error);
}

}  // namespace turmell::app
