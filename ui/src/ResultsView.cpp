#include "turmell/ui/ResultsView.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ClinicalBarDelegate.h"
#include "ReadOnlyTable.h"
#include "turmell/ui/ManifoldChart.h"
#include "turmell/ui/ManifoldSurfaceView.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::ui {

namespace {

QString methodName(const QString& method) {
  return method == QLatin1String("circles") ? ResultsView::tr("circle method")
                                            : ResultsView::tr("two-axis PoE fit");
}

}  // namespace

QString ResultsView::clinicalName(const QString& key) {
  if (key == QLatin1String("dorsiflexion_deg")) return tr("Dorsiflexion");
  if (key == QLatin1String("plantarflexion_deg")) return tr("Plantarflexion");
  if (key == QLatin1String("inversion_deg")) return tr("Inversion");
  if (key == QLatin1String("eversion_deg")) return tr("Eversion");
  if (key == QLatin1String("tc_about_x_deg")) return tr("TC axis to the shank axis");
  if (key == QLatin1String("tc_about_z_deg")) return tr("TC deviation in the transverse plane");
  if (key == QLatin1String("st_about_y_deg"))
    return tr("ST inclination above the transverse plane");
  if (key == QLatin1String("st_about_z_deg")) return tr("ST medial deviation");
  return key;
}

