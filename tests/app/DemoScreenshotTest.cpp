#include <gtest/gtest.h>

#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

#include "TestPaths.h"

// The whole application under Xvfb: `turmell --demo --screenshot FILE` runs the scripted session
// on the simulated device (demo patient, neutral, flexion, inversion, analysis) into a temporary
// database and saves the window, 3D views included.
namespace {

QString guiPath() { return QStringLiteral(TURMELL_GUI_PATH); }

int distinctColours(const QImage& image, const QRect& area) {
  QSet<QRgb> colours;
  for (int y = area.top(); y <= area.bottom(); y += 3) {
    for (int x = area.left(); x <= area.right(); x += 3) colours.insert(image.pixel(x, y));
  }
  return static_cast<int>(colours.size());
}

TEST(Demo, RunsAWholeSessionAndSavesTheResultsScreenshot) {
  QTemporaryDir dir;
  const QString shot = dir.filePath(QStringLiteral("demo.png"));
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(guiPath(), {QStringLiteral("--demo"), QStringLiteral("--lang"), QStringLiteral("en"),
                      QStringLiteral("--database"), dir.filePath(QStringLiteral("demo.sqlite")),
                      QStringLiteral("--screenshot"), shot});
  ASSERT_TRUE(p.waitForStarted());
  ASSERT_TRUE(p.waitForFinished(240000)) << "the demo did not finish";
  EXPECT_EQ(p.exitCode(), 0) << p.readAll().toStdString();
  const QImage image(shot);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 1000);
  EXPECT_GE(image.height(), 600);
  // The lower right of the Results view is the PM surface (3D): it must not be empty.
  const QRect surface(image.width() * 3 / 5, image.height() * 3 / 5, image.width() / 3,
                      image.height() / 4);
  EXPECT_GT(distinctColours(image, surface), 20);
}

TEST(Demo, SavesAScreenshotInSpanish) {
  QTemporaryDir dir;
  const QString shot = dir.filePath(QStringLiteral("es.png"));
  QProcess p;
  p.start(guiPath(),
          {QStringLiteral("--lang"), QStringLiteral("es"), QStringLiteral("--database"),
           dir.filePath(QStringLiteral("es.sqlite")), QStringLiteral("--screenshot"), shot});
  ASSERT_TRUE(p.waitForFinished(60000));
  EXPECT_EQ(p.exitCode(), 0);
  EXPECT_FALSE(QImage(shot).isNull());
}

TEST(Demo, AScreenshotThatCannotBeWrittenIsNamedAndFailsTheRun) {
  QTemporaryDir dir;
  const QString shot = dir.filePath(QStringLiteral("no-such-folder/shot.png"));
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(guiPath(), {QStringLiteral("--database"), dir.filePath(QStringLiteral("x.sqlite")),
                      QStringLiteral("--screenshot"), shot});
  ASSERT_TRUE(p.waitForFinished(60000));
  EXPECT_EQ(p.exitCode(), 1);
  const QString out = QString::fromLocal8Bit(p.readAll());
  EXPECT_TRUE(out.contains(QStringLiteral("cannot write screenshot")) && out.contains(shot))
      << out.toStdString();
}

}  // namespace
