#include "turmell/ui/SignInDialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace turmell::ui {

SignInDialog::SignInDialog(Purpose purpose, const QString& database, Check check, QWidget* parent)
    : QDialog(parent), m_purpose(purpose), m_check(std::move(check)) {
  setObjectName(QStringLiteral("signInDialog"));
  setModal(true);
  const bool create = purpose == Purpose::CreateAdministrator;
  setWindowTitle(purpose == Purpose::Unlock ? tr("Turmell is locked")
                 : create                   ? tr("Create the administrator")
                                            : tr("Sign in to Turmell"));
  auto* layout = new QVBoxLayout(this);
  QString intro;
  if (purpose == Purpose::SignIn)
    intro = tr("These records are protected: sign in with your account.");
  else if (purpose == Purpose::Unlock)
    intro =
        tr("Turmell was locked because nobody used it for a while. The work goes on behind "
           "the lock (a capture keeps recording); enter your password to see it again.");
  else
    intro =
        tr("These records have no accounts yet: anyone who can open them can read and change "
           "every patient. Create the administrator, who then adds an account for each "
           "clinician and researcher (turmell-cli account add).");
  auto* introLabel = new QLabel(intro, this);
  introLabel->setWordWrap(true);
  layout->addWidget(introLabel);
  auto* where = new QLabel(tr("Records: %1").arg(database.toHtmlEscaped()), this);
  where->setObjectName(QStringLiteral("database"));
  where->setStyleSheet(QStringLiteral("color: #555;"));
  where->setWordWrap(true);
  layout->addWidget(where);

  auto* form = new QFormLayout();
  m_name = new QLineEdit(this);
  m_name->setObjectName(QStringLiteral("name"));
  m_name->setMaxLength(32);
  m_name->setPlaceholderText(tr("e.g. m.garcia"));
  form->addRow(tr("&Account:"), m_name);
  if (create) {
    m_fullName = new QLineEdit(this);
    m_fullName->setObjectName(QStringLiteral("fullName"));
    form->addRow(tr("&Full name:"), m_fullName);
  }
  m_password = new QLineEdit(this);
  m_password->setObjectName(QStringLiteral("password"));
  m_password->setEchoMode(QLineEdit::Password);
  m_password->setMaxLength(1024);
  form->addRow(tr("&Password:"), m_password);
  if (create) {
    m_repeat = new QLineEdit(this);
    m_repeat->setObjectName(QStringLiteral("repeat"));
    m_repeat->setEchoMode(QLineEdit::Password);
    m_repeat->setMaxLength(1024);
    form->addRow(tr("&Repeat it:"), m_repeat);
    m_password->setPlaceholderText(tr("at least 10 characters"));
  }
  layout->addLayout(form);
  m_problem = new QLabel(this);
  m_problem->setObjectName(QStringLiteral("problem"));
  m_problem->setStyleSheet(QStringLiteral("color: #c62828;"));
  m_problem->setWordWrap(true);
  layout->addWidget(m_problem);

  m_buttons = new QDialogButtonBox(this);
  QPushButton* ok = m_buttons->addButton(purpose == Purpose::Unlock ? tr("&Unlock")
                                         : create                   ? tr("&Create")
                                                                    : tr("&Sign in"),
                                         QDialogButtonBox::AcceptRole);
  ok->setDefault(true);
  if (purpose == Purpose::SignIn)
    m_buttons->addButton(tr("&Quit Turmell"), QDialogButtonBox::RejectRole);
  else if (create)
    m_buttons->addButton(tr("&Not now"), QDialogButtonBox::RejectRole);
  layout->addWidget(m_buttons);
  connect(m_buttons, &QDialogButtonBox::accepted, this, &SignInDialog::accept);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &SignInDialog::reject);
  setMinimumWidth(440);
  m_name->setFocus();
}

void SignInDialog::setName(const QString& name) {
  m_name->setText(name);
  m_password->setFocus();
}

QString SignInDialog::name() const { return m_name->text().trimmed(); }

QString SignInDialog::problem() const { return m_problem->text(); }

void SignInDialog::accept() {
  QByteArray password = m_password->text().toUtf8();
  QString why;
  if (name().isEmpty())
    why = tr("Enter the account's name.");
  else if (password.isEmpty())
    why = tr("Enter the password.");
  else if (m_repeat && m_repeat->text() != m_password->text())
    why = tr("The two passwords differ.");
  else
    why = m_check(name(), m_fullName ? m_fullName->text().trimmed() : QString(), password);
  password.fill('\0');
  m_password->clear();
  if (m_repeat) m_repeat->clear();
  if (!why.isEmpty()) {
    m_problem->setText(why);
    m_password->setFocus();
    return;
  }
  m_problem->clear();
  QDialog::accept();
}

void SignInDialog::reject() {
  // The lock has no way around it (Escape, the window's close button).
  if (m_purpose == Purpose::Unlock) return;
  QDialog::reject();
}

}  // namespace turmell::ui