ResultsView::ResultsView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("ResultsView"));
  auto* split = new QSplitter(Qt::Horizontal, this);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);
  outer->addWidget(split);

  // The tables in one column that scrolls vertically, never sideways.
  m_leftScroll = new QScrollArea(split);
  m_leftScroll->setWidgetResizable(true);
  m_leftScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  m_leftScroll->setFrameShape(QFrame::NoFrame);
  auto* left = new QWidget;
  auto* col = new QVBoxLayout(left);
  col->setContentsMargins(0, 0, 0, 0);
  m_summary = new QLabel(left);
  m_summary->setWordWrap(true);
  col->addWidget(m_summary);
  auto* historyRow = new QHBoxLayout();
  m_provenance = new QLabel(left);
  m_provenance->setObjectName(QStringLiteral("resultProvenance"));
  m_history = new QComboBox(left);
  m_history->setObjectName(QStringLiteral("resultHistory"));
  m_history->setToolTip(tr("Every stored result of this session; choose one to show it"));
  m_history->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  auto* historyLabel = new QLabel(tr("&History:"), left);
  historyLabel->setBuddy(m_history);
  historyRow->addWidget(m_provenance, 1);
  historyRow->addWidget(historyLabel);
  historyRow->addWidget(m_history);
  col->addLayout(historyRow);

  auto* methodRow = new QHBoxLayout();
  m_compare = new QPushButton(tr("Compare with the &circle method"), left);
  m_progress = new QProgressBar(left);
  m_progress->setRange(0, 100);
  m_progress->setFormat(tr("Fitting… %p%"));
  m_cancel = new QPushButton(tr("Cancel fit"), left);
  methodRow->addWidget(m_compare);
  methodRow->addWidget(m_progress, 1);
  methodRow->addWidget(m_cancel);
  col->addLayout(methodRow);
  setFitProgress(std::nullopt);

  // What a clinician reads first: the ROM in the clinical sense of the side and the four axis
  // angles (left ankles mirrored into the right-ankle convention) against published values.
  m_clinicalLabel = new QLabel(left);
  m_clinicalLabel->setWordWrap(true);
  col->addWidget(m_clinicalLabel);
  m_clinical = makeReadOnlyTable(left, {tr("Quantity"), tr("Value (°)"), tr("± 95 %"),
                                        tr("Reference"), tr("Against the reference")});
  m_clinical->setItemDelegateForColumn(4, new ClinicalBarDelegate(m_clinical));
  // Every column in sight at any width of the pane: the names give way (elided, whole in the
  // tooltip), the numbers and the picture keep their width.
  QHeaderView* clinicalHeader = m_clinical->horizontalHeader();
  clinicalHeader->setStretchLastSection(false);
  clinicalHeader->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int c = 1; c <= 3; ++c)
    clinicalHeader->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  clinicalHeader->setSectionResizeMode(4, QHeaderView::Fixed);
  clinicalHeader->resizeSection(4, 130);
  m_clinical->setTextElideMode(Qt::ElideRight);
  m_clinical->horizontalHeaderItem(4)->setToolTip(
      tr("ROM: bar with its 95 % interval, green line at the normal value. Axis angles: point "
         "with its 95 % interval, green line at the published mean (means only: no normal band "
         "is published)."));
  m_clinical->setObjectName(QStringLiteral("clinicalTable"));
  m_clinical->verticalHeader()->setVisible(false);
  m_clinical->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  col->addWidget(m_clinical);
  m_sources = new QLabel(left);
  m_sources->setObjectName(QStringLiteral("clinicalSources"));
  m_sources->setWordWrap(true);
  col->addWidget(m_sources);
  m_symmetry = new QLabel(left);
  m_symmetry->setObjectName(QStringLiteral("symmetryText"));
  m_symmetry->setWordWrap(true);
  col->addWidget(m_symmetry);

  // The device-frame vectors and Plücker coordinates: for the technically minded, folded away.
  m_technicalToggle = new QToolButton(left);
  m_technicalToggle->setObjectName(QStringLiteral("technicalDetails"));
  m_technicalToggle->setText(tr("Technical details: axes in the device's base frame"));
  m_technicalToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_technicalToggle->setCheckable(true);
  m_technicalToggle->setAutoRaise(true);
  m_technicalToggle->setArrowType(Qt::RightArrow);
  col->addWidget(m_technicalToggle);
  m_technical = new QWidget(left);
  auto* technical = new QVBoxLayout(m_technical);
  technical->setContentsMargins(0, 0, 0, 0);
  auto* axesLabel =
      new QLabel(tr("<b>Axes</b> (base frame, mm; sagittal point on y = 0)"), m_technical);
  technical->addWidget(axesLabel);
  m_axes = makeReadOnlyTable(m_technical, {});
  m_axes->horizontalHeader()->setStretchLastSection(false);
  m_axes->setObjectName(QStringLiteral("axesTable"));
  technical->addWidget(m_axes);
  // The ROM as the fit gives it: in the senses of the fitted axes, which for a left ankle are
  // not the clinical ones (the clinical summary above has those).
  technical->addWidget(new QLabel(
      tr("<b>Range of motion as fitted</b> (in the senses of the fitted axes)"), m_technical));
  m_rom = makeReadOnlyTable(m_technical, {tr("Movement"), tr("Range (°)"), tr("± 95 %")});
  m_rom->setObjectName(QStringLiteral("romTable"));
  technical->addWidget(m_rom);
  col->addWidget(m_technical);
  connect(m_technicalToggle, &QToolButton::toggled, this, &ResultsView::setTechnicalDetailsShown);
  setTechnicalDetailsShown(false);

  m_methodsLabel = new QLabel(left);
  col->addWidget(m_methodsLabel);
  m_methods = makeReadOnlyTable(left, {});
  m_methods->setObjectName(QStringLiteral("methodsTable"));
  m_methods->verticalHeader()->setVisible(false);
  col->addWidget(m_methods);

  m_sidesLabel = new QLabel(tr("<b>Left / right</b>"), left);
  col->addWidget(m_sidesLabel);
  m_sides = makeReadOnlyTable(left, {tr("Quantity"), tr("Left"), tr("Right"), tr("Right − left")});
  m_sides->setObjectName(QStringLiteral("sidesTable"));
  col->addWidget(m_sides);
  col->addStretch(1);
  m_leftScroll->setWidget(left);

  // The chart and the PM surface, one above the other: both stay in sight.
  auto* right = new QSplitter(Qt::Vertical, split);
  auto* chartBox = new QWidget(right);
  auto* chartColumn = new QVBoxLayout(chartBox);
  chartColumn->setContentsMargins(0, 0, 0, 0);
  m_chart = new ManifoldChart(chartBox);
  chartColumn->addWidget(m_chart, 1);
  m_geodesicNote = new QLabel(chartBox);
  m_geodesicNote->setObjectName(QStringLiteral("geodesicExplanation"));
  m_geodesicNote->setWordWrap(true);
  m_geodesicNote->setVisible(false);
  chartColumn->addWidget(m_geodesicNote);
  auto* surfaceBox = new QWidget(right);
  auto* surfaceColumn = new QVBoxLayout(surfaceBox);
  surfaceColumn->setContentsMargins(0, 0, 0, 0);
  surfaceColumn->addWidget(
      new QLabel(tr("<b>PM surface (3D)</b> with the trials on it"), surfaceBox));
  m_surface = new ManifoldSurfaceView(surfaceBox);
  surfaceColumn->addWidget(m_surface, 1);
  right->addWidget(chartBox);
  right->addWidget(surfaceBox);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);
  right->setSizes({430, 290});
  split->addWidget(m_leftScroll);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  // The tables' column a little wider than the chart's: the method comparison's four columns
  // fit it at 1280 px with the patients dock open.
  split->setSizes({560, 450});

  connect(m_compare, &QPushButton::clicked, this, [this] {
    const QString current = m_result ? m_result->method : QStringLiteral("poe");
    emit compareMethodRequested(current == QLatin1String("circles") ? QStringLiteral("poe")
                                                                    : QStringLiteral("circles"));
  });
  connect(m_chart, &ManifoldChart::geodesicChanged, this, [this] {
    const QString text = m_chart->geodesicExplanation();
    m_geodesicNote->setText(text);
    m_geodesicNote->setVisible(!text.isEmpty());
  });
  connect(m_cancel, &QPushButton::clicked, this, &ResultsView::cancelFitRequested);
  connect(m_history, &QComboBox::activated, this, [this](int index) {
    const qint64 id = m_history->itemData(index).toLongLong();
    if (id != 0 && (!m_result || m_result->resultId != id)) emit historyResultRequested(id);
  });
  clear();
}

