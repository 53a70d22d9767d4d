#include "turmell/ui/ManifoldSurfaceView.h"

#include <Eigen/Geometry>
#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "turmell/ui/CaptureView.h"
#include "turmell/ui/ManifoldChart.h"
#include "turmell/ui/NumberFormat.h"

namespace turmell::ui {

namespace {

constexpr double kDefaultAzimuth_deg = 35.0;
constexpr double kDefaultElevation_deg = 50.0;
constexpr double kMaxElevation_deg = 89.0;
constexpr double kMinZoom = 0.25, kMaxZoom = 20.0;
const QColor kBackground(0xf4, 0xf6, 0xf8);
const QColor kGrid(0x30, 0x30, 0x30, 100);
const QColor kInk(0x33, 0x33, 0x33);

// 1, 2 or 5 times a power of ten, the largest not above `limit`.
double roundLength(double limit) {
  if (!(limit > 0.0)) return 0.0;
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= limit) return m * p;
  return p;
}

}  // namespace

ManifoldSurfaceView::ManifoldSurfaceView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("ManifoldSurfaceView"));
  setAccessibleName(tr("3D view of the platform centre manifold"));
  const QString hint =
      tr("Drag or use the arrow keys to turn, the wheel or +/− to zoom, double-click or Home "
         "to reset the view.");
  setAccessibleDescription(hint);
  setToolTip(hint);
  setFocusPolicy(Qt::StrongFocus);
  setAutoFillBackground(false);
  setAttribute(Qt::WA_OpaquePaintEvent);
  resetView();
}

ManifoldSurfaceView::~ManifoldSurfaceView() = default;

void ManifoldSurfaceView::setData(const ManifoldSurfaceData& data) {
  m_quads.clear();
  m_segments.clear();
  std::vector<Eigen::Vector3d> extent;
  const int rows = data.rows, cols = data.cols;
  if (rows >= 2 && cols >= 2 && static_cast<int>(data.points_base_mm.size()) == rows * cols) {
    auto at = [&](int r, int c) { return data.points_base_mm[std::size_t(r * cols + c)]; };
    m_quads.reserve(std::size_t((rows - 1) * (cols - 1)));
    for (int r = 0; r + 1 < rows; ++r) {
      for (int c = 0; c + 1 < cols; ++c) {
        Quad q;
        q.corners_base_mm = {at(r, c), at(r + 1, c), at(r + 1, c + 1), at(r, c + 1)};
        if (!std::all_of(q.corners_base_mm.begin(), q.corners_base_mm.end(),
                         [](const Eigen::Vector3d& p) { return p.allFinite(); }))
          continue;
        // The quad's normal from its diagonals (a non-planar quad has no single normal; this
        // one is the average of its two triangles' up to scale).
        const Eigen::Vector3d n = (q.corners_base_mm[2] - q.corners_base_mm[0])
                                      .cross(q.corners_base_mm[3] - q.corners_base_mm[1]);
        q.normal_base = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
        // Pale, so that the trials' blue and green stand out; the tint still runs with the chart
        // coordinates: θ1 (rows) from a cool to a warm grey, θ2 (cols) a little lighter.
        const double u = (r + 0.5) / (rows - 1), v = (c + 0.5) / (cols - 1);
        q.colour = QColor::fromRgbF(float(0.80 + 0.12 * u + 0.04 * v), float(0.82 + 0.06 * v),
                                    float(0.90 - 0.14 * u + 0.04 * v));
        m_quads.push_back(q);
        extent.insert(extent.end(), q.corners_base_mm.begin(), q.corners_base_mm.end());
      }
    }
  }
  m_legend.clear();
  for (std::size_t k = 0; k < data.trajectories_base_mm.size(); ++k) {
    const auto& t = data.trajectories_base_mm[k];
    const TrialKind kind =
        k < data.trajectoryKinds.size() ? data.trajectoryKinds[k] : TrialKind::Flexion;
    if (t.size() >= 2 && std::find(m_legend.begin(), m_legend.end(), kind) == m_legend.end())
      m_legend.push_back(kind);
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (!t[i - 1].allFinite() || !t[i].allFinite()) continue;
      m_segments.push_back({t[i - 1], t[i], kind});
      extent.push_back(t[i - 1]);
      extent.push_back(t[i]);
    }
  }
  if (extent.empty()) {
    m_centre_base_mm.setZero();
    m_radius_mm = 0.0;
  } else {
    Eigen::Vector3d lo = extent.front(), hi = lo;
    for (const Eigen::Vector3d& p : extent) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    m_centre_base_mm = (lo + hi) / 2.0;
    m_radius_mm = std::max(1.0, (hi - lo).norm() / 2.0);
  }
  update();
}

void ManifoldSurfaceView::setOrientation(double azimuth_deg, double elevation_deg) {
  if (!std::isfinite(azimuth_deg) || !std::isfinite(elevation_deg)) return;
  m_azimuth_deg = std::remainder(azimuth_deg, 360.0);
  m_elevation_deg = std::clamp(elevation_deg, -kMaxElevation_deg, kMaxElevation_deg);
  update();
}

