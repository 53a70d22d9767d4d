#pragma once

#include <Eigen/Core>
#include <QColor>
#include <QQuaternion>
#include <QString>
#include <QVector3D>
#include <vector>

namespace Qt3DCore {
class QEntity;
class QTransform;
class QBuffer;
class QAttribute;
}  // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
}
namespace Qt3DExtras {
class QPhongMaterial;
class QPhongAlphaMaterial;
}  // namespace Qt3DExtras

// Small building blocks of the 3D views (private to turmell_ui).
namespace turmell::ui::scene {

inline QVector3D toQt(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

// A set of coloured line segments (pairs of vertices) or triangles in one buffer, replaced
// whole on every update.
class VertexSet {
 public:
  enum class Kind { Lines, Triangles };
  VertexSet(Qt3DCore::QEntity* parent, Kind kind);

  // positions.size() == colours.size(); pairs for lines, triples for triangles.
  void set(const std::vector<QVector3D>& positions, const std::vector<QColor>& colours);
  Qt3DCore::QEntity* entity() const { return m_entity; }

 private:
  Qt3DCore::QEntity* m_entity;
  Qt3DCore::QBuffer* m_buffer;
  Qt3DCore::QAttribute* m_position;
  Qt3DCore::QAttribute* m_colour;
  Qt3DRender::QGeometryRenderer* m_renderer;
};

// A lit cylinder between two points (wires, axes, platform edges).
class Rod {
 public:
  Rod(Qt3DCore::QEntity* parent, float radius_mm, const QColor& colour);
  void set(const QVector3D& from, const QVector3D& to);
  void setColour(const QColor& colour);
  QColor colour() const { return m_colour; }
  void setVisible(bool visible);

 private:
  Qt3DCore::QEntity* m_entity;
  Qt3DCore::QTransform* m_transform;
  Qt3DExtras::QPhongMaterial* m_material;
  QColor m_colour;
};

// A lit sphere at a point.
class Ball {
 public:
  Ball(Qt3DCore::QEntity* parent, float radius_mm, const QColor& colour);
  void setPosition(const QVector3D& p);
  void setVisible(bool visible);

 private:
  Qt3DCore::QEntity* m_entity;
  Qt3DCore::QTransform* m_transform;
};

// Extruded text that can be turned to face the camera.
class Label {
 public:
  Label(Qt3DCore::QEntity* parent, const QString& text, float height_mm, const QColor& colour);
  void setPosition(const QVector3D& p);
  void setOrientation(const QQuaternion& q);
  void setVisible(bool visible);

 private:
  Qt3DCore::QEntity* m_entity;
  Qt3DCore::QTransform* m_transform;
};

// A translucent box or plate.
Qt3DCore::QEntity* makeCuboid(Qt3DCore::QEntity* parent, const QVector3D& centre,
                              const QVector3D& size, const QColor& colour, float alpha = 1.f);

}  // namespace turmell::ui::scene