namespace {

QString provenance(const QDateTime& computedAt, const QString& version) {
  const QString when =
      computedAt.isValid() ? formatLocalDateTime(computedAt) : ResultsView::tr("an unknown date");
  return ResultsView::tr("computed %1 by %2")
      .arg(when, version.isEmpty() ? ResultsView::tr("an unknown version")
                                   : QStringLiteral("Turmell ") + version);
}

}  // namespace

QString ResultsView::provenanceText() const {
  if (!m_result || m_result->resultId == 0) return {};
  return provenance(m_result->computedAt, m_result->softwareVersion);
}

QString ResultsView::geodesicExplanation() const {
  return m_geodesicNote->isVisibleTo(this) ? m_geodesicNote->text() : QString();
}

bool ResultsView::showsOtherSide() const { return m_sides->isVisibleTo(this); }

void ResultsView::setHistory(const std::vector<ResultHistoryEntry>& entries, qint64 shownResultId) {
  m_history->clear();
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    m_history->addItem(QStringLiteral("%1 · %2").arg(
                           provenance(it->computedAt, it->softwareVersion), methodName(it->method)),
                       it->resultId);
    if (it->resultId == shownResultId) m_history->setCurrentIndex(m_history->count() - 1);
  }
  m_history->setEnabled(entries.size() > 1);
}

void ResultsView::clear() {
  m_result.reset();
  m_otherMethod.reset();
  m_provenance->clear();
  m_history->clear();
  m_history->setEnabled(false);
  m_chart->setData({});
  m_chart->clearPicks();
  m_surface->setData({});
  m_summary->setText(tr("No results yet: capture the trials, then analyse the session (F5)."));
  m_axes->setRowCount(0);
  m_rom->setRowCount(0);
  fillClinical();
  m_sides->setRowCount(0);
  m_sides->setVisible(false);
  m_sidesLabel->setVisible(false);
  fillMethods();
  m_compare->setEnabled(false);
}

void ResultsView::setFitProgress(std::optional<double> fraction) {
  m_progress->setVisible(fraction.has_value());
  m_cancel->setVisible(fraction.has_value());
  if (fraction) m_progress->setValue(static_cast<int>(*fraction * 100.0 + 0.5));
}

