#include "turmell/device/Trilateration.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace turmell::device {
namespace {

// Below this distance (mm) the third sphere centre lies on the line of the first two: the
// closed form divides by it.
constexpr double kDegenerate_mm = 1e-6;

// The closed form of three spheres in the frame with origin at the first centre P1, x along
// P2 − P1 (|P2 − P1| = d), P3 = (i, j, 0), j > 0. This is the paper's construction of §2.2 (the
// apex projection A_pxy from two circle chords, then eq. 34 for the height) written in the frame
// of the three centres; for B and C the paper rotates the tetrahedron by α (eqs. 35–36) into
// exactly such a frame. Returns false when the spheres do not meet.
inline bool threeSpheres(double r1, double r2, double r3, double d, double i, double j,
                         double tolerance_mm, double& x, double& y, double& z) {
  const double r1s = r1 * r1;
  x = (r1s - r2 * r2 + d * d) / (2.0 * d);
  y = (r1s - r3 * r3 + i * i + j * j) / (2.0 * j) - (i / j) * x;
  double z2 = r1s - x * x - y * y;  // eq. 34: the height of the tetrahedron, squared
  if (z2 < 0.0) {
    // The point (x, y, 0) is then sqrt(r_k² − z²) from every centre k: each sphere misses it by
    // sqrt(r_k² − z²) − r_k, most for the smallest radius. Accept a miss up to the tolerance.
    const double r = std::min(r1, std::min(r2, r3));
    if (!(z2 >= -(2.0 * r * tolerance_mm + tolerance_mm * tolerance_mm))) return false;
    z2 = 0.0;
  }
  z = std::sqrt(z2);
  return true;
}

}  // namespace

const char* statusWord(TrilaterationStatus status) {
  switch (status) {
    case TrilaterationStatus::Ok:
      return "ok";
    case TrilaterationStatus::NonFiniteLength:
      return "non_finite";
    case TrilaterationStatus::LengthOutOfRange:
      return "out_of_range";
    case TrilaterationStatus::SpheresDoNotMeet:
      return "no_intersection";
    case TrilaterationStatus::Degenerate:
      return "degenerate";
    case TrilaterationStatus::AboveBase:
      return "above_base";
  }
  return "unknown";
}

AnalyticTrilateration::AnalyticTrilateration(const DeviceProfile& profile,
                                             TrilaterationOptions options)
    : m_options(options) {
  assert(profile.validate().isEmpty());
  std::array<std::array<int, 3>, 3> wires{};
  std::array<int, 3> count{0, 0, 0};
  for (int s = 0; s < kSensorCount; ++s) {
    const Sensor& sensor = profile.sensors[static_cast<std::size_t>(s)];
    const auto v = static_cast<std::size_t>(sensor.vertex);
    if (count[v] < 3) wires[v][static_cast<std::size_t>(count[v])] = s;
    ++count[v];
    m_anchor[static_cast<std::size_t>(s)] = sensor.anchor_base_mm;
    m_min[static_cast<std::size_t>(s)] = sensor.minLength_mm;
    m_max[static_cast<std::size_t>(s)] = sensor.maxLength_mm;
    m_vertexOf[static_cast<std::size_t>(s)] = sensor.vertex;
  }
  // Seven wires, at least two per vertex: exactly one vertex has three.
  int apex = 0;
  for (int v = 0; v < 3; ++v) {
    if (count[static_cast<std::size_t>(v)] == 3) apex = v;
  }
  assert(count[static_cast<std::size_t>(apex)] == 3);
  m_apex = static_cast<Vertex>(apex);
  m_second = static_cast<Vertex>((apex + 1) % 3);
  m_third = static_cast<Vertex>((apex + 2) % 3);
  m_apexWires = wires[static_cast<std::size_t>(apex)];
  m_secondWires = {wires[static_cast<std::size_t>(m_second)][0],
                   wires[static_cast<std::size_t>(m_second)][1]};
  m_thirdWires = {wires[static_cast<std::size_t>(m_third)][0],
                  wires[static_cast<std::size_t>(m_third)][1]};

  const Eigen::Vector3d& p1 = m_anchor[static_cast<std::size_t>(m_apexWires[0])];
  const Eigen::Vector3d& p2 = m_anchor[static_cast<std::size_t>(m_apexWires[1])];
  const Eigen::Vector3d& p3 = m_anchor[static_cast<std::size_t>(m_apexWires[2])];
  m_apexOrigin = p1;
  m_apexD = (p2 - p1).norm();
  m_apexEx = (p2 - p1) / m_apexD;
  m_apexI = m_apexEx.dot(p3 - p1);
  const Eigen::Vector3d e = (p3 - p1) - m_apexI * m_apexEx;
  m_apexJ = e.norm();
  m_apexEy = e / m_apexJ;
  m_apexEz = m_apexEx.cross(m_apexEy);
  // Let +z of the apex frame point down (towards the platform) so that the "below" branch is +z.
  if (m_apexEz.z() > 0.0) {
    m_apexEz = -m_apexEz;
  }

  auto fixedPart = [&](const std::array<int, 2>& w, Eigen::Vector3d& ex, double& d) {
    const Eigen::Vector3d delta =
        m_anchor[static_cast<std::size_t>(w[1])] - m_anchor[static_cast<std::size_t>(w[0])];
    d = delta.norm();
    ex = delta / d;
  };
  fixedPart(m_secondWires, m_secondEx, m_secondD);
  fixedPart(m_thirdWires, m_thirdEx, m_thirdD);
  m_sideApexSecond = profile.side_mm(m_apex, m_second);
  m_sideApexThird = profile.side_mm(m_apex, m_third);
  m_sideSecondThird = profile.side_mm(m_second, m_third);
}

