#include "turmell/ui/AppSettings.h"

#include <algorithm>

namespace turmell::ui {

AppSettings AppSettings::load(QSettings& s) {
  AppSettings a;
  a.language = s.value(QStringLiteral("ui/language"), a.language).toString();
  if (a.language != QLatin1String("es")) a.language = QStringLiteral("en");
  a.jerkThreshold =
      std::max(0.0, s.value(QStringLiteral("capture/jerkThreshold"), a.jerkThreshold).toDouble());
  a.jerkHold_ms = std::max(0, s.value(QStringLiteral("capture/jerkHoldMs"), a.jerkHold_ms).toInt());
  a.trialsPerKind =
      std::clamp(s.value(QStringLiteral("capture/trialsPerKind"), a.trialsPerKind).toInt(), 1, 10);
  a.neutralTrials =
      std::clamp(s.value(QStringLiteral("capture/neutralTrials"), a.neutralTrials).toInt(), 1, 5);
  a.calibrationMaxAgeDays = std::max(
      1, s.value(QStringLiteral("device/calibrationMaxAgeDays"), a.calibrationMaxAgeDays).toInt());
  a.deviceProfilePath = s.value(QStringLiteral("device/profile"), a.deviceProfilePath).toString();
  a.databasePath = s.value(QStringLiteral("storage/database"), a.databasePath).toString();
  a.lastPort = s.value(QStringLiteral("device/lastPort"), a.lastPort).toString();
  a.lastBaud = s.value(QStringLiteral("device/lastBaud"), a.lastBaud).toInt();
  a.plotWindow_s =
      std::clamp(s.value(QStringLiteral("ui/plotWindowS"), a.plotWindow_s).toDouble(), 2.0, 120.0);
  a.romRepeatability_deg = std::clamp(
      s.value(QStringLiteral("clinical/romRepeatabilityDeg"), a.romRepeatability_deg).toDouble(),
      0.0, 20.0);
  a.idleLockMinutes = std::clamp(
      s.value(QStringLiteral("security/idleLockMinutes"), a.idleLockMinutes).toInt(), 0, 240);
  return a;
}

void AppSettings::save(QSettings& s) const {
  s.setValue(QStringLiteral("ui/language"), language);
  s.setValue(QStringLiteral("capture/jerkThreshold"), jerkThreshold);
  s.setValue(QStringLiteral("capture/jerkHoldMs"), jerkHold_ms);
  s.setValue(QStringLiteral("capture/trialsPerKind"), trialsPerKind);
  s.setValue(QStringLiteral("capture/neutralTrials"), neutralTrials);
  s.setValue(QStringLiteral("device/calibrationMaxAgeDays"), calibrationMaxAgeDays);
  s.setValue(QStringLiteral("device/profile"), deviceProfilePath);
  s.setValue(QStringLiteral("storage/database"), databasePath);
  s.setValue(QStringLiteral("device/lastPort"), lastPort);
  s.setValue(QStringLiteral("device/lastBaud"), lastBaud);
  s.setValue(QStringLiteral("ui/plotWindowS"), plotWindow_s);
  s.setValue(QStringLiteral("clinical/romRepeatabilityDeg"), romRepeatability_deg);
  s.sync();
  s.setValue(QStringLiteral("security/idleLockMinutes"), idleLockMinutes);
}

}  // namespace turmell::ui