void ResultsView::setResult(const AnalysisResult& result) {
  m_result = result;
  QString text = tr("Method: %1 · RMS residual %2 mm")
                     .arg(methodName(result.method), formatNumber(result.rms_mm, 2));
  if (!result.tc.identifiable || !result.st.identifiable) {
    text += QStringLiteral("<br><span style='color:#c62828'><b>") +
            tr("An axis is not identifiable from these trials: its numbers are not reliable. "
               "Capture trials with a larger range.") +
            QStringLiteral("</b></span>");
  }
  m_summary->setText(text);
  m_provenance->setText(provenanceText());
  m_compare->setEnabled(true);
  m_compare->setText(result.method == QLatin1String("circles")
                         ? tr("Compare with the &PoE fit")
                         : tr("Compare with the &circle method"));
  fillAxes();
  fillMethods();
  fillRom();
  fillClinical();
}

bool ResultsView::technicalDetailsShown() const { return m_technicalToggle->isChecked(); }

void ResultsView::setTechnicalDetailsShown(bool shown) {
  m_technicalToggle->setChecked(shown);
  m_technicalToggle->setArrowType(shown ? Qt::DownArrow : Qt::RightArrow);
  m_technical->setVisible(shown);
}

QString ResultsView::symmetryText() const { return m_symmetry->text(); }

void ResultsView::fillClinical() {
  m_clinical->setRowCount(0);
  m_symmetry->clear();
  m_symmetry->setVisible(false);
  m_sources->clear();
  m_sources->setVisible(false);
  const bool show = m_result && m_result->clinical && !m_result->clinical->lines.empty();
  m_clinical->setVisible(show);
  m_clinicalLabel->setVisible(show);
  if (!show) return;
  const ClinicalView& c = *m_result->clinical;
  const QString side = c.side == Side::Left    ? tr("left ankle")
                       : c.side == Side::Right ? tr("right ankle")
                                               : QString();
  m_clinicalLabel->setText(
      tr("<b>Clinical summary</b> — %1; axis angles in the right-ankle convention%2, device frame")
          .arg(side, c.side == Side::Left ? tr(" (this left ankle mirrored)") : QString()));
  bool romHeading = false, angleHeading = false;
  QStringList sources;
  for (const ClinicalLine& l : c.lines) {
    if ((l.rangeOfMotion && !romHeading) || (!l.rangeOfMotion && !angleHeading)) {
      const int row = m_clinical->rowCount();
      m_clinical->insertRow(row);
      auto* heading = readOnlyItem(l.rangeOfMotion ? tr("Range of motion") : tr("Axis angles"));
      QFont f = heading->font();
      f.setBold(true);
      heading->setFont(f);
      m_clinical->setItem(row, 0, heading);
      (l.rangeOfMotion ? romHeading : angleHeading) = true;
    }
    const int row = m_clinical->rowCount();
    m_clinical->insertRow(row);
    const QString name = l.name.isEmpty() ? clinicalName(l.key) : l.name;
    QTableWidgetItem* nameItem = readOnlyItem(QStringLiteral("  ") + name);
    nameItem->setToolTip(name);
    m_clinical->setItem(row, 0, nameItem);
    m_clinical->setItem(row, 1,
                        readOnlyItem(l.value_deg ? formatNumber(*l.value_deg, 1) : tr("—")));
    m_clinical->setItem(row, 2, readOnlyItem(l.ci95_deg ? formatNumber(*l.ci95_deg, 1) : tr("—")));
    QString reference = tr("—");
    if (l.reference_deg) {
      reference = formatNumber(*l.reference_deg, 0) + QStringLiteral("°");
      // ROM as a share of the normal value, as the report prints it.
      if (l.rangeOfMotion && l.value_deg && *l.reference_deg > 0.0)
        reference +=
            QStringLiteral(" (%1 %)").arg(formatNumber(100.0 * *l.value_deg / *l.reference_deg, 0));
    }
    QTableWidgetItem* ref = readOnlyItem(reference);
    ref->setToolTip(l.referenceSource);
    m_clinical->setItem(row, 3, ref);
    QTableWidgetItem* bar = readOnlyItem(QString());
    bar->setData(ClinicalBarDelegate::RangeOfMotionRole, l.rangeOfMotion);
    if (l.value_deg) bar->setData(ClinicalBarDelegate::ValueRole, *l.value_deg);
    if (l.ci95_deg) bar->setData(ClinicalBarDelegate::Ci95Role, *l.ci95_deg);
    if (l.reference_deg) bar->setData(ClinicalBarDelegate::ReferenceRole, *l.reference_deg);
    bar->setToolTip(ref->toolTip());
    m_clinical->setItem(row, 4, bar);
    if (!l.referenceSource.isEmpty() && !sources.contains(l.referenceSource))
      sources << l.referenceSource;
  }
  fitTableHeight(m_clinical);
  if (!sources.isEmpty()) {
    m_sources->setText(QStringLiteral("<small>%1 %2</small>")
                           .arg(tr("References:"), sources.join(QStringLiteral("; "))));
    m_sources->setVisible(true);
  }
  if (!c.symmetry.empty() && c.involved != Side::Unknown) {
    QStringList parts;
    for (const SymmetryLine& l : c.symmetry) {
      QString part = QStringLiteral("%1 %2 %").arg(clinicalName(l.name).toLower(),
                                                   formatNumber(l.lsi_percent, 0));
      if (l.ci95_percent) part += QStringLiteral(" ± %1").arg(formatNumber(*l.ci95_percent, 0));
      if (l.belowThreshold) part = QStringLiteral("<b style='color:#c62828'>%1</b>").arg(part);
      parts << part;
    }
    m_symmetry->setText(
        tr("<b>Limb symmetry index</b> (involved %1 / uninvolved × 100; %2 % is the usual "
           "return-to-sport threshold, set for the knee): %3")
            .arg(c.involved == Side::Left ? tr("left") : tr("right"),
                 formatNumber(c.lsiThreshold_percent, 0), parts.join(QStringLiteral(" · "))));
    m_symmetry->setVisible(true);
  }
}

