#include "turmell/session/DeviceCalibration.h"

namespace turmell::session {

namespace {
const QLatin1String kSimulatedPrefix("SIMULATED-");
}

QString announcedDeviceSerial(std::uint32_t serial, bool simulated) {
  if (serial == 0) return {};
  return (simulated ? QString(kSimulatedPrefix) : QStringLiteral("TM-")) + QString::number(serial);
}

bool isSimulatedSerial(const QString& serial) { return serial.startsWith(kSimulatedPrefix); }

CalibrationChoice findCalibrationInUse(storage::ClinicalRecords& records,
                                       const QString& deviceSerial, const QDateTime& now,
                                       int maxAgeDays, bool connected) {
  CalibrationChoice choice;
  choice.deviceSerial = deviceSerial;
  const std::vector<storage::Device> devices = records.devices();
  if (!records.lastReadError().isEmpty()) {
    choice.error = records.lastReadError();
    return choice;
  }
  for (const storage::Device& d : devices) {
    std::optional<storage::Calibration> c = records.calibrationInUse(d.id);
    if (!c) continue;
    const bool mine = d.serial == deviceSerial;
    if (!connected && !mine && isSimulatedSerial(d.serial)) continue;
    const bool haveMine = choice.calibration && choice.calibrationSerial == deviceSerial;
    if (mine || (!haveMine &&
                 (!choice.calibration || c->calibratedAt > choice.calibration->calibratedAt))) {
      choice.calibration = std::move(c);
      choice.calibrationSerial = d.serial;
    }
  }
  if (choice.calibration) {
    choice.warning = storage::checkCalibrationInUse(*choice.calibration, deviceSerial,
                                                    choice.calibrationSerial, now, maxAgeDays);
  }
  return choice;
}

std::optional<device::DeviceProfile> profileForChoice(const device::DeviceProfile& nominal,
                                                      const CalibrationChoice& choice,
                                                      QString* problem) {
  if (!choice.usable()) return nominal;
  return storage::applyStoredCalibration(nominal, *choice.calibration, problem);
}

}  // namespace turmell::session
