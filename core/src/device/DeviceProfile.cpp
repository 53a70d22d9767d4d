#include "turmell/device/DeviceProfile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QStringList>
#include <cassert>
#include <cmath>

#include "DeviceLog.h"
#include "turmell/geometry/Units.h"
#include "turmell/io/SafeFile.h"

namespace turmell::device {
namespace {

// Smallest accepted triangle area of three points, mm²: below it the points are treated as
// collinear (the analytic solver would divide by nearly zero).
constexpr double kMinTriangleArea_mm2 = 1.0;
constexpr double kMinSeparation_mm = 1.0;
// Bounds on a profile's numbers: a device is a bench-top instrument, nothing lies 10 m away; an
// ADC of up to 16 bits over at least 1 mm gives under 65 536 counts per mm.
constexpr double kMaxCoordinate_mm = 10000.0;
constexpr double kMaxCountsPerMm = 65536.0;

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

double triangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

QString unknownKey(const QJsonObject& obj, const QStringList& known, const QString& where) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (!known.contains(it.key()))
      return QStringLiteral("%1: unknown key \"%2\" (known keys: %3)")
          .arg(where, it.key(), known.join(QStringLiteral(", ")));
  }
  return {};
}

// Reads a finite number; `error` gets a message naming `field` otherwise.
std::optional<double> number(const QJsonObject& obj, const QString& key, const QString& field,
                             QString& error) {
  if (!obj.contains(key)) {
    error = QStringLiteral("%1 is missing").arg(field);
    return std::nullopt;
  }
  const QJsonValue v = obj.value(key);
  // QJsonDocument turns NaN and infinities into null when writing, and reads 1e999 as inf.
  if (!v.isDouble() || !std::isfinite(v.toDouble())) {
    error = QStringLiteral("%1 must be a finite number").arg(field);
    return std::nullopt;
  }
  return v.toDouble();
}

std::optional<Eigen::Vector3d> vector3(const QJsonValue& value, const QString& field,
                                       QString& error) {
  const QJsonArray a = value.toArray();
  if (!value.isArray() || a.size() != 3) {
    error = QStringLiteral("%1 must be an array of three numbers").arg(field);
    return std::nullopt;
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!a.at(i).isDouble() || !std::isfinite(a.at(i).toDouble())) {
      error = QStringLiteral("%1[%2] must be a finite number").arg(field).arg(i);
      return std::nullopt;
    }
    v[i] = a.at(i).toDouble();
  }
  return v;
}

std::optional<Sensor> parseSensor(const QJsonValue& value, int index, QString& error) {
  const QString where = QStringLiteral("sensors[%1]").arg(index);
  if (!value.isObject()) {
    error = where + QStringLiteral(" must be an object");
    return std::nullopt;
  }
  const QJsonObject o = value.toObject();
  error = unknownKey(
      o, {"id", "module", "vertex", "anchor_mm", "range_mm", "offset_mm", "counts_per_mm"}, where);
  if (!error.isEmpty()) return std::nullopt;

  Sensor s;
  s.id = o.value("id").toString();
  if (s.id.trimmed().isEmpty() || s.id.contains(QLatin1Char(','))) {
    error = where + QStringLiteral(".id must be a non-empty string without commas");
    return std::nullopt;
  }
  const QString named = QStringLiteral("sensors[%1] (%2)").arg(index).arg(s.id);
  const QString module = o.value("module").toString();
  if (module.size() != 1 || !vertexFromName(module)) {
    error = named + QStringLiteral(".module must be \"A\", \"B\" or \"C\"");
    return std::nullopt;
  }
  s.module = module.at(0).toLatin1();
  const auto vertex = vertexFromName(o.value("vertex").toString());
  if (!vertex) {
    error = named + QStringLiteral(".vertex must be \"A\", \"B\" or \"C\"");
    return std::nullopt;
  }
  s.vertex = *vertex;
  const auto anchor = vector3(o.value("anchor_mm"), named + QStringLiteral(".anchor_mm"), error);
  if (!anchor) return std::nullopt;
  s.anchor_base_mm = *anchor;

  const QJsonArray range = o.value("range_mm").toArray();
  if (!o.value("range_mm").isArray() || range.size() != 2 || !range.at(0).isDouble() ||
      !range.at(1).isDouble() || !std::isfinite(range.at(0).toDouble()) ||
      !std::isfinite(range.at(1).toDouble())) {
    error = named + QStringLiteral(".range_mm must be [min, max], two finite numbers");
    return std::nullopt;
  }
  s.minLength_mm = range.at(0).toDouble();
  s.maxLength_mm = range.at(1).toDouble();
  if (s.minLength_mm < 0.0 || s.maxLength_mm <= s.minLength_mm) {
    error = named + QStringLiteral(".range_mm must satisfy 0 <= min < max");
    return std::nullopt;
  }
  const auto offset = number(o, "offset_mm", named + QStringLiteral(".offset_mm"), error);
  if (!offset) return std::nullopt;
  const auto scale = number(o, "counts_per_mm", named + QStringLiteral(".counts_per_mm"), error);
  if (!scale) return std::nullopt;
  if (*scale == 0.0) {
    error = named + QStringLiteral(".counts_per_mm must not be zero");
    return std::nullopt;
  }
  s.calibration = {*offset, *scale};
  return s;
}

}  // namespace

