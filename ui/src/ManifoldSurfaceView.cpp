#include "turmell/ui/ManifoldSurfaceView.h"

#include "Scene3D.h"

namespace turmell::ui {

using scene::toQt;

ManifoldSurfaceView::ManifoldSurfaceView(QWidget* parent) : Scene3DWidget(parent) {
  setObjectName(QStringLiteral("ManifoldSurfaceView"));
  setAccessibleName(tr("3D view of the platform centre manifold"));
  m_surface = std::make_unique<scene::VertexSet>(root(), scene::VertexSet::Kind::Triangles);
  m_lines = std::make_unique<scene::VertexSet>(root(), scene::VertexSet::Kind::Lines);
  // The surface spreads mostly across the shank axis: look at it from above.
  setCameraPreset(CameraPreset::Top);
}

ManifoldSurfaceView::~ManifoldSurfaceView() = default;

void ManifoldSurfaceView::setData(const ManifoldSurfaceData& data) {
  std::vector<QVector3D> tri, lines;
  std::vector<QColor> triColours, lineColours;
  m_triangles = 0;
  const int rows = data.rows, cols = data.cols;
  if (rows >= 2 && cols >= 2 && static_cast<int>(data.points_base_mm.size()) == rows * cols) {
    auto at = [&](int r, int c) { return toQt(data.points_base_mm[std::size_t(r * cols + c)]); };
    // Colour runs with the chart coordinates: θ1 (rows) blue → orange, θ2 (cols) lighter.
    auto colour = [&](int r, int c) {
      const double u = double(r) / (rows - 1), v = double(c) / (cols - 1);
      return QColor::fromRgbF(float(0.25 + 0.65 * u), float(0.45 + 0.25 * v),
                              float(0.85 - 0.6 * u));
    };
    for (int r = 0; r + 1 < rows; ++r) {
      for (int c = 0; c + 1 < cols; ++c) {
        const int quad[6][2] = {{r, c}, {r + 1, c},     {r + 1, c + 1},
                                {r, c}, {r + 1, c + 1}, {r, c + 1}};
        for (const auto& q : quad) {
          tri.push_back(at(q[0], q[1]));
          triColours.push_back(colour(q[0], q[1]));
        }
        m_triangles += 2;
      }
    }
    const QColor gridColour(0x30, 0x30, 0x30);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        if (c + 1 < cols) {
          lines.push_back(at(r, c));
          lines.push_back(at(r, c + 1));
          lineColours.insert(lineColours.end(), 2, gridColour);
        }
        if (r + 1 < rows) {
          lines.push_back(at(r, c));
          lines.push_back(at(r + 1, c));
          lineColours.insert(lineColours.end(), 2, gridColour);
        }
      }
    }
    // Look at the surface's centre from a distance that shows all of it.
    QVector3D lo = at(0, 0), hi = lo;
    for (const auto& p : data.points_base_mm) {
      const QVector3D q = toQt(p);
      lo = QVector3D(std::min(lo.x(), q.x()), std::min(lo.y(), q.y()), std::min(lo.z(), q.z()));
      hi = QVector3D(std::max(hi.x(), q.x()), std::max(hi.y(), q.y()), std::max(hi.z(), q.z()));
    }
    setViewTarget((lo + hi) / 2.f, std::max(100.f, 1.7f * (hi - lo).length()));
  }
  const QColor trajectoryColour(0xe0, 0x1b, 0x24);
  for (const auto& t : data.trajectories_base_mm) {
    for (std::size_t i = 1; i < t.size(); ++i) {
      lines.push_back(toQt(t[i - 1]));
      lines.push_back(toQt(t[i]));
      lineColours.insert(lineColours.end(), 2, trajectoryColour);
    }
  }
  m_surface->set(tri, triColours);
  m_lines->set(lines, lineColours);
}

}  // namespace turmell::ui
