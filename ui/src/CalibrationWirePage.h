#pragma once

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "SteadyReadingPage.h"
#include "WizardParts.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/NumberFormat.h"

// One page per wire: its gauge lengths, a steady reading recorded at each, the fit (eq. 41) with
// each point's residual, or the refusal with its reason (Next stays disabled until redone).
// Private to CalibrationWizard.cpp, the one file that includes it.
namespace turmell::ui {

class CalibrationWirePage : public SteadyReadingPage {
 public:
  // Two readings closer than this (≈ 1 mm) at different gauge marks: the wire was not moved.
  static constexpr double kSameReading_counts = 2.0;

  CalibrationWirePage(CalibrationWizard* wizard, CalibrationOutcome& outcome, int wire,
                      const QVector<double>& lengths)
      : SteadyReadingPage(wizard, wizard->source()),
        m_wizard(wizard),
        m_outcome(outcome),
        m_wire(wire),
        m_lengths(lengths) {
    const device::Sensor& s = wizard->profile().sensors[std::size_t(wire)];
    setTitle(CalibrationWizard::tr("Wire %1 of %2: %3 (module %4)")
                 .arg(wire + 1)
                 .arg(device::kSensorCount)
                 .arg(s.id)
                 .arg(QChar::fromLatin1(s.module)));
    setSubTitle(
        CalibrationWizard::tr("Pull the wire to each gauge length in turn, hold it "
                              "still and record the point."));
    auto* layout = new QVBoxLayout(this);

    auto* form = new QFormLayout;
    m_lengthsEdit = new QLineEdit(this);
    m_lengthsEdit->setObjectName(QStringLiteral("gaugeLengths"));
    m_lengthsEdit->setText(lengthsText());
    m_lengthsEdit->setToolTip(CalibrationWizard::tr(
        "The gauge marks to pull the wire to, in mm, separated by commas (at least two)."));
    auto* lengthsLabel = new QLabel(CalibrationWizard::tr("&Gauge lengths (mm):"), this);
    lengthsLabel->setBuddy(m_lengthsEdit);
    form->addRow(lengthsLabel, m_lengthsEdit);
    layout->addLayout(form);

    m_target = wizard::wrapped(QString(), this);
    m_target->setObjectName(QStringLiteral("gaugeTarget"));
    QFont big = m_target->font();
    big.setPointSizeF(big.pointSizeF() * 1.2);
    m_target->setFont(big);
    layout->addWidget(m_target);

    m_record = actionButton(CalibrationWizard::tr("&Record point"), QStringLiteral("recordPoint"));
    m_redo = actionButton(CalibrationWizard::tr("Re&do wire"), QStringLiteral("redoWire"));
    m_steady = addSteadyRow(layout, QStringLiteral("steadyIndicator"), {m_record, m_redo});
    m_steady->setMinimumWidth(260);

    m_table = wizard::makeTable(
        {CalibrationWizard::tr("Gauge length (mm)"), CalibrationWizard::tr("Filtered counts"),
         CalibrationWizard::tr("Residual (mm)")},
        this);
    m_table->setObjectName(QStringLiteral("pointsTable"));
    layout->addWidget(m_table, 1);

    m_status = wizard::wrapped(QString(), this);
    m_status->setObjectName(QStringLiteral("fitStatus"));
    layout->addWidget(m_status);

    connect(m_record, &QPushButton::clicked, this, [this] { record(); });
    connect(m_redo, &QPushButton::clicked, this, [this] { redo(); });
    connect(m_lengthsEdit, &QLineEdit::textEdited, this, [this](const QString& text) {
      const auto parsed = CalibrationWizard::parseGaugeLengths(
          text, m_wizard->profile().sensors[std::size_t(m_wire)]);
      m_lengthsValid = parsed.has_value();
      if (parsed) m_lengths = *parsed;
      updateTarget();
    });
  }

  void initializePage() override {
    forgetReading();
    updateTarget();
    m_wizard->source().start();
    updateSteady();
    m_record->setFocus();
  }

