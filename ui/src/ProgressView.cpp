#include "turmell/ui/ProgressView.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QHelpEvent>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ReadOnlyTable.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/ResultsView.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::ui {

namespace {

// The sides' colours, as the banner's side chip.
const QColor kRightColour(0x6a, 0x1b, 0x9a);
const QColor kLeftColour(0x15, 0x65, 0xc0);
const QColor kFlagColour(0xc6, 0x28, 0x28);
constexpr double kPointRadius = 3.5;
constexpr double kFlagRadius = 7.0;
constexpr double kSideOffset_px = 4.0;  // left and right of the same day side by side

const std::vector<ProgressPoint>& pointsOf(const ProgressSeries& s, Side side) {
  return side == Side::Left ? s.left : s.right;
}

QString number(std::optional<double> v, int decimals = 1) {
  return v ? formatNumber(*v, decimals) : QStringLiteral("—");
}

QString localDate(const QDateTime& when) { return formatDate(when.toLocalTime().date()); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// ProgressChart

ProgressChart::ProgressChart(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void ProgressChart::setSeries(const ProgressSeries& series, const QString& title) {
  m_series = series;
  m_title = title;
  // The y range holds every interval and the reference, with a margin; at least 4° tall so that
  // a steady value does not look like a jump.
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  qint64 tLo = std::numeric_limits<qint64>::max();
  qint64 tHi = std::numeric_limits<qint64>::min();
  for (const Side side : {Side::Right, Side::Left}) {
    for (const ProgressPoint& p : pointsOf(series, side)) {
      if (p.date.isValid()) {
        tLo = std::min(tLo, p.date.toMSecsSinceEpoch());
        tHi = std::max(tHi, p.date.toMSecsSinceEpoch());
      }
      if (!p.value_deg) continue;
      const double ci = p.ci95_deg.value_or(0.0);
      lo = std::min(lo, *p.value_deg - ci);
      hi = std::max(hi, *p.value_deg + ci);
    }
  }
  if (series.reference_deg) {
    lo = std::min(lo, *series.reference_deg);
    hi = std::max(hi, *series.reference_deg);
  }
  if (!std::isfinite(lo)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi - lo < 4.0) {
    const double mid = 0.5 * (hi + lo);
    lo = mid - 2.0;
    hi = mid + 2.0;
  }
  const double step = niceTickStep(hi - lo, 4);
  m_yMin = std::floor(lo / step) * step;
  m_yMax = std::ceil(hi / step) * step;
  if (tLo > tHi) {
    tLo = 0;
    tHi = 1;
  }
  // A day either side, so the first and last visits are not on the frame.
  constexpr qint64 kDay_ms = 24LL * 3600 * 1000;
  const qint64 pad = std::max<qint64>(kDay_ms, (tHi - tLo) / 12);
  m_tMin = tLo - pad;
  m_tMax = tHi + pad;
  update();
}

QRectF ProgressChart::titleRect() const {
  QFont bold = font();
  bold.setBold(true);
  const QFontMetrics fm(bold);
  // A long clinical name wraps onto a second line rather than being cut.
  const QRect needed = fm.boundingRect(QRect(0, 0, std::max(40, width() - 8), 4 * fm.height()),
                                       Qt::AlignHCenter | Qt::TextWordWrap, m_title);
  return QRectF(4, 2, std::max(40, width() - 8), std::min(needed.height(), 2 * fm.height()));
}

QRectF ProgressChart::plotRect() const {
  const QFontMetrics fm(font());
  const double left = fm.horizontalAdvance(QStringLiteral("-888")) + 8.0;
  const double top = titleRect().bottom() + 6.0;
  const double bottom = fm.height() + 6.0;
  return QRectF(left, top, std::max(10.0, width() - left - 8.0),
                std::max(10.0, height() - top - bottom));
}

double ProgressChart::xOf(const QDateTime& date) const {
  const QRectF r = plotRect();
  const double f = static_cast<double>(date.toMSecsSinceEpoch() - m_tMin) /
                   static_cast<double>(std::max<qint64>(1, m_tMax - m_tMin));
  return r.left() + f * r.width();
}

double ProgressChart::yOf(double value_deg) const {
  const QRectF r = plotRect();
  return r.bottom() - (value_deg - m_yMin) / (m_yMax - m_yMin) * r.height();
}

std::optional<QPointF> ProgressChart::pointOf(Side side, std::size_t visit) const {
  const std::vector<ProgressPoint>& points = pointsOf(m_series, side);
  if (visit >= points.size() || !points[visit].value_deg || !points[visit].date.isValid())
    return std::nullopt;
  const double offset = side == Side::Left ? -kSideOffset_px : kSideOffset_px;
  return QPointF(xOf(points[visit].date) + offset, yOf(*points[visit].value_deg));
}

void ProgressChart::paintEvent(QPaintEvent* /*event*/) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QRectF r = plotRect();
  const QFontMetrics fm(font());
  const QColor ink = palette().color(QPalette::Text);
  QColor faint = ink;
  faint.setAlpha(40);

  p.setPen(ink);
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(titleRect(), Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, m_title);
  p.setFont(font());

  // Horizontal grid and y ticks (degrees).
  const double step = niceTickStep(m_yMax - m_yMin, 4);
  for (double v = m_yMin; v <= m_yMax + 1e-9; v += step) {
    const double y = yOf(v);
    p.setPen(QPen(faint, 1));
    p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
    p.setPen(ink);
    p.drawText(QRectF(0, y - fm.height() / 2.0, r.left() - 4, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, formatNumber(v, tickDecimals(step)) + u'°');
  }
  p.setPen(QPen(ink, 1));
  p.drawRect(r);

  // The visits' dates under the axis: first and last (and the middle ones when there is room).
  std::vector<QDateTime> dates;
  for (const Side side : {Side::Right, Side::Left})
    for (const ProgressPoint& pt : pointsOf(m_series, side))
      if (pt.date.isValid()) dates.push_back(pt.date);
  std::sort(dates.begin(), dates.end());
  double lastRight = -1e9;
  for (const QDateTime& d : dates) {
    const QString label = QLocale().toString(d.toLocalTime().date(), QStringLiteral("d MMM"));
    const double w = fm.horizontalAdvance(label);
    const double x = xOf(d);
    if (x - w / 2.0 < lastRight + 6.0) continue;
    p.drawLine(QPointF(x, r.bottom()), QPointF(x, r.bottom() + 3));
    p.drawText(QRectF(x - w / 2.0, r.bottom() + 3, w, fm.height()), Qt::AlignCenter, label);
    lastRight = x + w / 2.0;
  }

  // The reference value.
  if (m_series.reference_deg) {
    QPen dash(QColor(0x55, 0x60, 0x6a), 1, Qt::DashLine);
    p.setPen(dash);
    const double y = yOf(*m_series.reference_deg);
    p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
  }

  p.setClipRect(r.adjusted(-kFlagRadius, -kFlagRadius, kFlagRadius, kFlagRadius));
  for (const Side side : {Side::Right, Side::Left}) {
    const QColor colour = side == Side::Left ? kLeftColour : kRightColour;
    const std::vector<ProgressPoint>& points = pointsOf(m_series, side);
    // The line through the side's visits, then the interval bars and points on it.
    QPainterPath path;
    bool started = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto at = pointOf(side, i);
      if (!at) continue;
      if (started) {
        path.lineTo(*at);
      } else {
        path.moveTo(*at);
        started = true;
      }
    }
    QColor line = colour;
    line.setAlpha(110);
    p.setPen(QPen(line, 1.2));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto at = pointOf(side, i);
      if (!at) continue;
      const ProgressPoint& pt = points[i];
      p.setPen(QPen(colour, 1.3));
      if (pt.ci95_deg) {
        const double y0 = yOf(*pt.value_deg - *pt.ci95_deg);
        const double y1 = yOf(*pt.value_deg + *pt.ci95_deg);
        p.drawLine(QPointF(at->x(), y0), QPointF(at->x(), y1));
        p.drawLine(QPointF(at->x() - 3, y0), QPointF(at->x() + 3, y0));
        p.drawLine(QPointF(at->x() - 3, y1), QPointF(at->x() + 3, y1));
      }
      p.setBrush(colour);
      p.drawEllipse(*at, kPointRadius, kPointRadius);
      if (pt.beyondPrevious.value_or(false)) {
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(kFlagColour, 1.6));
        p.drawEllipse(*at, kFlagRadius, kFlagRadius);
      }
    }
  }
}