char vertexName(Vertex vertex) { return static_cast<char>('A' + static_cast<int>(vertex)); }

std::optional<Vertex> vertexFromName(QStringView name) {
  if (name == u"A") return Vertex::A;
  if (name == u"B") return Vertex::B;
  if (name == u"C") return Vertex::C;
  return std::nullopt;
}

const Eigen::Vector3d& vertexOf(const kinematics::PlatformPoints& points, Vertex v) {
  switch (v) {
    case Vertex::A:
      return points.A;
    case Vertex::B:
      return points.B;
    case Vertex::C:
      break;
  }
  return points.C;
}

Eigen::Vector3d& vertexOf(kinematics::PlatformPoints& points, Vertex v) {
  return const_cast<Eigen::Vector3d&>(vertexOf(std::as_const(points), v));
}

QString DeviceProfile::validate() const {
  if (adcBits < 1 || adcBits > 16) return QStringLiteral("adc_bits must be in 1..16");
  QSet<QString> ids;
  std::array<int, 3> wiresPerVertex{0, 0, 0};
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const Sensor& s = sensors[i];
    const QString named = QStringLiteral("sensors[%1] (%2)").arg(i).arg(s.id);
    if (ids.contains(s.id))
      return QStringLiteral("sensors[%1]: duplicate id \"%2\"").arg(i).arg(s.id);
    ids.insert(s.id);
    if (!finite(s.anchor_base_mm)) return named + QStringLiteral(".anchor_mm is not finite");
    if (s.anchor_base_mm.cwiseAbs().maxCoeff() > kMaxCoordinate_mm)
      return named + QStringLiteral(
                         ".anchor_mm lies more than %1 mm from the base origin: is it "
                         "in mm?")
                         .arg(kMaxCoordinate_mm);
    if (!std::isfinite(s.minLength_mm) || !std::isfinite(s.maxLength_mm) || s.minLength_mm < 0.0 ||
        s.maxLength_mm <= s.minLength_mm || s.maxLength_mm > kMaxCoordinate_mm)
      return named +
             QStringLiteral(".range_mm must satisfy 0 <= min < max <= %1").arg(kMaxCoordinate_mm);
    if (!std::isfinite(s.calibration.offset_mm) ||
        std::abs(s.calibration.offset_mm) > kMaxCoordinate_mm)
      return named +
             QStringLiteral(".offset_mm must be finite, within ±%1 mm").arg(kMaxCoordinate_mm);
    if (!std::isfinite(s.calibration.counts_per_mm) || s.calibration.counts_per_mm <= 0.0 ||
        s.calibration.counts_per_mm > kMaxCountsPerMm)
      return named + QStringLiteral(
                         ".counts_per_mm must be positive and at most %1 (counts grow "
                         "with the wire's length)")
                         .arg(kMaxCountsPerMm);
    ++wiresPerVertex[static_cast<std::size_t>(s.vertex)];
  }
  for (int v = 0; v < 3; ++v) {
    if (wiresPerVertex[static_cast<std::size_t>(v)] < 2)
      return QStringLiteral(
                 "sensors: vertex %1 is pulled by %2 wire(s); every vertex needs at "
                 "least two")
          .arg(QLatin1Char('A' + v))
          .arg(wiresPerVertex[static_cast<std::size_t>(v)]);
  }
  // Anchors of one vertex must be distinct; the three anchors of the apex must not be collinear.
  for (int v = 0; v < 3; ++v) {
    std::array<Eigen::Vector3d, 3> anchors;
    int n = 0;
    for (const Sensor& s : sensors) {
      if (static_cast<int>(s.vertex) != v) continue;
      for (int k = 0; k < n; ++k) {
        if ((anchors[static_cast<std::size_t>(k)] - s.anchor_base_mm).norm() < kMinSeparation_mm)
          return QStringLiteral("sensors: two wires of vertex %1 leave from the same anchor (%2)")
              .arg(QLatin1Char('A' + v))
              .arg(s.id);
      }
      anchors[static_cast<std::size_t>(n++)] = s.anchor_base_mm;
    }
    if (n == 3 && triangleArea(anchors[0], anchors[1], anchors[2]) < kMinTriangleArea_mm2)
      return QStringLiteral("sensors: the three anchors of vertex %1 are collinear")
          .arg(QLatin1Char('A' + v));
  }
  const kinematics::PlatformPoints& p = platform_platform;
  for (char v : {'A', 'B', 'C'}) {
    const Eigen::Vector3d& x = vertexOf(p, *vertexFromName(QString(QLatin1Char(v))));
    if (!finite(x) || x.cwiseAbs().maxCoeff() > kMaxCoordinate_mm)
      return QStringLiteral("platform_mm.%1 is not finite or beyond %2 mm")
          .arg(QLatin1Char(v))
          .arg(kMaxCoordinate_mm);
  }
  if (triangleArea(p.A, p.B, p.C) < kMinTriangleArea_mm2)
    return QStringLiteral("platform_mm: the vertices A, B, C are collinear");
  if (!T_base_platform_home.matrix().allFinite() ||
      T_base_platform_home.translation().cwiseAbs().maxCoeff() > kMaxCoordinate_mm)
    return QStringLiteral("home_pose is not finite or beyond %1 mm").arg(kMaxCoordinate_mm);
  return {};
}