  bool isComplete() const override {
    const auto& fit = m_outcome.fits[std::size_t(m_wire)];
    return fit && fit->ok();
  }

 private:
  void readingChanged() override { updateSteady(); }

  QString lengthsText() const {
    QStringList parts;
    for (double l : m_lengths) parts << QLocale::c().toString(l, 'g', 6);
    return parts.join(QStringLiteral(", "));
  }

  std::vector<device::CalibrationPoint>& points() { return m_outcome.points[std::size_t(m_wire)]; }

  std::optional<double> nextLength() const {
    const std::size_t n = m_outcome.points[std::size_t(m_wire)].size();
    if (!m_lengthsValid || m_outcome.fits[std::size_t(m_wire)] ||
        n >= static_cast<std::size_t>(m_lengths.size())) {
      return std::nullopt;
    }
    return m_lengths[static_cast<qsizetype>(n)];
  }

  void updateTarget() {
    m_lengthsEdit->setEnabled(points().empty() && !m_outcome.fits[std::size_t(m_wire)]);
    const std::optional<double> next = nextLength();
    if (!m_lengthsValid) {
      m_target->setText(CalibrationWizard::tr(
          "The gauge lengths are not valid: give positive lengths in mm within the sensor's "
          "range, separated by commas."));
      m_target->setStyleSheet(QString::fromLatin1(kBad));
    } else if (next) {
      m_target->setText(CalibrationWizard::tr("Point %1 of %2: pull the wire to the <b>%3 mm</b> "
                                              "mark and hold it still.")
                            .arg(points().size() + 1)
                            .arg(m_lengths.size())
                            .arg(formatNumber(*next, 1)));
      m_target->setStyleSheet(QString());
    } else if (m_outcome.fits[std::size_t(m_wire)]) {
      m_target->setText(CalibrationWizard::tr("Let the wire go back to the platform."));
      m_target->setStyleSheet(QString());
    }
    // The simulated examiner holds the wire at the mark (or lets it go).
    m_wizard->source().simulateJig(next ? std::optional<int>(m_wire) : std::nullopt,
                                   next.value_or(0.0));
    updateSteady();
  }

  void updateSteady() {
    const auto& r = reading();
    const bool steady = r && r->steady[std::size_t(m_wire)];
    if (!r || r->samples == 0) {
      m_steady->setText(CalibrationWizard::tr("Waiting for readings…"));
      m_steady->setStyleSheet(QString::fromLatin1(kWait));
    } else if (steady) {
      m_steady->setText(CalibrationWizard::tr("● Steady: %1 counts")
                            .arg(formatNumber(r->counts[std::size_t(m_wire)], 2)));
      m_steady->setStyleSheet(QString::fromLatin1(kOk));
    } else {
      m_steady->setText(CalibrationWizard::tr("○ Not steady yet (±%1 counts): hold still")
                            .arg(formatNumber(r->std_counts[std::size_t(m_wire)], 2)));
      m_steady->setStyleSheet(QString::fromLatin1(kWait));
    }
    m_record->setEnabled(steady && nextLength().has_value());
    m_redo->setEnabled(!points().empty());
  }

  void record() {
    const std::optional<double> next = nextLength();
    if (!reading() || !reading()->steady[std::size_t(m_wire)] || !next) return;
    const double counts = reading()->counts[std::size_t(m_wire)];
    for (const device::CalibrationPoint& p : points()) {
      if (std::abs(p.counts - counts) < kSameReading_counts &&
          std::abs(p.length_mm - *next) >= 1.0) {
        m_status->setText(CalibrationWizard::tr("The reading has not changed since the %1 mm "
                                                "point: pull the wire to the %2 mm mark first.")
                              .arg(formatNumber(p.length_mm, 1), formatNumber(*next, 1)));
        m_status->setStyleSheet(QString::fromLatin1(kBad));
        return;
      }
    }
    m_status->clear();
    points().push_back({counts, *next});
    if (points().size() >= static_cast<std::size_t>(m_lengths.size())) fit();
    updateTable();
    updateTarget();
    // The next point needs a steady window that starts after this one.
    forgetReading();
    m_wizard->source().start();
    updateSteady();
    emit completeChanged();
  }

