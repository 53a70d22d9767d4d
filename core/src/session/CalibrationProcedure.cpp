#include "turmell/session/CalibrationProcedure.h"

#include "turmell/storage/CalibrationInUse.h"

namespace turmell::session {

storage::WriteResult storeCalibration(storage::ClinicalRecords& records,
                                      const CalibrationOutcome& outcome) {
  storage::Calibration record =
      storage::calibrationRecord(outcome.fits, outcome.points, outcome.imu);
  record.calibratedAt = outcome.calibratedAt;
  return records.addCalibrationOf(outcome.deviceSerial,
                                  QString::fromUtf8(device::toJson(outcome.calibratedProfile)),
                                  outcome.examiner, std::move(record));
}

}  // namespace turmell::session