void ResultsView::setComparisonMethodResult(const std::optional<AnalysisResult>& other) {
  m_otherMethod = other;
  fillMethods();
  if (m_otherMethod && m_methods->isVisibleTo(this)) {
    m_leftScroll->widget()->layout()->activate();
    m_leftScroll->ensureWidgetVisible(m_methods, 0, 0);
  }
}

void ResultsView::fillAxes() {
  // One column per axis, one row per quantity: two columns of numbers fit the window's width
  // better than six (the other method's axes go to the method comparison below).
  m_axes->clear();
  m_axes->setRowCount(0);
  m_axes->setColumnCount(0);
  if (!m_result) return;
  struct Column {
    QString name;
    const AxisResult* axis;
  };
  const std::vector<Column> columns = {{tr("TC"), &m_result->tc}, {tr("ST"), &m_result->st}};
  const QStringList rows = {tr("Direction"),          tr("Sagittal point (mm)"),
                            tr("± direction (95 %)"), tr("± point (95 %)"),
                            tr("Identifiable"),       tr("Plücker moment (mm)")};
  m_axes->setRowCount(static_cast<int>(rows.size()));
  m_axes->setColumnCount(static_cast<int>(columns.size()));
  m_axes->setVerticalHeaderLabels(rows);
  if (QTableWidgetItem* h = m_axes->verticalHeaderItem(5))
    h->setToolTip(tr("m = p × ω: with the direction ω, the axis's Plücker coordinates (ω : m)"));
  for (int c = 0; c < static_cast<int>(columns.size()); ++c) {
    const AxisResult& a = *columns[std::size_t(c)].axis;
    m_axes->setHorizontalHeaderItem(c, readOnlyItem(columns[std::size_t(c)].name));
    m_axes->setItem(0, c, readOnlyItem(formatVector(a.direction, 3)));
    m_axes->setItem(1, c, readOnlyItem(formatVector(a.sagittalPoint_mm, 1)));
    m_axes->setItem(2, c, readOnlyItem(tr("%1°").arg(formatNumber(a.directionCi95_deg, 1))));
    m_axes->setItem(3, c, readOnlyItem(tr("%1 mm").arg(formatNumber(a.pointCi95_mm, 1))));
    auto* ident = readOnlyItem(a.identifiable ? tr("yes") : tr("NO — not reliable"));
    if (!a.identifiable) {
      ident->setToolTip(a.reason);
      ident->setForeground(QColor(0xc6, 0x28, 0x28));
      QFont f = ident->font();
      f.setBold(true);
      ident->setFont(f);
    }
    m_axes->setItem(4, c, ident);
    // The Plücker coordinates are (ω : m) with ω the direction above; the moment alone keeps
    // the column as narrow as the others (the report prints them the same way).
    m_axes->setItem(5, c, readOnlyItem(formatVector(a.plucker.tail<3>(), 1)));
  }
  m_axes->resizeColumnsToContents();
  fitTableHeight(m_axes);
}

