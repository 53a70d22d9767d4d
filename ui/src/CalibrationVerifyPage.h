#pragma once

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

// The verification at the home pose with the new calibration (paper Table 3).
// Private to CalibrationWizard.cpp, the one file that includes it.
namespace turmell::ui {

class CalibrationVerifyPage : public SteadyReadingPage {
 public:
  CalibrationVerifyPage(CalibrationWizard* wizard, CalibrationOutcome& outcome)
      : SteadyReadingPage(wizard, wizard->source()), m_wizard(wizard), m_outcome(outcome) {
    setTitle(CalibrationWizard::tr("Verification at the home pose"));
    setSubTitle(
        CalibrationWizard::tr("All wires on the platform, the platform in its home "
                              "position: the lengths read with the new calibration are "
                              "compared with the device's design (paper Table 3)."));
    auto* layout = new QVBoxLayout(this);
    m_verify = actionButton(CalibrationWizard::tr("&Verify"), QStringLiteral("verify"));
    m_steady = addSteadyRow(layout, QStringLiteral("verifySteady"), {m_verify});
    m_table = wizard::makeTable(
        {CalibrationWizard::tr("Wire"), CalibrationWizard::tr("Measured (mm)"),
         CalibrationWizard::tr("Design (mm)"), CalibrationWizard::tr("Error (mm)")},
        this);
    m_table->setObjectName(QStringLiteral("verifyTable"));
    layout->addWidget(m_table, 1);
    m_status = wizard::wrapped(QString(), this);
    m_status->setObjectName(QStringLiteral("verifyStatus"));
    layout->addWidget(m_status);
    connect(m_verify, &QPushButton::clicked, this, [this] { verify(); });
  }

  void initializePage() override {
    m_wizard->source().simulateJig(std::nullopt, 0.0);
    m_wizard->source().start();
    m_outcome.calibratedProfile = device::applyCalibration(m_wizard->profile(), m_outcome.fits);
    forgetReading();
    updateSteady();
    m_verify->setFocus();
  }

  bool isComplete() const override { return m_outcome.verification && m_outcome.verification->ok; }

 private:
  void readingChanged() override { updateSteady(); }
  void updateSteady() { showAllWiresSteady(m_steady, m_verify); }

  void verify() {
    if (!allWiresSteady()) return;
    m_outcome.verification = device::verifyAtHome(m_outcome.calibratedProfile, reading()->counts);
    const device::HomeVerification& v = *m_outcome.verification;
    m_table->setRowCount(device::kSensorCount);
    for (int i = 0; i < device::kSensorCount; ++i) {
      const auto k = std::size_t(i);
      m_table->setItem(i, 0, wizard::cell(m_wizard->profile().sensors[k].id));
      m_table->setItem(i, 1, wizard::cell(formatNumber(v.measured_mm[k], 2)));
      m_table->setItem(i, 2, wizard::cell(formatNumber(v.expected_mm[k], 2)));
      auto* e = wizard::cell(formatNumber(v.error_mm[k], 2));
      if (std::abs(v.error_mm[k]) > v.wireTolerance_mm) e->setForeground(QColor(0xb7, 0x1c, 0x1c));
      m_table->setItem(i, 3, e);
    }
    if (v.ok) {
      m_status->setText(CalibrationWizard::tr("Pass: largest wire error %1 mm (limit %2 mm), "
                                              "largest vertex error %3 mm.")
                            .arg(formatNumber(v.maxAbsWireError_mm, 2),
                                 formatNumber(v.wireTolerance_mm, 1),
                                 formatNumber(v.maxVertexError_mm, 2)));
      m_status->setStyleSheet(QString::fromLatin1(kOk));
    } else {
      m_status->setText(
          CalibrationWizard::tr("Fail: %1. Check that the platform is at home and no wire is "
                                "slack, or go back and redo the wires.")
              .arg(v.reason));
      m_status->setStyleSheet(QString::fromLatin1(kBad));
    }
    emit completeChanged();
  }

  CalibrationWizard* m_wizard;
  CalibrationOutcome& m_outcome;
  QLabel* m_steady = nullptr;
  QPushButton* m_verify = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_status = nullptr;
};

}  // namespace turmell::ui
