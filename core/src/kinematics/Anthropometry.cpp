#include "turmell/kinematics/Anthropometry.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <array>
#include <cmath>

namespace turmell::kinematics {
namespace {

struct Field {
  const char* key;
  double Anthropometry::*member;
};

constexpr std::array<Field, 11> kFields{{
    {"height_mm", &Anthropometry::height_mm},
    {"Q_mm", &Anthropometry::Q_mm},
    {"R", &Anthropometry::R},
    {"K_mm", &Anthropometry::K_mm},
    {"L_mm", &Anthropometry::L_mm},
    {"O_mm", &Anthropometry::O_mm},
    {"P_mm", &Anthropometry::P_mm},
    {"tc_about_x_deg", &Anthropometry::tc_about_x_deg},
    {"tc_about_z_deg", &Anthropometry::tc_about_z_deg},
    {"st_about_y_deg", &Anthropometry::st_about_y_deg},
    {"st_about_z_deg", &Anthropometry::st_about_z_deg},
}};

QString knownKeys() {
  QStringList keys;
  for (const Field& f : kFields) keys << QString::fromLatin1(f.key);
  return keys.join(QStringLiteral(", "));
}

}  // namespace

QString Anthropometry::validate() const {
  for (const Field& f : kFields) {
    if (!std::isfinite(this->*f.member))
      return QStringLiteral("%1 is not a finite number").arg(QString::fromLatin1(f.key));
  }
  // Plausible human ranges: they reject typing errors (metres or cm instead of mm), not people.
  if (height_mm < 500.0 || height_mm > 2500.0)
    return QStringLiteral("height_mm = %1 is outside 500–2500 mm (is it in mm?)").arg(height_mm);
  if (Q_mm <= 0.0 || Q_mm > 50.0)
    return QStringLiteral("Q_mm = %1 must be in (0, 50] mm").arg(Q_mm);
  if (R <= 0.0 || R >= 1.0) return QStringLiteral("R = %1 must be in (0, 1)").arg(R);
  const std::array<std::pair<const char*, double>, 4> offsets{
      {{"K_mm", K_mm}, {"L_mm", L_mm}, {"O_mm", O_mm}, {"P_mm", P_mm}}};
  for (const auto& [key, value] : offsets) {
    if (std::abs(value) > 100.0)
      return QStringLiteral("%1 = %2 is outside ±100 mm").arg(QString::fromLatin1(key)).arg(value);
  }
  const std::array<std::pair<const char*, double>, 4> angles{{{"tc_about_x_deg", tc_about_x_deg},
                                                              {"tc_about_z_deg", tc_about_z_deg},
                                                              {"st_about_y_deg", st_about_y_deg},
                                                              {"st_about_z_deg", st_about_z_deg}}};
  for (const auto& [key, value] : angles) {
    if (std::abs(value) > 180.0)
      return QStringLiteral("%1 = %2 is outside ±180°").arg(QString::fromLatin1(key)).arg(value);
  }
  return {};
}

std::variant<Anthropometry, QString> parseAnthropometry(const QByteArray& json) {
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
  if (error.error != QJsonParseError::NoError)
    return QStringLiteral("malformed JSON at offset %1: %2")
        .arg(error.offset)
        .arg(error.errorString());
  if (!doc.isObject()) return QStringLiteral("expected a JSON object of anthropometric values");

  Anthropometry a;
  const QJsonObject obj = doc.object();
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const Field* field = nullptr;
    for (const Field& f : kFields) {
      if (it.key() == QLatin1String(f.key)) field = &f;
    }
    if (!field)
      return QStringLiteral("unknown key \"%1\" (known keys: %2)").arg(it.key(), knownKeys());
    if (!it.value().isDouble()) return QStringLiteral("\"%1\" must be a number").arg(it.key());
    a.*(field->member) = it.value().toDouble();
  }
  if (QString problem = a.validate(); !problem.isEmpty()) return problem;
  return a;
}

std::variant<Anthropometry, QString> loadAnthropometry(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return QStringLiteral("cannot read anthropometry file %1: %2").arg(path, file.errorString());
  auto result = parseAnthropometry(file.readAll());
  if (auto* message = std::get_if<QString>(&result))
    return QStringLiteral("anthropometry file %1: %2").arg(path, *message);
  return result;
}

}  // namespace turmell::kinematics