void ManifoldSurfaceView::setZoom(double zoom) {
  if (!std::isfinite(zoom)) return;
  m_zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
  update();
}

void ManifoldSurfaceView::resetView() {
  m_zoom = 1.0;
  setOrientation(kDefaultAzimuth_deg, kDefaultElevation_deg);
}

ManifoldSurfaceView::Basis ManifoldSurfaceView::basis() const {
  return geometry::OrthographicView::at(m_azimuth_deg, m_elevation_deg);  // |elevation| ≤ 89°
}

double ManifoldSurfaceView::scale() const {
  const double fit = m_radius_mm > 0.0 ? 0.46 * std::min(width(), height()) / m_radius_mm : 1.0;
  return fit * m_zoom;
}

QPointF ManifoldSurfaceView::project(const Eigen::Vector3d& p_base_mm) const {
  return project(basis(), scale(), p_base_mm);
}

QPointF ManifoldSurfaceView::project(const Basis& b, double scale,
                                     const Eigen::Vector3d& p_base_mm) const {
  const Eigen::Vector3d d = p_base_mm - m_centre_base_mm;
  return {width() / 2.0 + scale * d.dot(b.right), height() / 2.0 - scale * d.dot(b.up)};
}

void ManifoldSurfaceView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), kBackground);
  p.setRenderHint(QPainter::Antialiasing);

  if (m_quads.empty() && m_segments.empty()) {
    p.setPen(QColor(0x6b, 0x6b, 0x6b));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               tr("The PM surface appears here once the axes are estimated."));
    return;
  }

  const Basis b = basis();
  const double s = scale();
  auto px = [&](const Eigen::Vector3d& q) { return project(b, s, q); };
  // Light from over the viewer's left shoulder; both faces are lit (the sheet has no inside).
  const Eigen::Vector3d light = (0.8 * b.toViewer + 0.45 * b.up - 0.3 * b.right).normalized();

  // Painter's algorithm: everything sorted far to near by its centre's depth along toViewer.
  // The trajectories lie on the surface, so they are lifted towards the viewer by a small
  // fraction of the surface's size to be drawn over the quads they run on.
  struct Item {
    double depth;
    int index;  // ≥ 0: quad; < 0: segment −1 − index
  };
  std::vector<Item> items;
  items.reserve(m_quads.size() + m_segments.size());
  for (std::size_t i = 0; i < m_quads.size(); ++i) {
    const auto& c = m_quads[i].corners_base_mm;
    items.push_back({((c[0] + c[1] + c[2] + c[3]) / 4.0).dot(b.toViewer), int(i)});
  }
  const double lift_mm = 0.03 * m_radius_mm;
  for (std::size_t i = 0; i < m_segments.size(); ++i) {
    const Segment& g = m_segments[i];
    items.push_back(
        {((g.from_base_mm + g.to_base_mm) / 2.0).dot(b.toViewer) + lift_mm, -1 - int(i)});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& l, const Item& r) { return l.depth < r.depth; });

  const QPen gridPen(kGrid, 0.6);
  for (const Item& item : items) {
    if (item.index >= 0) {
      const Quad& q = m_quads[std::size_t(item.index)];
      const double shade = 0.45 + 0.55 * std::abs(q.normal_base.dot(light));
      const QColor fill =
          QColor::fromRgbF(float(q.colour.redF() * shade), float(q.colour.greenF() * shade),
                           float(q.colour.blueF() * shade));
      const QPointF corners[4] = {px(q.corners_base_mm[0]), px(q.corners_base_mm[1]),
                                  px(q.corners_base_mm[2]), px(q.corners_base_mm[3])};
      p.setPen(gridPen);
      p.setBrush(fill);
      p.drawPolygon(corners, 4);
    } else {
      const Segment& g = m_segments[std::size_t(-1 - item.index)];
      // Plain lines: a white edge on each short segment would cover the line where they join.
      p.setPen(QPen(ManifoldChart::trialColour(g.kind), 3.0, Qt::SolidLine, Qt::RoundCap,
                    Qt::RoundJoin));
      p.drawLine(px(g.from_base_mm), px(g.to_base_mm));
    }
  }

  drawLegend(p);

  // The base frame's axes, bottom left, so the orientation is never a guess.
  p.setBrush(Qt::NoBrush);
  const QPointF origin(34, height() - 30);
  const std::pair<Eigen::Vector3d, QString> axes[] = {
      {Eigen::Vector3d::UnitX(), QStringLiteral("x")},
      {Eigen::Vector3d::UnitY(), QStringLiteral("y")},
      {Eigen::Vector3d::UnitZ(), QStringLiteral("z")}};
  const QColor axisColours[] = {QColor(0xc0, 0x39, 0x2b), QColor(0x27, 0xae, 0x60),
                                QColor(0x29, 0x80, 0xb9)};
  for (int i = 0; i < 3; ++i) {
    const QPointF tip =
        origin + QPointF(axes[i].first.dot(b.right), -axes[i].first.dot(b.up)) * 22.0;
    p.setPen(QPen(axisColours[i], 2.0));
    p.drawLine(origin, tip);
    p.drawText(QRectF(tip.x() - 8, tip.y() - 8, 16, 16), Qt::AlignCenter, axes[i].second);
  }
  p.setPen(kInk);
  p.drawText(QPointF(origin.x() - 24, height() - 6), tr("base frame"));

  // A scale bar, bottom right: the projection is orthographic, so it holds everywhere.
  const double bar_mm = roundLength(110.0 / s);
  if (bar_mm > 0.0) {
    const double bar_px = bar_mm * s;
    const QPointF right(width() - 14, height() - 16);
    const QPointF left = right - QPointF(bar_px, 0);
    p.setPen(QPen(kInk, 1.5));
    p.drawLine(left, right);
    p.drawLine(left + QPointF(0, -4), left + QPointF(0, 4));
    p.drawLine(right + QPointF(0, -4), right + QPointF(0, 4));
    p.drawText(QRectF(left.x(), right.y() - 20, bar_px, 16), Qt::AlignCenter,
               tr("%1 mm").arg(formatNumber(bar_mm, tickDecimals(bar_mm))));
  }
  if (hasFocus()) {
    p.setPen(QPen(palette().color(QPalette::Highlight), 2.0));
    p.drawRect(rect().adjusted(1, 1, -1, -1));
  }
}

