#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QToolButton;
QT_END_NAMESPACE

namespace turmell::ui {

class PlatformView;
class LivePlots;

// The Live view: the 3D platform view with its camera presets and legend beside the rolling
// plots of wire lengths and trigger signals.
class LiveView : public QWidget {
  Q_OBJECT

 public:
  explicit LiveView(QWidget* parent = nullptr);

  PlatformView* platformView() const { return m_platform; }
  LivePlots* plots() const { return m_plots; }

 private:
  PlatformView* m_platform = nullptr;
  LivePlots* m_plots = nullptr;
};

}  // namespace turmell::ui