bool ProgressChart::event(QEvent* event) {
  if (event->type() != QEvent::ToolTip) return QWidget::event(event);
  const auto* help = static_cast<QHelpEvent*>(event);
  double best = 10.0;  // px
  QString text;
  for (const Side side : {Side::Right, Side::Left}) {
    const std::vector<ProgressPoint>& points = pointsOf(m_series, side);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto at = pointOf(side, i);
      if (!at) continue;
      const double d = std::hypot(at->x() - help->pos().x(), at->y() - help->pos().y());
      if (d >= best) continue;
      best = d;
      const ProgressPoint& pt = points[i];
      text = tr("%1, %2: %3° ± %4°")
                 .arg(StatusBanner::sideName(side).toLower(), localDate(pt.date),
                      number(pt.value_deg), number(pt.ci95_deg));
      if (pt.beyondPrevious.value_or(false))
        text += QLatin1Char('\n') + tr("changed beyond measurement error since the previous visit");
    }
  }
  if (text.isEmpty()) {
    QToolTip::hideText();
    event->ignore();
  } else {
    QToolTip::showText(help->globalPos(), text, this);
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// ProgressView

ProgressView::ProgressView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("ProgressView"));
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setFrameShape(QFrame::NoFrame);
  outer->addWidget(scroll);
  auto* content = new QWidget;
  auto* col = new QVBoxLayout(content);
  col->setContentsMargins(4, 0, 4, 0);

  m_title = new QLabel(content);
  m_title->setObjectName(QStringLiteral("progressTitle"));
  QFont big = m_title->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.15);
  m_title->setFont(big);
  col->addWidget(m_title);
  m_summary = new QLabel(content);
  m_summary->setObjectName(QStringLiteral("progressSummary"));
  m_summary->setWordWrap(true);
  col->addWidget(m_summary);
  m_legend = new QLabel(content);
  m_legend->setTextFormat(Qt::RichText);
  m_legend->setWordWrap(true);
  m_legend->setText(
      tr("<span style=\"color:%1\">●</span> right ankle &nbsp; <span style=\"color:%2\">●</span> "
         "left ankle &nbsp; bars: 95 % interval &nbsp; <span style=\"color:%3\">◯</span> changed "
         "beyond measurement error since the previous visit &nbsp; - - - reference value")
          .arg(kRightColour.name(), kLeftColour.name(), kFlagColour.name()));
  col->addWidget(m_legend);

  m_chartGrid = new QWidget(content);
  m_chartGrid->setObjectName(QStringLiteral("progressCharts"));
  auto* grid = new QGridLayout(m_chartGrid);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(6);
  for (int i = 0; i < 8; ++i) {
    auto* chart = new ProgressChart(m_chartGrid);
    grid->addWidget(chart, i / 4, i % 4);
    m_charts.push_back(chart);
  }
  col->addWidget(m_chartGrid);

  auto* changesRow = new QHBoxLayout();
  auto* changesHeading = new QLabel(tr("<b>Changes between visits</b> of the"), content);
  m_side = new QComboBox(content);
  m_side->setObjectName(QStringLiteral("progressSide"));
  m_side->addItem(tr("right ankle"), static_cast<int>(Side::Right));
  m_side->addItem(tr("left ankle"), static_cast<int>(Side::Left));
  changesHeading->setBuddy(m_side);
  m_report = new QPushButton(tr("Progress &report of this side…"), content);
  m_report->setObjectName(QStringLiteral("exportProgressReport"));
  m_report->setToolTip(tr("A PDF with every visit of the chosen side"));
  changesRow->addWidget(changesHeading);
  changesRow->addWidget(m_side);
  changesRow->addStretch(1);
  changesRow->addWidget(m_report);
  col->addLayout(changesRow);
  m_changes = makeReadOnlyTable(content, {tr("Quantity"), tr("From"), tr("To"), tr("Change (°)"),
                                          tr("± 95 %"), tr("Beyond measurement error")});
  m_changes->setObjectName(QStringLiteral("progressChanges"));
  m_changes->verticalHeader()->setVisible(false);
  m_changes->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  col->addWidget(m_changes);
  m_changesNote = new QLabel(content);
  m_changesNote->setObjectName(QStringLiteral("progressRepeatability"));
  m_changesNote->setWordWrap(true);
  col->addWidget(m_changesNote);

  m_symmetryHeading = new QLabel(content);
  m_symmetryHeading->setWordWrap(true);
  col->addWidget(m_symmetryHeading);
  m_symmetry = makeReadOnlyTable(content, {tr("Day"), tr("Quantity"), tr("Left (°)"),
                                           tr("Right (°)"), tr("Left − right (°)"), tr("LSI (%)")});
  m_symmetry->setObjectName(QStringLiteral("progressSymmetry"));
  m_symmetry->verticalHeader()->setVisible(false);
  m_symmetry->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  col->addWidget(m_symmetry);
  col->addStretch(1);
  scroll->setWidget(content);

  connect(m_side, &QComboBox::currentIndexChanged, this, [this] { showChanges(); });
  connect(m_report, &QPushButton::clicked, this,
          [this] { emit progressReportRequested(chosenSide()); });
  setProgress({});
}

