#pragma once

#include <QDateTime>
#include <QString>
#include <cstdint>
#include <optional>

#include "turmell/device/DeviceProfile.h"
#include "turmell/storage/CalibrationInUse.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Records.h"

// Which device is measuring and which calibration it measures with: one rule for the GUI, the
// CLI's capture and the demo (docs/session.md, "The calibration in use").
namespace turmell::session {

// The serial the records know a device by, from what the device announced in its Identify
// frame: "SIMULATED-<n>" for the built-in simulated device, "TM-<n>" for a Turmell-Meter.
// Empty when the device announced 0 (no serial in its EEPROM).
QString announcedDeviceSerial(std::uint32_t serial, bool simulated);

// True for a serial made by announcedDeviceSerial(…, true).
bool isSimulatedSerial(const QString& serial);

struct CalibrationChoice {
  QString deviceSerial;  // the device asked about
  // The calibration found: the device's own newest, else the newest of any other device (which
  // is only shown, with otherDevice set, never applied).
  std::optional<storage::Calibration> calibration;
  QString calibrationSerial;  // serial of the calibration's device
  storage::CalibrationWarning warning;
  QString error;  // the records could not be read
  // The calibration to measure with: found and of this device.
  bool usable() const { return calibration.has_value() && !warning.otherDevice; }
  std::optional<qint64> usableId() const {
    return usable() ? std::optional<qint64>(calibration->id) : std::nullopt;
  }
};

// The calibration in use for the device `deviceSerial`: ClinicalRecords::calibrationInUse of
// that device (its newest); when it has none, the newest calibration of any other device, with
// the warning that says so. Age checked against `now` and `maxAgeDays` (≤ 0: no age check).
// With nothing connected (`connected` false; deviceSerial is then the one expected, e.g. the
// profile's), another device's calibration is still found and warned about, but never the
// simulated device's: it says nothing about a real device expected here.
CalibrationChoice findCalibrationInUse(storage::ClinicalRecords& records,
                                       const QString& deviceSerial, const QDateTime& now,
                                       int maxAgeDays, bool connected = true);

// `nominal` with the choice's calibration applied when it is usable; `nominal` itself when there
// is none. No value, with *problem, when the stored calibration cannot be applied.
std::optional<device::DeviceProfile> profileForChoice(const device::DeviceProfile& nominal,
                                                      const CalibrationChoice& choice,
                                                      QString* problem = nullptr);

}  // namespace turmell::session