QStringList ManifoldSurfaceView::legendEntries() const {
  QStringList out;
  for (TrialKind kind : m_legend) out << legendText(kind);
  return out;
}

QString ManifoldSurfaceView::legendText(TrialKind kind) {
  // The kind alone, as in the chart's legend.
  return CaptureView::kindName(kind).toLower();
}

QColor ManifoldSurfaceView::segmentColour(int i) const {
  if (i < 0 || i >= static_cast<int>(m_segments.size())) return {};
  return ManifoldChart::trialColour(m_segments[std::size_t(i)].kind);
}

void ManifoldSurfaceView::drawLegend(QPainter& p) const {
  // Top left: a line of each trial kind's colour with its name, on a pale box.
  if (m_legend.empty()) return;
  const QFontMetrics fm(font());
  constexpr int kSwatch = 22, kPad = 6;
  int textWidth = 0;
  for (TrialKind kind : m_legend)
    textWidth = std::max(textWidth, fm.horizontalAdvance(legendText(kind)));
  const int lineHeight = fm.height() + 2;
  const QRectF box(8, 8, kPad * 3 + kSwatch + textWidth,
                   kPad * 2 + lineHeight * static_cast<int>(m_legend.size()));
  p.setPen(QPen(QColor(0x99, 0x99, 0x99), 1.0));
  p.setBrush(QColor(0xff, 0xff, 0xff, 225));
  p.drawRoundedRect(box, 3, 3);
  for (std::size_t i = 0; i < m_legend.size(); ++i) {
    const double y = box.top() + kPad + lineHeight * (static_cast<double>(i) + 0.5);
    const double x = box.left() + kPad;
    p.setPen(QPen(ManifoldChart::trialColour(m_legend[i]), 3.0, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(QPointF(x, y), QPointF(x + kSwatch, y));
    p.setPen(kInk);
    p.drawText(QRectF(x + kSwatch + kPad, y - lineHeight / 2.0, textWidth + 2, lineHeight),
               Qt::AlignLeft | Qt::AlignVCenter, legendText(m_legend[i]));
  }
}

void ManifoldSurfaceView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) m_dragFrom = event->position();
  QWidget::mousePressEvent(event);
}

void ManifoldSurfaceView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) return;
  const QPointF delta = event->position() - m_dragFrom;
  m_dragFrom = event->position();
  // Half a degree per pixel: across the widget is about a half turn.
  setOrientation(m_azimuth_deg + 0.5 * delta.x(), m_elevation_deg + 0.5 * delta.y());
}

void ManifoldSurfaceView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) resetView();
}

void ManifoldSurfaceView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  setZoom(m_zoom * std::pow(1.15, steps));
  event->accept();
}

void ManifoldSurfaceView::keyPressEvent(QKeyEvent* event) {
  constexpr double kStep_deg = 10.0;
  switch (event->key()) {
    case Qt::Key_Left:
      setOrientation(m_azimuth_deg - kStep_deg, m_elevation_deg);
      break;
    case Qt::Key_Right:
      setOrientation(m_azimuth_deg + kStep_deg, m_elevation_deg);
      break;
    case Qt::Key_Up:
      setOrientation(m_azimuth_deg, m_elevation_deg + kStep_deg);
      break;
    case Qt::Key_Down:
      setOrientation(m_azimuth_deg, m_elevation_deg - kStep_deg);
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      setZoom(m_zoom * 1.25);
      break;
    case Qt::Key_Minus:
      setZoom(m_zoom / 1.25);
      break;
    case Qt::Key_Home:
      resetView();
      break;
    default:
      QWidget::keyPressEvent(event);
      return;
  }
  event->accept();
}

}  // namespace turmell::ui