  void fit() {
    // The sensor model's plausibility gate (is the gauge in mm?), as turmell-cli calibrate.
    m_outcome.fits[std::size_t(m_wire)] = device::fitSensorCalibration(
        points(), device::plausibleFor(m_wizard->profile(), std::size_t(m_wire)));
    const device::SensorCalibrationFit& f = *m_outcome.fits[std::size_t(m_wire)];
    if (f.ok()) {
      m_status->setText(CalibrationWizard::tr("Fitted: offset %1 mm, %2 counts/mm, RMS residual "
                                              "%3 mm.")
                            .arg(formatNumber(f.calibration.offset_mm, 2),
                                 formatNumber(f.calibration.counts_per_mm, 4),
                                 formatNumber(f.rms_mm, 2)));
      m_status->setStyleSheet(QString::fromLatin1(kOk));
    } else {
      m_status->setText(CalibrationWizard::tr("Refused: %1 (%2). Press Redo wire and record it "
                                              "again.")
                            .arg(refusal(f.status), f.reason));
      m_status->setStyleSheet(QString::fromLatin1(kBad));
    }
  }

  // What a refused fit means, in the user's language (the core's reason adds the numbers).
  static QString refusal(device::CalibrationFitStatus status) {
    using S = device::CalibrationFitStatus;
    switch (status) {
      case S::Degenerate:
        return CalibrationWizard::tr(
            "the points do not determine a line: too few distinct "
            "lengths or too little span between them");
      case S::ResidualTooHigh:
        return CalibrationWizard::tr(
            "the points do not lie on a line: a mark was misread or "
            "the wire moved");
      case S::BadScale:
        return CalibrationWizard::tr("the counts do not grow with the length");
      case S::InvalidInput:
        return CalibrationWizard::tr("a reading is not a valid number");
      case S::ImplausibleScale:
        return CalibrationWizard::tr(
            "the scale is far outside what this sensor can have: is the gauge in mm?");
      case S::OutOfRange:
        return CalibrationWizard::tr(
            "a gauge length is outside the wire's range: is the gauge in mm?");
      case S::NoPoints:
      case S::Ok:
        break;
    }
    return CalibrationWizard::tr("no points recorded");
  }

  void redo() {
    points().clear();
    m_outcome.fits[std::size_t(m_wire)].reset();
    m_status->clear();
    forgetReading();
    updateTable();
    updateTarget();
    m_wizard->source().start();
    emit completeChanged();
    m_record->setFocus();
  }

  void updateTable() {
    const auto& pts = points();
    const auto& fit = m_outcome.fits[std::size_t(m_wire)];
    m_table->setRowCount(static_cast<int>(pts.size()));
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const int row = static_cast<int>(i);
      m_table->setItem(row, 0, wizard::cell(formatNumber(pts[i].length_mm, 1)));
      m_table->setItem(row, 1, wizard::cell(formatNumber(pts[i].counts, 2)));
      const bool haveResidual = fit && i < fit->residuals_mm.size();
      m_table->setItem(
          row, 2,
          wizard::cell(haveResidual ? formatNumber(fit->residuals_mm[i], 2) : QStringLiteral("—")));
    }
  }

  CalibrationWizard* m_wizard;
  CalibrationOutcome& m_outcome;
  int m_wire;
  QVector<double> m_lengths;
  bool m_lengthsValid = true;
  QLineEdit* m_lengthsEdit = nullptr;
  QLabel* m_target = nullptr;
  QLabel* m_steady = nullptr;
  QPushButton* m_record = nullptr;
  QPushButton* m_redo = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_status = nullptr;
};

}  // namespace turmell::ui
