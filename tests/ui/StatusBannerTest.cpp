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
