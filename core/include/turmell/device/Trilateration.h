#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "turmell/device/DeviceProfile.h"
#include "turmell/kinematics/AnkleModel.h"

// The paper's analytic tetrahedral method (§2.2–2.3): the apex vertex (A, pulled by three wires)
// from its three wire spheres (eq. 34), then each of the other two vertices from its two wire
// spheres and the sphere of the rigid platform side to the apex; the branch of each vertex is
// chosen "below the base" and, among those, by the platform side between the two (eq. 37).
// Base frame, mm.
namespace turmell::device {

enum class TrilaterationStatus : std::uint8_t {
  Ok,
  NonFiniteLength,   // a length is NaN or infinite
  LengthOutOfRange,  // a length is outside its sensor's range
  SpheresDoNotMeet,  // the three spheres of a vertex have no common point (negative radicand)
  Degenerate,        // the sphere centres of a vertex are (nearly) collinear
  AboveBase,         // every candidate of a vertex lies above the base plane z = 0
};

// One word for CSV and logs: ok, non_finite, out_of_range, no_intersection, degenerate,
// above_base.
const char* statusWord(TrilaterationStatus status);

struct TrilaterationResult {
  TrilaterationStatus status = TrilaterationStatus::Ok;
  // On failure: the vertex that could not be solved, and for length errors the sensor index.
  Vertex failedVertex = Vertex::A;
  int failedSensor = -1;
  // Base frame, mm; all zero unless status is Ok (never NaN).
  kinematics::PlatformPoints vertices_base;
  // |B − C| − side(B, C) for the prototype: the one rigid side the method does not impose, a
  // consistency check of the seven lengths (mm; zero for exact lengths).
  double sideMismatch_mm = 0.0;

  bool ok() const { return status == TrilaterationStatus::Ok; }
};

struct TrilaterationOptions {
  // Three spheres without a common point whose closest point in the plane of their centres lies
  // at most this far (mm) outside each of them are treated as tangent there instead of failing
  // (noise near a tangency). 0: strict.
  double tangentTolerance_mm = 0.0;
  // Check each length against its sensor's range.
  bool checkRange = true;
};

class AnalyticTrilateration {
 public:
  explicit AnalyticTrilateration(const DeviceProfile& profile, TrilaterationOptions options = {});

  // Vertices from the seven lengths (mm, profile order). Never NaN; see status.
  TrilaterationResult solve(const WireLengths& lengths_mm) const;

  // The vertex pulled by three wires (A for the prototype) and the other two, in solve order.
  Vertex apex() const { return m_apex; }
  Vertex second() const { return m_second; }
  Vertex third() const { return m_third; }

 private:
  TrilaterationOptions m_options;
  Vertex m_apex = Vertex::A, m_second = Vertex::B, m_third = Vertex::C;
  std::array<int, 3> m_apexWires{};
  std::array<int, 2> m_secondWires{}, m_thirdWires{};
  std::array<double, kSensorCount> m_min{}, m_max{};
  std::array<Vertex, kSensorCount> m_vertexOf{};
  std::array<Eigen::Vector3d, kSensorCount> m_anchor;
  // Apex frame (fixed anchors): origin, axes, and the scalars d, i, j of the closed form.
  Eigen::Vector3d m_apexOrigin, m_apexEx, m_apexEy, m_apexEz;
  double m_apexD = 0.0, m_apexI = 0.0, m_apexJ = 0.0;
  // The fixed part of the two-wire frames: first anchor, unit direction to the second, distance.
  Eigen::Vector3d m_secondEx, m_thirdEx;
  double m_secondD = 0.0, m_thirdD = 0.0;
  double m_sideApexSecond = 0.0, m_sideApexThird = 0.0, m_sideSecondThird = 0.0;
};

}  // namespace turmell::device