TrilaterationResult AnalyticTrilateration::solve(const WireLengths& l) const {
  TrilaterationResult r;
  auto fail = [&](TrilaterationStatus status, Vertex v, int sensor = -1) {
    TrilaterationResult f;
    f.status = status;
    f.failedVertex = v;
    f.failedSensor = sensor;
    return f;
  };
  for (int s = 0; s < kSensorCount; ++s) {
    const double v = l[static_cast<std::size_t>(s)];
    if (!std::isfinite(v))
      return fail(TrilaterationStatus::NonFiniteLength, m_vertexOf[static_cast<std::size_t>(s)], s);
  }
  if (m_options.checkRange) {
    for (int s = 0; s < kSensorCount; ++s) {
      const auto i = static_cast<std::size_t>(s);
      if (l[i] < m_min[i] || l[i] > m_max[i])
        return fail(TrilaterationStatus::LengthOutOfRange, m_vertexOf[i], s);
    }
  }
  const double tol = m_options.tangentTolerance_mm;

  // Apex: three fixed anchors.
  double x, y, z;
  if (!threeSpheres(
          l[static_cast<std::size_t>(m_apexWires[0])], l[static_cast<std::size_t>(m_apexWires[1])],
          l[static_cast<std::size_t>(m_apexWires[2])], m_apexD, m_apexI, m_apexJ, tol, x, y, z))
    return fail(TrilaterationStatus::SpheresDoNotMeet, m_apex);
  const Eigen::Vector3d apex = m_apexOrigin + x * m_apexEx + y * m_apexEy + z * m_apexEz;
  if (apex.z() > 0.0) return fail(TrilaterationStatus::AboveBase, m_apex);

  // The other two: two anchors and the apex, the third radius being the rigid platform side.
  struct Candidates {
    Eigen::Vector3d below[2];
    int n = 0;
  };
  auto solveVertex = [&](const std::array<int, 2>& w, const Eigen::Vector3d& ex, double d,
                         double side, Candidates& out) -> TrilaterationStatus {
    const Eigen::Vector3d& p1 = m_anchor[static_cast<std::size_t>(w[0])];
    const Eigen::Vector3d q = apex - p1;
    const double i = ex.dot(q);
    const Eigen::Vector3d e = q - i * ex;
    const double j = e.norm();
    if (j < kDegenerate_mm) return TrilaterationStatus::Degenerate;
    const Eigen::Vector3d ey = e / j;
    const Eigen::Vector3d ez = ex.cross(ey);
    double cx, cy, cz;
    if (!threeSpheres(l[static_cast<std::size_t>(w[0])], l[static_cast<std::size_t>(w[1])], side, d,
                      i, j, tol, cx, cy, cz))
      return TrilaterationStatus::SpheresDoNotMeet;
    const Eigen::Vector3d foot = p1 + cx * ex + cy * ey;
    const Eigen::Vector3d c0 = foot + cz * ez;
    const Eigen::Vector3d c1 = foot - cz * ez;
    if (c0.z() <= 0.0) out.below[out.n++] = c0;
    // When tangent (cz = 0) c1 is c0: one candidate.
    if (c1.z() <= 0.0 && cz > 0.0) out.below[out.n++] = c1;
    return out.n > 0 ? TrilaterationStatus::Ok : TrilaterationStatus::AboveBase;
  };
  Candidates second, third;
  if (const auto s = solveVertex(m_secondWires, m_secondEx, m_secondD, m_sideApexSecond, second);
      s != TrilaterationStatus::Ok)
    return fail(s, m_second);
  if (const auto s = solveVertex(m_thirdWires, m_thirdEx, m_thirdD, m_sideApexThird, third);
      s != TrilaterationStatus::Ok)
    return fail(s, m_third);

  // eq. 37: of the branches below the base, the pair whose distance matches the platform side.
  double best = std::numeric_limits<double>::infinity();
  int bi = 0, bj = 0;
  for (int a = 0; a < second.n; ++a) {
    for (int b = 0; b < third.n; ++b) {
      const double mismatch = (second.below[a] - third.below[b]).norm() - m_sideSecondThird;
      if (std::abs(mismatch) < std::abs(best)) {
        best = mismatch;
        bi = a;
        bj = b;
      }
    }
  }
  vertexOf(r.vertices_base, m_apex) = apex;
  vertexOf(r.vertices_base, m_second) = second.below[bi];
  vertexOf(r.vertices_base, m_third) = third.below[bj];
  r.vertices_base.PM = (r.vertices_base.A + r.vertices_base.B + r.vertices_base.C) / 3.0;
  r.sideMismatch_mm = best;
  return r;
}

}  // namespace turmell::device
