#pragma once

#include <QStringList>
#include <QTimer>
#include <QWidget>
#include <deque>
#include <vector>

#include "turmell/ui/ViewState.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace turmell::ui {

// Rolling plots of the live stream: the seven wire lengths (mm), and the relative IMU
// acceleration with its jerk, the trigger threshold and the detected trial start/stop marks.
// addSample() may be called at the stream rate; the charts are redrawn every
// kRefreshInterval_ms with at most kMaxPointsPerSeries points per series.
class LivePlots : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kRefreshInterval_ms = 100;
  static constexpr int kMaxPointsPerSeries = 600;

  explicit LivePlots(QWidget* parent = nullptr);

  void setWireIds(const QStringList& ids);
  void setWindow(double seconds);
  double window() const { return m_window_s; }
  void setJerkThreshold(double threshold);
  double jerkThreshold() const { return m_threshold; }

  void addSample(const LiveSample& sample);
  // A trial start (true) or stop (false) detected at time_s.
  void addTrialMark(double time_s, bool start);
  void clear();

  // Samples inside the rolling window (older ones are dropped).
  int bufferedSamples() const { return static_cast<int>(m_samples.size()); }
  int trialMarks() const { return static_cast<int>(m_marks.size()); }
  QChart* lengthsChart() const { return m_lengthsChart; }
  QChart* triggerChart() const { return m_triggerChart; }

  // Redraws now (tests; the timer does this otherwise).
  void refresh();

 private:
  struct Mark {
    double time_s;
    bool start;
  };

  double m_window_s = 10.0;
  double m_threshold = 0.5;
  std::deque<LiveSample> m_samples;
  std::deque<Mark> m_marks;
  bool m_dirty = false;
  QTimer m_timer;

  QChart* m_lengthsChart = nullptr;
  QChart* m_triggerChart = nullptr;
  std::vector<QLineSeries*> m_lengthSeries;
  QLineSeries* m_accelerationSeries = nullptr;
  QLineSeries* m_jerkSeries = nullptr;
  QLineSeries* m_thresholdSeries = nullptr;
  std::vector<QLineSeries*> m_markSeries;
  QValueAxis* m_lengthsX = nullptr;
  QValueAxis* m_lengthsY = nullptr;
  QValueAxis* m_triggerX = nullptr;
  QValueAxis* m_triggerY = nullptr;
};

}  // namespace turmell::ui
