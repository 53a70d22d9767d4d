#include "turmell/ui/CalibrationWizard.h"

#include <QLocale>
#include <QRegularExpression>
#include <cmath>

#include "CalibrationImuPage.h"
#include "CalibrationIntroPage.h"
#include "CalibrationSummaryPage.h"
#include "CalibrationVerifyPage.h"
#include "CalibrationWirePage.h"
#include "SteadyReadingPage.h"
#include "turmell/ui/NumberFormat.h"

namespace turmell::ui {

CalibrationWizard::CalibrationWizard(CalibrationSource& source, device::DeviceProfile profile,
                                     QWidget* parent)
    : QWizard(parent),
      m_source(source),
      m_profile(std::move(profile)),
      m_outcome(std::make_unique<CalibrationOutcome>()) {
  qRegisterMetaType<acquisition::SteadyReading>();
  setObjectName(QStringLiteral("calibrationWizard"));
  setWindowTitle(tr("Calibrate the device"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  m_outcome->calibratedProfile = m_profile;
  const QVector<double> lengths = defaultGaugeLengths(m_profile);
  setPage(IntroPageId, new CalibrationIntroPage(this));
  for (int i = 0; i < device::kSensorCount; ++i) {
    setPage(FirstWirePageId + i, new CalibrationWirePage(this, *m_outcome, i, lengths));
  }
  setPage(ImuPageId, new CalibrationImuPage(this, *m_outcome));
  setPage(VerifyPageId, new CalibrationVerifyPage(this, *m_outcome));
  setPage(SummaryPageId, new CalibrationSummaryPage(this, *m_outcome));
  resize(900, 680);
  m_source.start();
  connect(this, &QDialog::finished, this, [this] {
    m_source.simulateJig(std::nullopt, 0.0);
    m_source.stop();
  });
}

CalibrationWizard::~CalibrationWizard() = default;

void CalibrationWizard::setRecords(storage::ClinicalRecords* records) { m_records = records; }

void CalibrationWizard::setExaminer(const QString& name) {
  static_cast<CalibrationSummaryPage*>(page(SummaryPageId))->setExaminer(name);
}

const CalibrationOutcome& CalibrationWizard::outcome() const { return *m_outcome; }

QVector<double> CalibrationWizard::defaultGaugeLengths(const device::DeviceProfile& profile) {
  double lo = profile.sensors[0].minLength_mm;
  double hi = profile.sensors[0].maxLength_mm;
  for (const device::Sensor& s : profile.sensors) {
    lo = std::max(lo, s.minLength_mm);
    hi = std::min(hi, s.maxLength_mm);
  }
  QVector<double> out;
  for (double f : {0.2, 0.5, 0.8}) out << 10.0 * std::round((lo + f * (hi - lo)) / 10.0);
  return out;
}

std::optional<QVector<double>> CalibrationWizard::parseGaugeLengths(const QString& text,
                                                                    const device::Sensor& sensor) {
  static const QRegularExpression separators(QStringLiteral("[,;\\s]+"));
  QVector<double> out;
  for (const QString& part : text.split(separators, Qt::SkipEmptyParts)) {
    bool ok = false;
    double v = QLocale::c().toDouble(part, &ok);
    if (!ok) v = QLocale().toDouble(part, &ok);
    if (!ok || !std::isfinite(v) || v <= 0.0 || v > sensor.maxLength_mm) return std::nullopt;
    out << v;
  }
  if (out.isEmpty()) return std::nullopt;
  return out;
}

bool CalibrationWizard::store(QString* error) {
  if (m_records) {
    const storage::WriteResult stored = session::storeCalibration(*m_records, *m_outcome);
    if (!stored) {
      *error = stored.error;
      return false;
    }
    m_outcome->calibrationId = stored.id;
  }
  emit calibrationStored(*m_outcome);
  return true;
}

}  // namespace turmell::ui
