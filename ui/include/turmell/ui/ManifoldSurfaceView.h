#pragma once

#include <memory>

#include "turmell/ui/Scene3DWidget.h"
#include "turmell/ui/ViewState.h"

namespace turmell::ui {

namespace scene {
class VertexSet;
}

// The PM manifold as a 3D surface over the (θ1, θ2) grid, with a grid wireframe and the trials'
// PM trajectories on it (paper §2.5.3, Fig. 37a). The points come from the core's manifold.
class ManifoldSurfaceView : public Scene3DWidget {
  Q_OBJECT

 public:
  explicit ManifoldSurfaceView(QWidget* parent = nullptr);
  ~ManifoldSurfaceView() override;

  void setData(const ManifoldSurfaceData& data);
  int triangleCount() const { return m_triangles; }

 private:
  std::unique_ptr<scene::VertexSet> m_surface;
  std::unique_ptr<scene::VertexSet> m_lines;
  int m_triangles = 0;
};

}  // namespace turmell::ui
