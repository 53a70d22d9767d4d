#pragma once

#include <QByteArray>
#include <QDialog>
#include <functional>

QT_BEGIN_NAMESPACE
class QDialogButtonBox;
class QLabel;
class QLineEdit;
QT_END_NAMESPACE

namespace turmell::ui {

// Who uses the records (issue 18, docs/security.md): the sign-in at start, the unlock after the
// idle lock, and the creation of a database's first administrator. The dialog checks nothing
// itself: `check` (the application's) gets what was typed and returns why it was refused, or
// nothing; the dialog stays open on a refusal, says why and clears the password.
class SignInDialog : public QDialog {
  Q_OBJECT

 public:
  enum class Purpose {
    SignIn,               // at start: OK signs in, Cancel quits the application
    Unlock,               // after the idle lock: no way around it but a password
    CreateAdministrator,  // a database without accounts: OK creates it, Cancel leaves it so
  };
  // name, full name (CreateAdministrator only), password → the refusal, empty when accepted.
  using Check = std::function<QString(const QString& name, const QString& fullName,
                                      const QByteArray& password)>;

  SignInDialog(Purpose purpose, const QString& database, Check check, QWidget* parent = nullptr);

  void setName(const QString& name);
  QString name() const;
  // The refusal shown now; empty when none.
  QString problem() const;

  void accept() override;
  void reject() override;

 private:
  Purpose m_purpose;
  Check m_check;
  QLineEdit* m_name = nullptr;
  QLineEdit* m_fullName = nullptr;
  QLineEdit* m_password = nullptr;
  QLineEdit* m_repeat = nullptr;
  QLabel* m_problem = nullptr;
  QDialogButtonBox* m_buttons = nullptr;
};

}  // namespace turmell::ui