std::optional<int> DeviceProfile::sensorIndex(QStringView id) const {
  for (int i = 0; i < kSensorCount; ++i) {
    if (sensors[static_cast<std::size_t>(i)].id == id) return i;
  }
  return std::nullopt;
}

const Eigen::Vector3d& DeviceProfile::vertex_platform(Vertex v) const {
  return vertexOf(platform_platform, v);
}

double DeviceProfile::side_mm(Vertex a, Vertex b) const {
  return (vertex_platform(a) - vertex_platform(b)).norm();
}

kinematics::PlatformPoints DeviceProfile::verticesAt(
    const Eigen::Isometry3d& T_base_platform) const {
  kinematics::PlatformPoints out;
  out.A = T_base_platform * platform_platform.A;
  out.B = T_base_platform * platform_platform.B;
  out.C = T_base_platform * platform_platform.C;
  out.PM = (out.A + out.B + out.C) / 3.0;
  return out;
}

WireLengths DeviceProfile::lengthsFor(const kinematics::PlatformPoints& vertices_base) const {
  WireLengths l;
  for (std::size_t i = 0; i < sensors.size(); ++i)
    l[i] = (vertexOf(vertices_base, sensors[i].vertex) - sensors[i].anchor_base_mm).norm();
  return l;
}

WireLengths DeviceProfile::lengthsFromCounts(const WireCounts& counts) const {
  WireLengths l;
  for (std::size_t i = 0; i < sensors.size(); ++i)
    l[i] = sensors[i].calibration.lengthFromCounts_mm(counts[i]);
  return l;
}