Side ProgressView::chosenSide() const { return static_cast<Side>(m_side->currentData().toInt()); }

void ProgressView::setChosenSide(Side side) {
  const int i = m_side->findData(static_cast<int>(side));
  if (i >= 0) m_side->setCurrentIndex(i);
}

void ProgressView::setProgress(const ProgressViewState& state) {
  m_state = state;
  const bool any = state.rightVisits + state.leftVisits > 0;
  if (state.patientId == 0) {
    m_title->setText(tr("Progress"));
    m_summary->setText(tr("Choose a patient to see their results over visits."));
  } else {
    m_title->setText(tr("Progress — %1").arg(state.patient));
    QString s;
    if (!state.error.isEmpty()) {
      s = state.error;
    } else if (!any) {
      s =
          tr("No analysed session of this patient yet: the progress shows once a session has "
             "a stored result.");
    } else {
      s = tr("%n analysed visit(s) of the right ankle", nullptr, state.rightVisits) +
          QStringLiteral(", ") + tr("%n of the left", nullptr, state.leftVisits);
      if (state.involved != Side::Unknown)
        s += QStringLiteral("; ") +
             tr("involved side: %1").arg(StatusBanner::sideName(state.involved).toLower());
      s += QStringLiteral(". ") +
           tr("Each session's newest result counts; left ankles are read in the right-ankle "
              "convention, so the two sides compare directly.");
    }
    m_summary->setText(s);
  }
  m_legend->setVisible(any);
  m_chartGrid->setVisible(any);
  for (std::size_t i = 0; i < m_charts.size(); ++i) {
    if (i < state.series.size()) {
      m_charts[i]->setSeries(state.series[i], ResultsView::clinicalName(state.series[i].key));
      m_charts[i]->setVisible(true);
    } else {
      m_charts[i]->setVisible(false);
    }
  }
  // The side shown first: the involved one, else the one with more visits.
  if (any) {
    if (state.involved != Side::Unknown) {
      setChosenSide(state.involved);
    } else {
      setChosenSide(state.leftVisits > state.rightVisits ? Side::Left : Side::Right);
    }
  }
  m_report->setEnabled(any);
  showChanges();
  showSymmetry();
}

