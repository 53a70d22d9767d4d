#include "Scene3D.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QExtrudedTextMesh>
#include <Qt3DExtras/QPerVertexColorMaterial>
#include <Qt3DExtras/QPhongAlphaMaterial>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DRender/QGeometryRenderer>
#include <cstring>

namespace turmell::ui::scene {

namespace {
constexpr int kFloatsPerVertex = 6;  // position, colour
}

VertexSet::VertexSet(Qt3DCore::QEntity* parent, Kind kind)
    : m_entity(new Qt3DCore::QEntity(parent)) {
  auto* geometry = new Qt3DCore::QGeometry(m_entity);
  m_buffer = new Qt3DCore::QBuffer(geometry);
  const uint stride = kFloatsPerVertex * sizeof(float);

  m_position = new Qt3DCore::QAttribute(geometry);
  m_position->setName(Qt3DCore::QAttribute::defaultPositionAttributeName());
  m_position->setVertexBaseType(Qt3DCore::QAttribute::Float);
  m_position->setVertexSize(3);
  m_position->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
  m_position->setBuffer(m_buffer);
  m_position->setByteStride(stride);
  m_position->setByteOffset(0);
  geometry->addAttribute(m_position);

  m_colour = new Qt3DCore::QAttribute(geometry);
  m_colour->setName(Qt3DCore::QAttribute::defaultColorAttributeName());
  m_colour->setVertexBaseType(Qt3DCore::QAttribute::Float);
  m_colour->setVertexSize(3);
  m_colour->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
  m_colour->setBuffer(m_buffer);
  m_colour->setByteStride(stride);
  m_colour->setByteOffset(3 * sizeof(float));
  geometry->addAttribute(m_colour);

  m_renderer = new Qt3DRender::QGeometryRenderer(m_entity);
  m_renderer->setGeometry(geometry);
  m_renderer->setPrimitiveType(kind == Kind::Lines ? Qt3DRender::QGeometryRenderer::Lines
                                                   : Qt3DRender::QGeometryRenderer::Triangles);
  m_entity->addComponent(m_renderer);
  m_entity->addComponent(new Qt3DExtras::QPerVertexColorMaterial(m_entity));
  set({}, {});
}

void VertexSet::set(const std::vector<QVector3D>& positions, const std::vector<QColor>& colours) {
  Q_ASSERT(positions.size() == colours.size());
  QByteArray data;
  data.resize(static_cast<qsizetype>(positions.size() * kFloatsPerVertex * sizeof(float)));
  auto* out = reinterpret_cast<float*>(data.data());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const float v[kFloatsPerVertex] = {positions[i].x(),           positions[i].y(),
                                       positions[i].z(),           float(colours[i].redF()),
                                       float(colours[i].greenF()), float(colours[i].blueF())};
    std::memcpy(out + i * kFloatsPerVertex, v, sizeof(v));
  }
  m_buffer->setData(data);
  const auto count = static_cast<uint>(positions.size());
  m_position->setCount(count);
  m_colour->setCount(count);
  m_renderer->setVertexCount(static_cast<int>(count));
  m_entity->setEnabled(count > 0);
}

Rod::Rod(Qt3DCore::QEntity* parent, float radius_mm, const QColor& colour)
    : m_entity(new Qt3DCore::QEntity(parent)), m_colour(colour) {
  auto* mesh = new Qt3DExtras::QCylinderMesh(m_entity);
  mesh->setRadius(radius_mm);
  mesh->setLength(1.f);
  mesh->setSlices(12);
  mesh->setRings(2);
  m_transform = new Qt3DCore::QTransform(m_entity);
  m_material = new Qt3DExtras::QPhongMaterial(m_entity);
  m_material->setDiffuse(colour);
  m_material->setAmbient(colour.darker(250));
  m_entity->addComponent(mesh);
  m_entity->addComponent(m_transform);
  m_entity->addComponent(m_material);
}

void Rod::set(const QVector3D& from, const QVector3D& to) {
  const QVector3D d = to - from;
  const float length = d.length();
  if (length < 1e-3f) {
    m_entity->setEnabled(false);
    return;
  }
  m_transform->setTranslation((from + to) / 2.f);
  m_transform->setRotation(QQuaternion::rotationTo(QVector3D(0.f, 1.f, 0.f), d / length));
  m_transform->setScale3D(QVector3D(1.f, length, 1.f));
}

void Rod::setColour(const QColor& colour) {
  if (colour == m_colour) return;
  m_colour = colour;
  m_material->setDiffuse(colour);
  m_material->setAmbient(colour.darker(250));
}

void Rod::setVisible(bool visible) { m_entity->setEnabled(visible); }

Ball::Ball(Qt3DCore::QEntity* parent, float radius_mm, const QColor& colour)
    : m_entity(new Qt3DCore::QEntity(parent)) {
  auto* mesh = new Qt3DExtras::QSphereMesh(m_entity);
  mesh->setRadius(radius_mm);
  mesh->setRings(12);
  mesh->setSlices(16);
  m_transform = new Qt3DCore::QTransform(m_entity);
  auto* material = new Qt3DExtras::QPhongMaterial(m_entity);
  material->setDiffuse(colour);
  material->setAmbient(colour.darker(250));
  m_entity->addComponent(mesh);
  m_entity->addComponent(m_transform);
  m_entity->addComponent(material);
}

void Ball::setPosition(const QVector3D& p) { m_transform->setTranslation(p); }
void Ball::setVisible(bool visible) { m_entity->setEnabled(visible); }

Label::Label(Qt3DCore::QEntity* parent, const QString& text, float height_mm, const QColor& colour)
    : m_entity(new Qt3DCore::QEntity(parent)) {
  auto* mesh = new Qt3DExtras::QExtrudedTextMesh(m_entity);
  mesh->setText(text);
  mesh->setDepth(0.1f);
  QFont font;
  font.setBold(true);
  mesh->setFont(font);
  m_transform = new Qt3DCore::QTransform(m_entity);
  m_transform->setScale(height_mm);
  auto* material = new Qt3DExtras::QPhongMaterial(m_entity);
  material->setDiffuse(colour);
  material->setAmbient(colour);
  m_entity->addComponent(mesh);
  m_entity->addComponent(m_transform);
  m_entity->addComponent(material);
}

void Label::setPosition(const QVector3D& p) { m_transform->setTranslation(p); }
void Label::setOrientation(const QQuaternion& q) { m_transform->setRotation(q); }
void Label::setVisible(bool visible) { m_entity->setEnabled(visible); }

Qt3DCore::QEntity* makeCuboid(Qt3DCore::QEntity* parent, const QVector3D& centre,
                              const QVector3D& size, const QColor& colour, float alpha) {
  auto* entity = new Qt3DCore::QEntity(parent);
  auto* mesh = new Qt3DExtras::QCuboidMesh(entity);
  mesh->setXExtent(size.x());
  mesh->setYExtent(size.y());
  mesh->setZExtent(size.z());
  auto* transform = new Qt3DCore::QTransform(entity);
  transform->setTranslation(centre);
  entity->addComponent(mesh);
  entity->addComponent(transform);
  if (alpha < 1.f) {
    auto* material = new Qt3DExtras::QPhongAlphaMaterial(entity);
    material->setDiffuse(colour);
    material->setAmbient(colour.darker(200));
    material->setAlpha(alpha);
    entity->addComponent(material);
  } else {
    auto* material = new Qt3DExtras::QPhongMaterial(entity);
    material->setDiffuse(colour);
    material->setAmbient(colour.darker(250));
    entity->addComponent(material);
  }
  return entity;
}

}  // namespace turmell::ui::scene
