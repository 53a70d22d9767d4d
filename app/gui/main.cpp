#include <QApplication>
#include <QCommandLineParser>
#include <QPixmap>
#include <QScreen>
#include <QTimer>
#include <cstdio>

#include "turmell/Version.h"
#include "turmell/ui/MainWindow.h"

namespace {

// Saves the whole window, 3D views included (QScreen::grabWindow, not QWidget::grab, which
// leaves window containers empty). Returns false with a message when it cannot.
bool saveScreenshot(QWidget& window, const QString& path) {
  QScreen* screen = window.screen();
  if (!screen) {
    std::fprintf(stderr, "turmell: no screen to take the screenshot from\n");
    return false;
  }
  const QPixmap shot = screen->grabWindow(window.winId());
  if (shot.isNull() || !shot.save(path, "PNG")) {
    std::fprintf(stderr, "turmell: cannot write screenshot %s\n", qPrintable(path));
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char* argv[]) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QString::fromLatin1(turmell::kApplicationName));
  QApplication::setOrganizationName(QString::fromLatin1(turmell::kOrganizationName));
  QApplication::setApplicationVersion(QString::fromLatin1(turmell::kVersion));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Turmell-Meter ankle axis measurement."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("Save the whole window as a PNG once it is shown, then exit."),
      QStringLiteral("FILE"));
  parser.addOption(screenshot);
  parser.process(app);

  turmell::ui::MainWindow window;
  window.show();

  if (parser.isSet(screenshot)) {
    const QString path = parser.value(screenshot);
    // Give the window (and its 3D views) time to lay out and render a few frames.
    QTimer::singleShot(1500, &window, [&window, path] {
      QApplication::exit(saveScreenshot(window, path) ? 0 : 1);
    });
  }
  return app.exec();
}
