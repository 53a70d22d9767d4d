#pragma once

#include <QWidget>
#include <vector>

#include "turmell/ui/ViewState.h"

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;
QT_END_NAMESPACE

namespace turmell::ui {

class ProgressChart;

// One patient's results over visits (docs/gui.md "Progress"): a chart per ROM value and axis
// angle with each side's visits against their date and 95 % interval bars, the changes between
// visits flagged when beyond measurement error, left against right on the days both ankles were
// measured, and the progress report of one side. It shows a ProgressViewState and computes
// nothing itself.
class ProgressView : public QWidget {
  Q_OBJECT

 public:
  explicit ProgressView(QWidget* parent = nullptr);

  void setProgress(const ProgressViewState& state);
  const ProgressViewState& progress() const { return m_state; }
  // The side whose changes the table lists and whose progress report is offered.
  Side chosenSide() const;
  void setChosenSide(Side side);
  // The charts, in the order of the state's series (tests read what they show).
  const std::vector<ProgressChart*>& charts() const { return m_charts; }

 signals:
  // "Progress report…": the PDF of every visit of `side`.
  void progressReportRequested(turmell::ui::Side side);

 private:
  void showChanges();
  void showSymmetry();

  ProgressViewState m_state;
  QLabel* m_title = nullptr;
  QLabel* m_summary = nullptr;
  QLabel* m_legend = nullptr;
  std::vector<ProgressChart*> m_charts;
  QWidget* m_chartGrid = nullptr;
  QComboBox* m_side = nullptr;
  QTableWidget* m_changes = nullptr;
  QLabel* m_changesNote = nullptr;
  QLabel* m_symmetryHeading = nullptr;
  QTableWidget* m_symmetry = nullptr;
  QPushButton* m_report = nullptr;
};

// One quantity's visits of both sides against the visit date, with 95 % interval bars, the
// reference value as a dashed line, and a ring around each visit whose change since the previous
// visit of its side is beyond measurement error. The tooltip names the visit under the mouse.
class ProgressChart : public QWidget {
  Q_OBJECT

 public:
  explicit ProgressChart(QWidget* parent = nullptr);

  void setSeries(const ProgressSeries& series, const QString& title);
  const ProgressSeries& series() const { return m_series; }
  // The value range shown on the y axis (degrees), after the visits and the reference.
  double yMin() const { return m_yMin; }
  double yMax() const { return m_yMax; }
  // Where a visit is drawn, widget coordinates; none when it has no value.
  std::optional<QPointF> pointOf(Side side, std::size_t visit) const;

  QSize sizeHint() const override { return {260, 205}; }
  QSize minimumSizeHint() const override { return {180, 150}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  QRectF titleRect() const;
  QRectF plotRect() const;
  double xOf(const QDateTime& date) const;
  double yOf(double value_deg) const;

  ProgressSeries m_series;
  QString m_title;
  double m_yMin = 0.0;
  double m_yMax = 1.0;
  qint64 m_tMin = 0;  // ms since epoch, the x axis' span
  qint64 m_tMax = 1;
};

}  // namespace turmell::ui
