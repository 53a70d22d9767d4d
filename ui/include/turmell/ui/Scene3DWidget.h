#pragma once

#include <QImage>
#include <QVector3D>
#include <QWidget>

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DRender {
class QCamera;
class QRenderCapture;
}  // namespace Qt3DRender
namespace Qt3DExtras {
class Qt3DWindow;
}

namespace turmell::ui {

// A widget holding one Qt3D window: root entity, a lit scene, a camera with free orbit (drag
// with the left button to orbit, the right to pan, the wheel to zoom) and named presets. Scene
// units are millimetres of the device base frame, z up.
class Scene3DWidget : public QWidget {
  Q_OBJECT

 public:
  enum class CameraPreset { Lateral, Frontal, Top };
  Q_ENUM(CameraPreset)

  explicit Scene3DWidget(QWidget* parent = nullptr);
  ~Scene3DWidget() override;

  // Looks at `target` from the preset's side: lateral from −y (across the sagittal plane),
  // frontal from −x, top from +z.
  void setCameraPreset(CameraPreset preset);
  CameraPreset cameraPreset() const { return m_preset; }

  // Renders one frame off the frame graph and returns it; an empty image when no frame arrived
  // within `timeoutMs` (no GL context, e.g. without an X server).
  QImage renderToImage(int timeoutMs = 3000);

  // The point the presets look at and their distance, mm.
  void setViewTarget(const QVector3D& target_mm, float distance_mm);

  QSize sizeHint() const override { return {640, 480}; }

  // Whether this display can create an OpenGL context; without one the widget shows a notice
  // in place of the 3D view (the scene is still built, so the state it shows can be tested).
  static bool openGlAvailable();
  bool rendering() const { return m_window != nullptr; }

 protected:
  Qt3DCore::QEntity* root() const { return m_root; }
  Qt3DRender::QCamera* camera() const;
  Qt3DExtras::Qt3DWindow* window3d() const { return m_window; }
  // Called when the camera moved, for billboards that face it.
  virtual void cameraMoved() {}

 private:
  Qt3DExtras::Qt3DWindow* m_window = nullptr;
  QWidget* m_container = nullptr;
  Qt3DCore::QEntity* m_root = nullptr;
  Qt3DRender::QRenderCapture* m_capture = nullptr;
  Qt3DRender::QCamera* m_fallbackCamera = nullptr;
  CameraPreset m_preset = CameraPreset::Lateral;
  QVector3D m_target{0.f, 0.f, -80.f};
  float m_distance_mm = 800.f;
};

}  // namespace turmell::ui