void ResultsView::fillMethods() {
  // The shown result against the other method's, a row per quantity, with the difference:
  // the angle between the two axes, the distance between their sagittal points, otherwise the
  // other method's value minus the shown one.
  m_methods->clear();
  m_methods->setRowCount(0);
  const bool show = m_result.has_value() && m_otherMethod.has_value();
  m_methods->setVisible(show);
  m_methodsLabel->setVisible(show);
  if (!show) return;
  const AnalysisResult& a = *m_result;
  const AnalysisResult& b = *m_otherMethod;
  m_methodsLabel->setText(
      QStringLiteral("<b>%1</b>")
          .arg(tr("%1 against the %2").arg(methodName(a.method), methodName(b.method))));
  m_methods->setColumnCount(4);
  m_methods->setHorizontalHeaderLabels(
      {tr("Quantity"), methodName(a.method), methodName(b.method), tr("Difference")});
  if (QTableWidgetItem* h = m_methods->horizontalHeaderItem(3))
    h->setToolTip(tr("Directions: the angle between the two axes. Sagittal points: the distance "
                     "between them. Otherwise %1 minus %2.")
                      .arg(methodName(b.method), methodName(a.method)));
  auto addRow = [&](const QString& name, const QString& first, const QString& second,
                    const QString& difference) {
    const int row = m_methods->rowCount();
    m_methods->insertRow(row);
    m_methods->setItem(row, 0, readOnlyItem(name));
    m_methods->setItem(row, 1, readOnlyItem(first));
    m_methods->setItem(row, 2, readOnlyItem(second));
    auto* d = readOnlyItem(difference);
    d->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_methods->setItem(row, 3, d);
  };
  auto axisRows = [&](const QString& axis, const AxisResult& x, const AxisResult& y) {
    // An axis is a line: ω and −ω are the same axis.
    const double cosine =
        std::clamp(std::abs(x.direction.normalized().dot(y.direction.normalized())), 0.0, 1.0);
    addRow(tr("%1 direction").arg(axis), formatVector(x.direction, 3), formatVector(y.direction, 3),
           tr("%1°").arg(formatNumber(std::acos(cosine) * 180.0 / M_PI, 1)));
    addRow(tr("%1 point (mm)").arg(axis), formatVector(x.sagittalPoint_mm, 1),
           formatVector(y.sagittalPoint_mm, 1),
           tr("%1 mm").arg(formatNumber((x.sagittalPoint_mm - y.sagittalPoint_mm).norm(), 1)));
    addRow(tr("%1 identifiable").arg(axis), x.identifiable ? tr("yes") : tr("NO — not reliable"),
           y.identifiable ? tr("yes") : tr("NO — not reliable"), tr("—"));
  };
  axisRows(tr("TC"), a.tc, b.tc);
  axisRows(tr("ST"), a.st, b.st);
  auto scalarRow = [&](const QString& name, double x, double y, int decimals) {
    addRow(name, formatNumber(x, decimals), formatNumber(y, decimals),
           std::isfinite(x) && std::isfinite(y) ? formatNumber(y - x, decimals) : tr("—"));
  };
  scalarRow(tr("RMS residual (mm)"), a.rms_mm, b.rms_mm, 2);
  scalarRow(tr("Dorsiflexion (°)"), a.rom.dorsiflexion_deg, b.rom.dorsiflexion_deg, 1);
  scalarRow(tr("Plantarflexion (°)"), a.rom.plantarflexion_deg, b.rom.plantarflexion_deg, 1);
  scalarRow(tr("Inversion (°)"), a.rom.inversion_deg, b.rom.inversion_deg, 1);
  scalarRow(tr("Eversion (°)"), a.rom.eversion_deg, b.rom.eversion_deg, 1);
  m_methods->resizeColumnsToContents();
  fitTableHeight(m_methods);
}