WireCounts DeviceProfile::countsFromLengths(const WireLengths& lengths_mm) const {
  WireCounts c;
  for (std::size_t i = 0; i < sensors.size(); ++i)
    c[i] = sensors[i].calibration.countsFromLength(lengths_mm[i]);
  return c;
}

std::array<int, kSensorCount> DeviceProfile::quantizedCounts(const WireLengths& lengths_mm) const {
  std::array<int, kSensorCount> q;
  const WireCounts c = countsFromLengths(lengths_mm);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double clamped = std::isfinite(c[i]) ? std::clamp(c[i], 0.0, double(maxCount())) : 0.0;
    q[i] = static_cast<int>(std::lround(clamped));
  }
  return q;
}

std::variant<DeviceProfile, QString> parseDeviceProfile(const QByteArray& json) {
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
  if (parseError.error != QJsonParseError::NoError)
    return QStringLiteral("malformed JSON at offset %1: %2")
        .arg(parseError.offset)
        .arg(parseError.errorString());
  if (!doc.isObject()) return QStringLiteral("expected a JSON object (a device profile)");
  const QJsonObject root = doc.object();
  QString error = unknownKey(
      root,
      {"format", "version", "name", "serial", "adc_bits", "sensors", "platform_mm", "home_pose"},
      QStringLiteral("profile"));
  if (!error.isEmpty()) return error;
  if (root.contains("format") &&
      root.value("format").toString() != QLatin1String("turmell-device-profile"))
    return QStringLiteral("format must be \"turmell-device-profile\"");
  if (root.contains("version") && root.value("version").toInt(-1) != 1)
    return QStringLiteral("version must be 1 (the only profile version this program reads)");

  DeviceProfile p;
  p.name = root.value("name").toString();
  if (!root.value("serial").isString() || root.value("serial").toString().trimmed().isEmpty())
    return QStringLiteral("serial must be a non-empty string");
  p.serial = root.value("serial").toString();
  const auto bits = number(root, "adc_bits", QStringLiteral("adc_bits"), error);
  if (!bits) return error;
  if (*bits != std::floor(*bits) || *bits < 1 || *bits > 16)
    return QStringLiteral("adc_bits must be an integer in 1..16");
  p.adcBits = static_cast<int>(*bits);

  if (!root.value("sensors").isArray()) return QStringLiteral("sensors must be an array");
  const QJsonArray sensors = root.value("sensors").toArray();
  if (sensors.size() != kSensorCount)
    return QStringLiteral("sensors: expected %1 sensors, found %2")
        .arg(kSensorCount)
        .arg(sensors.size());
  for (int i = 0; i < kSensorCount; ++i) {
    auto s = parseSensor(sensors.at(i), i, error);
    if (!s) return error;
    p.sensors[static_cast<std::size_t>(i)] = *s;
  }

  if (!root.value("platform_mm").isObject())
    return QStringLiteral("platform_mm must be an object {\"A\": [x,y,z], \"B\": .., \"C\": ..}");
  const QJsonObject platform = root.value("platform_mm").toObject();
  error = unknownKey(platform, {"A", "B", "C"}, QStringLiteral("platform_mm"));
  if (!error.isEmpty()) return error;
  for (const char* v : {"A", "B", "C"}) {
    const auto x = vector3(platform.value(QLatin1String(v)),
                           QStringLiteral("platform_mm.%1").arg(QLatin1String(v)), error);
    if (!x) return error;
    vertexOf(p.platform_platform, *vertexFromName(QString::fromLatin1(v))) = *x;
  }
  p.platform_platform.PM =
      (p.platform_platform.A + p.platform_platform.B + p.platform_platform.C) / 3.0;

  if (!root.value("home_pose").isObject())
    return QStringLiteral(
        "home_pose must be an object {\"translation_mm\": [..], \"rotation_vector_deg\": [..]}");
  const QJsonObject home = root.value("home_pose").toObject();
  error = unknownKey(home, {"translation_mm", "rotation_vector_deg"}, QStringLiteral("home_pose"));
  if (!error.isEmpty()) return error;
  const auto t =
      vector3(home.value("translation_mm"), QStringLiteral("home_pose.translation_mm"), error);
  if (!t) return error;
  const auto r = vector3(home.value("rotation_vector_deg"),
                         QStringLiteral("home_pose.rotation_vector_deg"), error);
  if (!r) return error;
  p.T_base_platform_home = Eigen::Isometry3d::Identity();
  const double angle_rad = geometry::degToRad(r->norm());
  if (angle_rad > 0.0)
    p.T_base_platform_home.linear() = Eigen::AngleAxisd(angle_rad, r->normalized()).matrix();
  p.T_base_platform_home.translation() = *t;

  if (QString problem = p.validate(); !problem.isEmpty()) return problem;
  return p;
}

