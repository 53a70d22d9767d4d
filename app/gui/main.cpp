#include <QApplication>
#include <QCommandLineParser>

#include "turmell/Version.h"
#include "turmell/ui/MainWindow.h"

int main(int argc, char* argv[]) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QString::fromLatin1(turmell::kApplicationName));
  QApplication::setOrganizationName(QString::fromLatin1(turmell::kOrganizationName));
  QApplication::setApplicationVersion(QString::fromLatin1(turmell::kVersion));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Turmell-Meter ankle axis measurement."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.process(app);

  turmell::ui::MainWindow window;
  window.show();
  return app.exec();
}
