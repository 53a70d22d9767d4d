#include "turmell/ui/MainWindow.h"

#include <QLabel>
#include <QStatusBar>

#include "turmell/Version.h"

namespace turmell::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(tr("Turmell %1").arg(QString::fromLatin1(kVersion)));
  auto* placeholder = new QLabel(tr("Turmell-Meter — simulated device"), this);
  placeholder->setAlignment(Qt::AlignCenter);
  setCentralWidget(placeholder);
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
}

}  // namespace turmell::ui
