#include <gtest/gtest.h>

#include "turmell/ui/StatusBanner.h"

namespace turmell::ui {
namespace {

SessionContext calibratedOn(const QDateTime& when) {
  SessionContext c;
  c.patientName = QStringLiteral("Ana Pérez");
  c.patientIdentifier = QStringLiteral("H-0042");
  c.side = Side::Right;
  c.calibrationDate = when;
  c.calibrationDevice = QStringLiteral("TM-0001");
  return c;
}

TEST(StatusBanner, NamesThePatientWithIdentifierAndSide) {
  StatusBanner banner;
  banner.setContext(calibratedOn(QDateTime::currentDateTime()));
  EXPECT_TRUE(banner.patientText().contains(QStringLiteral("Ana Pérez")));
  EXPECT_TRUE(banner.patientText().contains(QStringLiteral("H-0042")));
  EXPECT_EQ(banner.sideText(), QStringLiteral("RIGHT ankle"));
}

TEST(StatusBanner, ALongPatientNameEndsInAnEllipsisWhenNarrow) {
  StatusBanner banner;
  SessionContext c = calibratedOn(QDateTime::currentDateTime());
  c.patientName = QStringLiteral("María de los Ángeles Fernández-Villaverde y Sotomayor");
  banner.setContext(c);
  banner.resize(2400, 40);
  banner.show();
  EXPECT_EQ(banner.patientDisplayedText(), banner.patientText());  // room for all of it
  banner.resize(620, 40);
  const QString shown = banner.patientDisplayedText();
  EXPECT_TRUE(shown.endsWith(QChar(0x2026))) << shown.toStdString();
  EXPECT_TRUE(banner.patientText().startsWith(shown.chopped(1)));
  EXPECT_TRUE(banner.patientText().contains(QStringLiteral("H-0042")));  // nothing is lost
}

TEST(StatusBanner, FlagsACalibrationOlderThanTheLimit) {
  StatusBanner banner;
  const QDateTime now(QDate(2026, 6, 30), QTime(12, 0));
  banner.setNow(now);
  banner.setCalibrationMaxAgeDays(30);
  banner.setContext(calibratedOn(now.addDays(-10)));
  EXPECT_FALSE(banner.calibrationWarning());
  EXPECT_TRUE(banner.calibrationText().contains(QStringLiteral("10")));

  banner.setContext(calibratedOn(now.addDays(-45)));
  EXPECT_TRUE(banner.calibrationWarning());
  EXPECT_TRUE(banner.calibrationText().contains(QStringLiteral("45")));

  banner.setCalibrationMaxAgeDays(60);
  EXPECT_FALSE(banner.calibrationWarning());
}

TEST(StatusBanner, FlagsAMissingOrForeignCalibration) {
  StatusBanner banner;
  SessionContext c = calibratedOn(QDateTime::currentDateTime());
  c.calibrationDate.reset();
  banner.setContext(c);
  EXPECT_TRUE(banner.calibrationWarning());
  EXPECT_EQ(banner.calibrationText(), QStringLiteral("No calibration"));

  c = calibratedOn(QDateTime::currentDateTime());
  c.calibrationFromOtherDevice = true;
  banner.setContext(c);
  EXPECT_TRUE(banner.calibrationWarning());
}

TEST(StatusBanner, ShowsLinkKindRateAndDroppedFrames) {
  StatusBanner banner;
  LinkStatus link;
  link.kind = LinkKind::Device;
  link.description = QStringLiteral("/dev/ttyACM0");
  link.frameRate_hz = 199.6;
  link.droppedFrames = 3;
  banner.setLinkStatus(link);
  EXPECT_TRUE(banner.linkText().contains(QStringLiteral("/dev/ttyACM0")));
  EXPECT_TRUE(banner.linkText().contains(QStringLiteral("200 Hz")));
  EXPECT_TRUE(banner.linkText().contains(QStringLiteral("3 dropped")));

  link = {};
  link.reconnecting = true;
  banner.setLinkStatus(link);
  EXPECT_TRUE(banner.linkText().contains(QStringLiteral("reconnecting")));
}

}  // namespace
}  // namespace turmell::ui
