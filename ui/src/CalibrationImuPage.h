#pragma once

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "SteadyReadingPage.h"
#include "WizardParts.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/NumberFormat.h"

// The IMU rest check: gravity, tilt and gyro biases of both IMUs with the device at rest.
// Private to CalibrationWizard.cpp, the one file that includes it.
namespace turmell::ui {

class CalibrationImuPage : public SteadyReadingPage {
 public:
  CalibrationImuPage(CalibrationWizard* wizard, CalibrationOutcome& outcome)
      : SteadyReadingPage(wizard, wizard->source()), m_wizard(wizard), m_outcome(outcome) {
    setTitle(CalibrationWizard::tr("IMUs at rest"));
    setSubTitle(
        CalibrationWizard::tr("Keep the device completely still on the table: both "
                              "IMUs must see gravity straight along the base's vertical "
                              "and no rotation; their gyroscope biases are recorded."));
    auto* layout = new QVBoxLayout(this);
    m_live = wizard::wrapped(QString(), this);
    m_live->setObjectName(QStringLiteral("imuLive"));
    layout->addWidget(m_live);
    m_check = actionButton(CalibrationWizard::tr("&Check the IMUs"), QStringLiteral("checkImu"));
    auto* row = new QHBoxLayout;
    row->addWidget(m_check);
    row->addStretch(1);
    layout->addLayout(row);
    m_table = wizard::makeTable(
        {CalibrationWizard::tr("IMU"), CalibrationWizard::tr("|g| (g)"),
         CalibrationWizard::tr("Tilt (°)"), CalibrationWizard::tr("Gyro bias (°/s)"),
         CalibrationWizard::tr("Check")},
        this);
    m_table->setObjectName(QStringLiteral("imuTable"));
    m_table->setRowCount(2);
    layout->addWidget(m_table, 1);
    m_status = wizard::wrapped(QString(), this);
    m_status->setObjectName(QStringLiteral("imuStatus"));
    layout->addWidget(m_status);
    connect(m_check, &QPushButton::clicked, this, [this] { check(); });
  }

  void initializePage() override {
    m_wizard->source().simulateJig(std::nullopt, 0.0);
    m_wizard->source().start();
    forgetReading();
    updateLive();
    m_check->setFocus();
  }

  bool isComplete() const override {
    return m_outcome.imu[0] && m_outcome.imu[0]->ok && m_outcome.imu[1] && m_outcome.imu[1]->ok;
  }

 private:
  void readingChanged() override { updateLive(); }

  static QString imuName(int k) {
    return k == 0 ? CalibrationWizard::tr("IMU1 (base)") : CalibrationWizard::tr("IMU2 (platform)");
  }

  void updateLive() {
    const auto& r = reading();
    if (!r || r->samples == 0) {
      m_live->setText(CalibrationWizard::tr("Waiting for readings…"));
      m_check->setEnabled(false);
      return;
    }
    QStringList lines;
    for (int k = 0; k < 2; ++k) {
      const acquisition::ImuWindow& w = r->imu[std::size_t(k)];
      lines << CalibrationWizard::tr("%1: |a| %2 g, gyro %3 °/s")
                   .arg(imuName(k), formatNumber(w.accelMean_g.norm(), 3),
                        formatVector(w.gyroMean_dps, 2));
    }
    m_live->setText(lines.join(QStringLiteral("<br>")));
    m_check->setEnabled(r->full());
  }

  void check() {
    const auto& r = reading();
    if (!r || !r->full()) return;
    QStringList problems;
    for (int k = 0; k < 2; ++k) {
      const auto i = std::size_t(k);
      m_outcome.imu[i] = device::checkImuAtRest(r->accel_g[i], r->gyro_dps[i]);
      const device::ImuCheck& c = *m_outcome.imu[i];
      m_table->setItem(k, 0, wizard::cell(imuName(k)));
      m_table->setItem(k, 1, wizard::cell(formatNumber(c.gravity_g, 3)));
      m_table->setItem(k, 2, wizard::cell(formatNumber(c.tilt_deg, 1)));
      m_table->setItem(k, 3, wizard::cell(formatVector(c.gyroBias_dps, 2)));
      auto* verdict = wizard::cell(c.ok ? CalibrationWizard::tr("pass")
                                        : CalibrationWizard::tr("fail: %1").arg(c.reason));
      verdict->setForeground(c.ok ? QColor(0x1b, 0x5e, 0x20) : QColor(0xb7, 0x1c, 0x1c));
      m_table->setItem(k, 4, verdict);
      if (!c.ok) problems << QStringLiteral("%1: %2").arg(imuName(k), c.reason);
    }
    if (problems.isEmpty()) {
      m_status->setText(
          CalibrationWizard::tr("Both IMUs pass; their gyroscope biases are "
                                "recorded with the calibration."));
      m_status->setStyleSheet(QString::fromLatin1(kOk));
    } else {
      m_status->setText(CalibrationWizard::tr("Refused: %1. Keep the device still and check "
                                              "again.")
                            .arg(problems.join(QStringLiteral("; "))));
      m_status->setStyleSheet(QString::fromLatin1(kBad));
    }
    emit completeChanged();
  }

  CalibrationWizard* m_wizard;
  CalibrationOutcome& m_outcome;
  QLabel* m_live = nullptr;
  QPushButton* m_check = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_status = nullptr;
};

}  // namespace turmell::ui