std::variant<DeviceProfile, QString> loadDeviceProfile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return QStringLiteral("cannot read device profile %1: %2").arg(path, file.errorString());
  auto result = parseDeviceProfile(file.readAll());
  if (auto* message = std::get_if<QString>(&result)) {
    qCDebug(lcDevice) << "device profile" << path << "rejected:" << *message;
    return QStringLiteral("device profile %1: %2").arg(path, *message);
  }
  return result;
}

const DeviceProfile& defaultDeviceProfile() {
  static const DeviceProfile profile = [] {
    QFile file(QStringLiteral(":/devices/prototype.json"));
    const bool opened = file.open(QIODevice::ReadOnly);
    assert(opened && "the prototype profile is embedded in turmell_device");
    (void)opened;
    auto parsed = parseDeviceProfile(file.readAll());
    assert(std::holds_alternative<DeviceProfile>(parsed) && "the embedded profile is valid");
    return std::get<DeviceProfile>(parsed);
  }();
  return profile;
}

QByteArray toJson(const DeviceProfile& profile) {
  auto vec = [](const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; };
  QJsonArray sensors;
  for (const Sensor& s : profile.sensors) {
    sensors.append(QJsonObject{
        {"id", s.id},
        {"module", QString(QLatin1Char(s.module))},
        {"vertex", QString(QLatin1Char(vertexName(s.vertex)))},
        {"anchor_mm", vec(s.anchor_base_mm)},
        {"range_mm", QJsonArray{s.minLength_mm, s.maxLength_mm}},
        {"offset_mm", s.calibration.offset_mm},
        {"counts_per_mm", s.calibration.counts_per_mm},
    });
  }
  const Eigen::AngleAxisd aa(profile.T_base_platform_home.rotation());
  const Eigen::Vector3d rotation_deg = aa.axis() * geometry::radToDeg(aa.angle());
  const QJsonObject root{
      {"format", "turmell-device-profile"},
      {"version", 1},
      {"name", profile.name},
      {"serial", profile.serial},
      {"adc_bits", profile.adcBits},
      {"sensors", sensors},
      {"platform_mm", QJsonObject{{"A", vec(profile.platform_platform.A)},
                                  {"B", vec(profile.platform_platform.B)},
                                  {"C", vec(profile.platform_platform.C)}}},
      {"home_pose", QJsonObject{{"translation_mm", vec(profile.T_base_platform_home.translation())},
                                {"rotation_vector_deg", vec(rotation_deg)}}},
  };
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<QString> saveDeviceProfile(const DeviceProfile& profile, const QString& path) {
  if (QString problem = profile.validate(); !problem.isEmpty())
    return QStringLiteral("refusing to save an invalid profile: %1").arg(problem);
  if (auto error = io::writeFileAtomically(path, toJson(profile)))
    return QStringLiteral("device profile: %1").arg(*error);
  return std::nullopt;
}

}  // namespace turmell::device