void ResultsView::fillRom() {
  m_rom->setRowCount(0);
  if (!m_result) return;
  const RomResult& r = m_result->rom;
  const std::pair<QString, double> rows[] = {{tr("Dorsiflexion"), r.dorsiflexion_deg},
                                             {tr("Plantarflexion"), r.plantarflexion_deg},
                                             {tr("Inversion"), r.inversion_deg},
                                             {tr("Eversion"), r.eversion_deg}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& [name, value] = rows[i];
    const int row = m_rom->rowCount();
    m_rom->insertRow(row);
    m_rom->setItem(row, 0, readOnlyItem(name));
    // The fit withholds (NaN) the ROM about an axis that is not identifiable.
    m_rom->setItem(row, 1, readOnlyItem(std::isfinite(value) ? formatNumber(value, 1) : tr("—")));
    const auto& ci = r.ci95_deg[i];
    m_rom->setItem(row, 2, readOnlyItem(ci ? formatNumber(*ci, 1) : tr("—")));
  }
  m_rom->verticalHeader()->setVisible(false);
  m_rom->resizeColumnsToContents();
  fitTableHeight(m_rom);
}

void ResultsView::setOtherSide(Side thisSide, const std::optional<AnalysisResult>& other) {
  m_sides->setRowCount(0);
  const bool show = other.has_value() && m_result.has_value() && thisSide != Side::Unknown;
  m_sides->setVisible(show);
  m_sidesLabel->setVisible(show);
  if (!show) return;
  const AnalysisResult& left = thisSide == Side::Left ? *m_result : *other;
  const AnalysisResult& right = thisSide == Side::Left ? *other : *m_result;
  auto addRow = [&](const QString& name, double a, double b, int decimals) {
    const int row = m_sides->rowCount();
    m_sides->insertRow(row);
    m_sides->setItem(row, 0, readOnlyItem(name));
    auto text = [&](double v) { return std::isfinite(v) ? formatNumber(v, decimals) : tr("—"); };
    m_sides->setItem(row, 1, readOnlyItem(text(a)));
    m_sides->setItem(row, 2, readOnlyItem(text(b)));
    m_sides->setItem(row, 3, readOnlyItem(text(b - a)));
  };
  if (left.clinical && right.clinical &&
      left.clinical->lines.size() == right.clinical->lines.size()) {
    // As a clinician compares them: ROM in each side's clinical sense and the axis angles with
    // the left ankle mirrored (a left ankle that mirrors the right one differs by nothing).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < left.clinical->lines.size(); ++i) {
      const ClinicalLine& a = left.clinical->lines[i];
      const ClinicalLine& b = right.clinical->lines[i];
      addRow(clinicalName(a.key) + QStringLiteral(" (°)"), a.value_deg.value_or(nan),
             b.value_deg.value_or(nan), 1);
    }
    m_sides->verticalHeader()->setVisible(false);
    m_sides->resizeColumnsToContents();
    fitTableHeight(m_sides);
    return;
  }
  addRow(tr("Dorsiflexion (°)"), left.rom.dorsiflexion_deg, right.rom.dorsiflexion_deg, 1);
  addRow(tr("Plantarflexion (°)"), left.rom.plantarflexion_deg, right.rom.plantarflexion_deg, 1);
  addRow(tr("Inversion (°)"), left.rom.inversion_deg, right.rom.inversion_deg, 1);
  addRow(tr("Eversion (°)"), left.rom.eversion_deg, right.rom.eversion_deg, 1);
  // Axis inclinations in the sagittal plane: the z component of each direction (mirror-free).
  addRow(tr("TC direction z"), left.tc.direction.z(), right.tc.direction.z(), 3);
  addRow(tr("ST direction z"), left.st.direction.z(), right.st.direction.z(), 3);
  m_sides->verticalHeader()->setVisible(false);
  m_sides->resizeColumnsToContents();
  fitTableHeight(m_sides);
}

}  // namespace turmell::ui