void ProgressView::showChanges() {
  const Side side = chosenSide();
  m_changes->setRowCount(0);
  for (const ProgressChange& c : m_state.changes) {
    if (c.side != side) continue;
    const int row = m_changes->rowCount();
    m_changes->insertRow(row);
    m_changes->setItem(row, 0, readOnlyItem(ResultsView::clinicalName(c.key)));
    m_changes->setItem(
        row, 1,
        readOnlyItem(c.sinceFirst ? tr("%1 (first)").arg(localDate(c.from)) : localDate(c.from)));
    m_changes->setItem(row, 2, readOnlyItem(localDate(c.to)));
    m_changes->setItem(row, 3,
                       readOnlyItem((c.delta_deg > 0.05 ? QStringLiteral("+") : QString()) +
                                    formatNumber(c.delta_deg, 1)));
    m_changes->setItem(row, 4, readOnlyItem(number(c.ci95_deg)));
    const QString verdict = c.beyondError ? (*c.beyondError ? tr("yes") : tr("no"))
                            : !c.ci95_deg ? tr("not known (no interval)")
                                          : tr("not judged (no repeatability known)");
    auto* v = readOnlyItem(verdict);
    if (c.beyondError.value_or(false)) {
      QFont f = v->font();
      f.setBold(true);
      v->setFont(f);
      v->setForeground(kFlagColour);
    }
    m_changes->setItem(row, 5, v);
  }
  const int visits = side == Side::Left ? m_state.leftVisits : m_state.rightVisits;
  m_changes->setVisible(m_changes->rowCount() > 0);
  if (m_state.patientId == 0 || m_state.rightVisits + m_state.leftVisits == 0) {
    m_changesNote->clear();
  } else if (visits < 2) {
    m_changesNote->setText(
        tr("The %1 has %n analysed visit(s): changes show from the second visit on.", nullptr,
           visits)
            .arg(StatusBanner::sideName(side).toLower()));
  } else {
    QString note =
        m_state.romRepeatability_deg > 0.0
            ? tr("A change is beyond measurement error when its 95 % interval excludes zero "
                 "with a between-visit repeatability of %1° (σ per visit) added for the ROM "
                 "values. That figure is borrowed from goniometry (Konor et al. 2012): the "
                 "Turmell-Meter has no test-retest study of its own yet.")
                  .arg(formatNumber(m_state.romRepeatability_deg, 1))
            : tr("A change is beyond measurement error when its 95 % interval excludes zero; no "
                 "between-visit repeatability is added.");
    if (!m_state.angleRepeatabilityKnown)
      note += QLatin1Char(' ') +
              tr("For the axis angles no between-visit repeatability is known: their intervals "
                 "hold the fits' own uncertainty only, and are not flagged.");
    m_changesNote->setText(note);
  }
  m_changes->resizeColumnsToContents();
  fitTableHeight(m_changes);
}

