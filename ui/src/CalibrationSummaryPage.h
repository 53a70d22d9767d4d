#pragma once

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QWizardPage>
#include <algorithm>
#include <cmath>

#include "WizardParts.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/NumberFormat.h"

// The summary: every wire's fit, the IMU checks and the verification; Finish stores them.
// Private to CalibrationWizard.cpp, the one file that includes it.
namespace turmell::ui {

class CalibrationSummaryPage : public QWizardPage {
 public:
  CalibrationSummaryPage(CalibrationWizard* wizard, CalibrationOutcome& outcome)
      : QWizardPage(wizard), m_wizard(wizard), m_outcome(outcome) {
    setTitle(CalibrationWizard::tr("Summary"));
    setSubTitle(
        CalibrationWizard::tr("Finish stores the calibration; it becomes the one in use "
                              "for this device."));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_examiner = new QLineEdit(this);
    m_examiner->setObjectName(QStringLiteral("examiner"));
    auto* examinerLabel = new QLabel(CalibrationWizard::tr("&Examiner:"), this);
    examinerLabel->setBuddy(m_examiner);
    form->addRow(examinerLabel, m_examiner);
    m_serial = new QLineEdit(this);
    m_serial->setObjectName(QStringLiteral("deviceSerial"));
    auto* serialLabel = new QLabel(CalibrationWizard::tr("Device &serial:"), this);
    serialLabel->setBuddy(m_serial);
    form->addRow(serialLabel, m_serial);
    m_date = new QLabel(this);
    m_date->setObjectName(QStringLiteral("calibrationDate"));
    form->addRow(CalibrationWizard::tr("Date:"), m_date);
    layout->addLayout(form);
    m_table =
        wizard::makeTable({CalibrationWizard::tr("Wire"), CalibrationWizard::tr("Offset d (mm)"),
                           CalibrationWizard::tr("Scale s (counts/mm)"),
                           CalibrationWizard::tr("RMS (mm)"), CalibrationWizard::tr("Points")},
                          this);
    m_table->setObjectName(QStringLiteral("summaryTable"));
    layout->addWidget(m_table, 1);
    m_imu = wizard::wrapped(QString(), this);
    layout->addWidget(m_imu);
    m_error = wizard::wrapped(QString(), this);
    m_error->setObjectName(QStringLiteral("storeError"));
    m_error->setStyleSheet(QString::fromLatin1(kBad));
    layout->addWidget(m_error);
    connect(m_examiner, &QLineEdit::textChanged, this, [this] { emit completeChanged(); });
    connect(m_serial, &QLineEdit::textChanged, this, [this] { emit completeChanged(); });
  }

  void setExaminer(const QString& name) { m_examiner->setText(name); }

  void initializePage() override {
    if (m_serial->text().isEmpty()) {
      m_serial->setText(m_wizard->source().deviceSerial().isEmpty()
                            ? m_wizard->profile().serial
                            : m_wizard->source().deviceSerial());
    }
    m_outcome.calibratedAt = QDateTime::currentDateTimeUtc();
    m_date->setText(QLocale().toString(m_outcome.calibratedAt.toLocalTime(), QLocale::LongFormat));
    m_table->setRowCount(device::kSensorCount);
    for (int i = 0; i < device::kSensorCount; ++i) {
      const auto k = std::size_t(i);
      m_table->setItem(i, 0, wizard::cell(m_wizard->profile().sensors[k].id));
      const auto& f = m_outcome.fits[k];
      if (!f) continue;
      m_table->setItem(i, 1, wizard::cell(formatNumber(f->calibration.offset_mm, 2)));
      m_table->setItem(i, 2, wizard::cell(formatNumber(f->calibration.counts_per_mm, 4)));
      m_table->setItem(i, 3, wizard::cell(formatNumber(f->rms_mm, 2)));
      m_table->setItem(i, 4, wizard::cell(QString::number(f->points)));
    }
    QStringList imu;
    for (int k = 0; k < 2; ++k) {
      const auto& c = m_outcome.imu[std::size_t(k)];
      if (!c) continue;
      imu << CalibrationWizard::tr("IMU%1 gyro bias %2 °/s")
                 .arg(k + 1)
                 .arg(formatVector(c->gyroBias_dps, 2));
    }
    m_imu->setText(imu.join(QStringLiteral(" · ")));
    m_error->clear();
    m_examiner->setFocus();
  }

  bool isComplete() const override {
    return !m_examiner->text().trimmed().isEmpty() && !m_serial->text().trimmed().isEmpty();
  }

  bool validatePage() override {
    m_outcome.examiner = m_examiner->text().trimmed();
    m_outcome.deviceSerial = m_serial->text().trimmed();
    QString error;
    if (!m_wizard->store(&error)) {
      m_error->setText(CalibrationWizard::tr("The calibration could not be stored: %1").arg(error));
      return false;
    }
    return true;
  }

 private:
  CalibrationWizard* m_wizard;
  CalibrationOutcome& m_outcome;
  QLineEdit* m_examiner = nullptr;
  QLineEdit* m_serial = nullptr;
  QLabel* m_date = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_imu = nullptr;
  QLabel* m_error = nullptr;
};

}  // namespace turmell::ui
