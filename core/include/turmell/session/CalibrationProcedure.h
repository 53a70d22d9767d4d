#pragma once

#include <QDateTime>
#include <QString>
#include <array>
#include <optional>
#include <vector>

#include "turmell/device/DeviceProfile.h"
#include "turmell/device/SensorCalibration.h"
#include "turmell/storage/ClinicalRecords.h"

// The end of a sensor calibration (paper §2.5, eq. 41, Tables 2–3): what it consists of and how
// it is kept. The GUI's calibration wizard collects it; the records keep it in one transaction.
namespace turmell::session {

// Everything a finished calibration consists of: per wire the recorded points and their fit
// (eq. 41), both IMU rest checks (gravity, tilt, gyro biases), the verification at the home pose
// (paper Table 3), who calibrated which device when, and the profile with the new calibration.
struct CalibrationOutcome {
  std::array<std::vector<device::CalibrationPoint>, device::kSensorCount> points;
  std::array<std::optional<device::SensorCalibrationFit>, device::kSensorCount> fits;
  std::array<std::optional<device::ImuCheck>, 2> imu;  // 0: base IMU1, 1: platform IMU2
  std::optional<device::HomeVerification> verification;
  device::DeviceProfile calibratedProfile;
  QString examiner;
  QString deviceSerial;
  QDateTime calibratedAt;    // UTC
  qint64 calibrationId = 0;  // once stored
};

// Stores `outcome` as the device's newest calibration (the one in use from now on): the device
// (registered with the calibrated profile when the records do not know it), the examiner (added
// when new) and the calibration with every reading and both IMU checks, in one transaction, so
// a failure leaves the records as they were. The WriteResult's id is the calibration's.
storage::WriteResult storeCalibration(storage::ClinicalRecords& records,
                                      const CalibrationOutcome& outcome);

}  // namespace turmell::session