void ProgressView::showSymmetry() {
  m_symmetry->setRowCount(0);
  for (const ProgressSymmetry& s : m_state.symmetry) {
    const int row = m_symmetry->rowCount();
    m_symmetry->insertRow(row);
    m_symmetry->setItem(row, 0, readOnlyItem(formatDate(s.date)));
    m_symmetry->setItem(row, 1, readOnlyItem(ResultsView::clinicalName(s.key)));
    m_symmetry->setItem(row, 2, readOnlyItem(number(s.left_deg)));
    m_symmetry->setItem(row, 3, readOnlyItem(number(s.right_deg)));
    QString diff = number(s.difference_deg);
    if (s.difference_deg && s.differenceCi95_deg)
      diff += QStringLiteral(" ± ") + formatNumber(*s.differenceCi95_deg, 1);
    m_symmetry->setItem(row, 4, readOnlyItem(diff));
    QString lsi = s.lsi_percent ? formatNumber(*s.lsi_percent, 0) : QStringLiteral("—");
    if (s.lsi_percent && s.lsiCi95_percent)
      lsi += QStringLiteral(" ± ") + formatNumber(*s.lsiCi95_percent, 0);
    auto* l = readOnlyItem(lsi);
    if (s.belowThreshold) l->setForeground(kFlagColour);
    m_symmetry->setItem(row, 5, l);
  }
  const bool any = m_symmetry->rowCount() > 0;
  m_symmetry->setVisible(any);
  m_symmetryHeading->setVisible(m_state.patientId != 0 &&
                                m_state.rightVisits + m_state.leftVisits > 0);
  if (any) {
    m_symmetryHeading->setText(
        m_state.involved != Side::Unknown
            ? tr("<b>Left against right</b> on each day both ankles were measured. LSI: "
                 "involved (%1) / uninvolved × 100; below %2 % is shown in red (the usual "
                 "return-to-sport threshold, set for the knee).")
                  .arg(StatusBanner::sideName(m_state.involved).toLower(),
                       formatNumber(m_state.lsiThreshold_percent, 0))
            : tr("<b>Left against right</b> on each day both ankles were measured. No LSI: "
                 "the patient's record names no involved side."));
  } else {
    m_symmetryHeading->setText(
        tr("<b>Left against right</b>: no day with both ankles measured yet."));
  }
  m_symmetry->resizeColumnsToContents();
  fitTableHeight(m_symmetry);
}

}  // namespace turmell::ui
