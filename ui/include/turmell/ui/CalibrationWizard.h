#pragma once

#include <QDateTime>
#include <QVector>
#include <QWizard>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "turmell/device/DeviceProfile.h"
#include "turmell/device/SensorCalibration.h"
#include "turmell/session/CalibrationProcedure.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/ui/CalibrationSource.h"

namespace turmell::ui {

// The finished calibration (session/CalibrationProcedure.h), kept by the core in one transaction.
using CalibrationOutcome = session::CalibrationOutcome;

// The guided sensor calibration (paper §2.5, eq. 41, Tables 2–3) as a QWizard a physiotherapist
// can follow: an introduction, one page per wire (pull it to each gauge length, record the
// steady reading; the fit and its residual per point; a refusal with its reason keeps Next
// disabled until the wire is redone), the IMU rest check, the verification at the home pose and
// a summary whose Finish stores the calibration through the records (it becomes the one in use)
// and emits calibrationStored(). With the simulated device it moves the simulated jig itself.
class CalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId {
    IntroPageId = 0,
    FirstWirePageId = 1,  // wire i is page FirstWirePageId + i
    ImuPageId = FirstWirePageId + device::kSensorCount,
    VerifyPageId,
    SummaryPageId,
  };

  CalibrationWizard(CalibrationSource& source, device::DeviceProfile profile,
                    QWidget* parent = nullptr);
  ~CalibrationWizard() override;

  // Where Finish stores the calibration; without records Finish only emits calibrationStored.
  void setRecords(storage::ClinicalRecords* records);
  void setExaminer(const QString& name);

  // Three gauge lengths at 20, 50 and 80 % of the narrowest sensor range, rounded to 10 mm.
  static QVector<double> defaultGaugeLengths(const device::DeviceProfile& profile);
  // Parses "100, 240; 380" (mm, separated by commas, semicolons or spaces); no value when a
  // number is malformed, not positive or outside [0, max] of the sensor's range.
  static std::optional<QVector<double>> parseGaugeLengths(const QString& text,
                                                          const device::Sensor& sensor);

  const CalibrationOutcome& outcome() const;
  CalibrationSource& source() const { return m_source; }
  const device::DeviceProfile& profile() const { return m_profile; }

 signals:
  void calibrationStored(const turmell::session::CalibrationOutcome& outcome);

 private:
  friend class CalibrationSummaryPage;
  bool store(QString* error);

  CalibrationSource& m_source;
  device::DeviceProfile m_profile;
  storage::ClinicalRecords* m_records = nullptr;
  std::unique_ptr<CalibrationOutcome> m_outcome;
};

}  // namespace turmell::ui

Q_DECLARE_METATYPE(turmell::session::CalibrationOutcome)
