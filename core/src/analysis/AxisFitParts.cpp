#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/AxisFitParts.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"
#include "turmell/kinematics/Twist.h"

// What the circle method and the PoE fit share (AxisFitParts.h).
namespace turmell::analysis::detail {

using geometry::degToRad;
using geometry::radToDeg;

Eigen::Vector3d oriented(const Eigen::Vector3d& w, const Eigen::Vector3d& reference) {
  return w.dot(reference) < 0.0 ? -w : w;
}

kinematics::PlatformPoints meanNeutral(const std::vector<LabelledPose>& poses) {
  kinematics::PlatformPoints m;
  int n = 0;
  for (const LabelledPose& p : poses) {
    if (p.trial != Trial::Neutral) continue;
    m.A += p.points.A;
    m.B += p.points.B;
    m.C += p.points.C;
    ++n;
  }
  m.A /= n;
  m.B /= n;
  m.C /= n;
  m.PM = (m.A + m.B + m.C) / 3.0;
  return m;
}

// The axis of one trial from the screw axes of every sample's motion relative to neutral:
// angle-weighted mean direction and median sagittal point. Good when one joint dominates.
std::optional<geometry::Line> screwEstimate(const std::vector<LabelledPose>& poses, Trial trial,
                                            const kinematics::PlatformPoints& neutral,
                                            const Eigen::Vector3d& reference) {
  std::vector<ScrewAxis> axes;
  double maxAngle = 0.0;
  for (const LabelledPose& p : poses) {
    if (p.trial != trial) continue;
    if (auto s = screwAxis(registerPoints(neutral, p.points))) {
      s->axis.direction = oriented(s->axis.direction, reference);
      maxAngle = std::max(maxAngle, s->angle_rad);
      axes.push_back(*s);
    }
  }
  if (axes.empty()) return std::nullopt;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points;
  for (const ScrewAxis& s : axes) {
    if (s.angle_rad < 0.3 * maxAngle) continue;  // short motions give noisy screw axes
    w += s.angle_rad * s.axis.direction;
    points.push_back(s.axis.point_mm);
  }
  w.normalize();
  // The median of the points closest to the origin, then the line through it along w.
  const geometry::Line line{componentwiseMedian(points), w};
  if (auto p = line.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-3))
    return geometry::Line{*p, w};
  return line;
}

std::optional<TwoAxisModel> circleModel(const std::vector<LabelledPose>& poses, const FitOptions& o,
                                        const kinematics::PlatformPoints& neutral) {
  auto estimate = [&](Trial trial, const Eigen::Vector3d& reference) {
    std::array<std::vector<Eigen::Vector3d>, 4> paths;
    for (const LabelledPose& p : poses) {
      if (p.trial != trial) continue;
      paths[0].push_back(p.points.A);
      paths[1].push_back(p.points.B);
      paths[2].push_back(p.points.C);
      paths[3].push_back(p.points.PM);
    }
    return estimateAxisFromCircles(paths, o.circleMethod, reference);
  };
  const CircleAxisEstimate tc = estimate(Trial::Flexion, o.tcReference);
  const CircleAxisEstimate st = estimate(Trial::Inversion, o.stReference);
  if (!tc.axis || !st.axis) return std::nullopt;
  TwoAxisModel m;
  m.tc = tc.axis->axis;
  m.st = st.axis->axis;
  m.neutral = neutral;
  return m;
}

// A small rotation of `w` by a random angle of up to maxAngle_rad, and a point shift.
geometry::Line perturbed(const geometry::Line& line, std::mt19937_64& rng, double angle_rad,
                         double shift_mm) {
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };
  Eigen::Vector3d axis(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
  axis = (axis - line.direction * line.direction.dot(axis)).normalized();
  const Eigen::Vector3d w =
      kinematics::rotationAboutAxis(axis, angle_rad * (0.5 + 0.5 * uniform())) * line.direction;
  const Eigen::Vector3d d(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
  return geometry::Line{line.point_mm + 2.0 * shift_mm * d, w.normalized()};
}

AxisEstimate describeAxis(const geometry::Line& line, const Eigen::Vector3d& reference) {
  AxisEstimate a;
  a.line.direction = oriented(line.direction.normalized(), reference);
  a.line.point_mm = line.point_mm;
  if (auto p = geometry::Line{line.point_mm, a.line.direction}.intersectPlane(
          Eigen::Vector3d::UnitY(), 0.0, std::sin(degToRad(1.0)))) {
    a.line.point_mm = *p;
  } else {
    a.line.point_mm = a.line.closestPointTo(Eigen::Vector3d::Zero());
    a.sagittalPointValid = false;
  }
  a.plucker = a.line.plucker();
  return a;
}

void fillRanges(FitResult& r, const std::vector<LabelledPose>& poses) {
  double lo1 = 0.0, hi1 = 0.0, lo2 = 0.0, hi2 = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    lo1 = std::min(lo1, r.angles_deg[i].x());
    hi1 = std::max(hi1, r.angles_deg[i].x());
    lo2 = std::min(lo2, r.angles_deg[i].y());
    hi2 = std::max(hi2, r.angles_deg[i].y());
  }
  r.tc.range_deg = hi1 - lo1;
  r.st.range_deg = hi2 - lo2;
  r.rom.dorsiflexion.value_deg = hi1;
  r.rom.plantarflexion.value_deg = -lo1;
  r.rom.inversion.value_deg = hi2;
  r.rom.eversion.value_deg = -lo2;
}

// Indices of the samples holding max θ1, min θ1, max θ2, min θ2 (−1 when the extreme is 0, at
// neutral).
std::array<int, 4> extremeSamples(const std::vector<Eigen::Vector2d>& angles_deg) {
  std::array<int, 4> idx{-1, -1, -1, -1};
  std::array<double, 4> best{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < angles_deg.size(); ++i) {
    const double v[4] = {angles_deg[i].x(), -angles_deg[i].x(), angles_deg[i].y(),
                         -angles_deg[i].y()};
    for (int k = 0; k < 4; ++k) {
      if (v[k] > best[k]) {
        best[k] = v[k];
        idx[k] = static_cast<int>(i);
      }
    }
  }
  return idx;
}

}  // namespace turmell::analysis::detail
