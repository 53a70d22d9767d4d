#pragma once

#include <Eigen/Core>
#include <QColor>
#include <QPointF>
#include <QStringList>
#include <QWidget>
#include <array>
#include <vector>

#include "turmell/geometry/OrthographicView.h"
#include "turmell/ui/ViewState.h"

QT_BEGIN_NAMESPACE
class QPainter;
QT_END_NAMESPACE

namespace turmell::ui {

// The PM manifold as a 3D surface over the (θ1, θ2) grid, with its grid lines and the trials'
// PM trajectories on it, coloured by trial kind as in the chart and named in a legend (paper
// §2.5.3, Fig. 37a). The points come from the core's manifold, in
// the base frame, mm.
//
// Drawn with QPainter in an orthographic projection (depth-sorted, shaded quads), not Qt3D: a
// second Qt3D window would start its own OpenGL renderer on the GUI thread the first time the
// Results view is shown, and on software OpenGL that alone blocks the UI for 100–180 ms. A few
// hundred quads need no GPU; the picture also works without OpenGL and in offscreen tests.
//
// Turn it by dragging with the left button or with the arrow keys, zoom with the wheel or
// +/−, reset with a double click or Home.
class ManifoldSurfaceView : public QWidget {
  Q_OBJECT

 public:
  explicit ManifoldSurfaceView(QWidget* parent = nullptr);
  ~ManifoldSurfaceView() override;

  void setData(const ManifoldSurfaceData& data);
  int triangleCount() const { return 2 * static_cast<int>(m_quads.size()); }
  int trajectorySegmentCount() const { return static_cast<int>(m_segments.size()); }
  // The colour segment i is drawn in: its trial kind's, as in the chart.
  QColor segmentColour(int i) const;
  // The legend's lines, top left: one per trial kind drawn ("flexion", "inversion").
  QStringList legendEntries() const;

  // The view direction: the viewer sits at azimuth `azimuth_deg` (from +x towards −y of the
  // base frame) and elevation `elevation_deg` (from the x–y plane towards +z, clamped to
  // ±89°); base z is up on screen unless looking along it.
  void setOrientation(double azimuth_deg, double elevation_deg);
  double azimuthDeg() const { return m_azimuth_deg; }
  double elevationDeg() const { return m_elevation_deg; }
  // Magnification over the fit-to-widget scale (1 = the whole surface in view), 0.25–20.
  void setZoom(double zoom);
  double zoom() const { return m_zoom; }
  // Back to the initial orientation and zoom.
  void resetView();

  // Where a base-frame point (mm) is drawn, in widget pixels, with the current view.
  QPointF project(const Eigen::Vector3d& p_base_mm) const;

  QSize sizeHint() const override { return {480, 300}; }
  QSize minimumSizeHint() const override { return {200, 150}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct Quad {
    std::array<Eigen::Vector3d, 4> corners_base_mm;
    Eigen::Vector3d normal_base;  // unit
    QColor colour;
  };
  struct Segment {
    Eigen::Vector3d from_base_mm, to_base_mm;
    TrialKind kind = TrialKind::Flexion;
  };
  using Basis = geometry::OrthographicView;
  Basis basis() const;
  double scale() const;  // pixels per mm
  // project() with the basis and scale computed once per paint.
  QPointF project(const Basis& b, double scale, const Eigen::Vector3d& p_base_mm) const;
  void drawLegend(QPainter& p) const;
  static QString legendText(TrialKind kind);

  std::vector<Quad> m_quads;
  std::vector<Segment> m_segments;
  std::vector<TrialKind> m_legend;  // the kinds drawn, in order of appearance
  Eigen::Vector3d m_centre_base_mm = Eigen::Vector3d::Zero();
  double m_radius_mm = 0.0;  // of the sphere around everything drawn
  double m_azimuth_deg = 0.0;
  double m_elevation_deg = 0.0;
  double m_zoom = 1.0;
  QPointF m_dragFrom;
};

}  // namespace turmell::ui
