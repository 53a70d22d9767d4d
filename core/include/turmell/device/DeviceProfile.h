#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QByteArray>
#include <QString>
#include <QStringView>
#include <array>
#include <cstdint>
#include <optional>
#include <variant>

#include "turmell/kinematics/AnkleModel.h"

// The geometry and calibration of one Turmell-Meter (paper §2.1.6, §2.5, Listing 3).
//
// Frames (see docs/device.md):
// - base frame: fixed to the shank base plate, mm; the wire exits lie in the plane z = 0, the
//   platform hangs below it (z < 0); for the prototype the origin is the centroid of the three
//   module centres.
// - platform frame: fixed to the foot platform, mm; a profile gives the vertices A, B, C in it.
//   For the prototype its origin is the centroid of A, B, C and its axes are parallel to the base
//   axes at the home pose.
// T_base_platform maps platform-frame coordinates to base-frame coordinates.
namespace turmell::device {

inline constexpr int kSensorCount = 7;

enum class Vertex : std::uint8_t { A = 0, B = 1, C = 2 };

// 'A', 'B' or 'C'.
char vertexName(Vertex vertex);
std::optional<Vertex> vertexFromName(QStringView name);

// The seven wire lengths (mm) or counts, in the order of DeviceProfile::sensors.
using WireLengths = std::array<double, kSensorCount>;
using WireCounts = std::array<double, kSensorCount>;

// eq. 41: length = d + m / s, with d = offset_mm (the length at zero counts, mm) and
// s = counts_per_mm (ADC counts per mm; the paper writes cm, we use mm).
struct WireCalibration {
  double offset_mm = 0.0;
  double counts_per_mm = 1.0;

  double lengthFromCounts_mm(double counts) const { return offset_mm + counts / counts_per_mm; }
  // The inverse of eq. 41: the (unquantised) counts that read as `length_mm`.
  double countsFromLength(double length_mm) const {
    return (length_mm - offset_mm) * counts_per_mm;
  }
};

struct Sensor {
  QString id;                 // e.g. "l1M1": wire 1 of module 1 (A)
  char module = 'A';          // the module that carries it, 'A', 'B' or 'C'
  Vertex vertex = Vertex::A;  // the platform vertex its wire pulls
  Eigen::Vector3d anchor_base_mm = Eigen::Vector3d::Zero();  // wire exit, base frame
  double minLength_mm = 0.0;  // usable range of the wire; lengths outside it are not trusted
  double maxLength_mm = 0.0;
  WireCalibration calibration;
};

struct DeviceProfile {
  QString name;
  QString serial;
  int adcBits = 10;
  std::array<Sensor, kSensorCount> sensors;
  // A, B, C in the platform frame; PM is their centroid.
  kinematics::PlatformPoints platform_platform;
  // The rest pose of the platform (the "home" or portable configuration).
  Eigen::Isometry3d T_base_platform_home = Eigen::Isometry3d::Identity();

  // Empty when the profile is usable, else a one-line message naming the offending field.
  QString validate() const;

  // Index of the sensor with this id, or no value.
  std::optional<int> sensorIndex(QStringView id) const;

  const Eigen::Vector3d& vertex_platform(Vertex v) const;
  // Distance between two platform vertices, mm (a side of the rigid triangle).
  double side_mm(Vertex a, Vertex b) const;

  // The vertices (and centroid) in the base frame for a platform pose.
  kinematics::PlatformPoints verticesAt(const Eigen::Isometry3d& T_base_platform) const;
  kinematics::PlatformPoints homeVertices_base() const { return verticesAt(T_base_platform_home); }

  // Forward model: each wire's length |vertex − anchor| (mm) for vertices in the base frame.
  WireLengths lengthsFor(const kinematics::PlatformPoints& vertices_base) const;
  WireLengths lengthsAt(const Eigen::Isometry3d& T_base_platform) const {
    return lengthsFor(verticesAt(T_base_platform));
  }

  // eq. 41 per wire, and its inverse (unquantised counts).
  WireLengths lengthsFromCounts(const WireCounts& counts) const;
  WireCounts countsFromLengths(const WireLengths& lengths_mm) const;
  // The counts an ideal ADC reports for these lengths: rounded and clamped to [0, maxCount()].
  std::array<int, kSensorCount> quantizedCounts(const WireLengths& lengths_mm) const;
  int maxCount() const { return (1 << adcBits) - 1; }
};

const Eigen::Vector3d& vertexOf(const kinematics::PlatformPoints& points, Vertex v);
Eigen::Vector3d& vertexOf(kinematics::PlatformPoints& points, Vertex v);

// Parses a profile (format in docs/device.md). Returns the profile, or a one-line message naming
// the offending field: malformed JSON, an unknown or missing key, a sensor count other than
// seven, duplicate ids, a vertex pulled by fewer than two wires, non-finite numbers, a degenerate
// platform or anchor layout.
std::variant<DeviceProfile, QString> parseDeviceProfile(const QByteArray& json);

// Reads and parses a file; the message names the file.
std::variant<DeviceProfile, QString> loadDeviceProfile(const QString& path);

// The prototype (resources/devices/prototype.json, embedded as :/devices/prototype.json).
const DeviceProfile& defaultDeviceProfile();

// The profile as JSON that parseDeviceProfile reads back to the same values.
QByteArray toJson(const DeviceProfile& profile);

// Writes toJson(profile) to `path`. Returns an error message, or nothing on success.
std::optional<QString> saveDeviceProfile(const DeviceProfile& profile, const QString& path);

}  // namespace turmell::device
