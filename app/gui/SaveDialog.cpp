#include "SaveDialog.h"

#include <QFileDialog>

namespace turmell::app {

QString askSavePath(QWidget* parent, const QString& title, const QString& filter,
                    const QString& suffix, const QString& stem) {
  QFileDialog dialog(parent, title);
  dialog.setObjectName(QStringLiteral("reportExportDialog"));
  dialog.setOption(QFileDialog::DontUseNativeDialog);
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setNameFilter(filter);
  dialog.setDefaultSuffix(suffix);
  dialog.selectFile(stem + QLatin1Char('.') + suffix);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  return dialog.selectedFiles().constFirst();
}

QString sessionFileStem(const QString& identifier, const QString& side, qint64 sessionId,
                        const QString& what, bool pseudonymised) {
  const QString suffix = what.isEmpty() ? QString() : QLatin1Char('-') + what;
  if (pseudonymised) return QStringLiteral("session-%1%2-pseudonymised").arg(sessionId).arg(suffix);
  return QStringLiteral("%1-%2-session-%3%4").arg(identifier, side).arg(sessionId).arg(suffix);
}

QString askOpenPath(QWidget* parent, const QString& title, const QString& filter,
                    const QString& objectName) {
  QFileDialog dialog(parent, title);
  dialog.setObjectName(objectName);
  dialog.setOption(QFileDialog::DontUseNativeDialog);
  dialog.setAcceptMode(QFileDialog::AcceptOpen);
  dialog.setFileMode(QFileDialog::ExistingFile);
  dialog.setNameFilter(filter);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  return dialog.selectedFiles().constFirst();
}

}  // namespace turmell::app
