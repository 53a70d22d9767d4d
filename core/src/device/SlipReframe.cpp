#include "turmell/device/SlipReframe.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "turmell/geometry/Units.h"

namespace turmell::device {

namespace {

// The rotation vector (axis times angle, radians) of a rotation matrix.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace

SlipReframe reframeBaseSlip(const ImuCrossCheck& check, const SlipReframeOptions& options) {
  SlipReframe out;
  const std::size_t n = check.perSample.size();
  out.R_start_base.assign(n, Eigen::Matrix3d::Identity());
  out.progress.assign(n, 0.0);
  out.leftOut.assign(n, false);
  if (!check.available) {
    out.reason = QStringLiteral("the trial was not checked by the IMUs");
    return out;
  }
  const auto isSlip = [](const ImuFault& f) { return f.kind == ImuFaultKind::BaseSlip; };
  if (std::none_of(check.faults.begin(), check.faults.end(), isSlip)) {
    out.reason = QStringLiteral("no base slip");
    return out;
  }
  for (const ImuFault& f : check.faults) {
    if (!isSlip(f)) {
      out.reason = QStringLiteral("the trial has a %1 besides the base slip")
                       .arg(QLatin1String(faultKindWord(f.kind)));
      return out;
    }
  }
  const ImuOrientationTrack& track = check.track;
  if (track.R_start_base.size() != n || track.sigmaBase_deg.size() != n) {
    out.reason = QStringLiteral("the base gyro's track does not cover the trial");
    return out;
  }
  std::vector<Eigen::Vector3d> phi(n);
  std::size_t largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    phi[i] = rotationVector(track.R_start_base[i]);
    if (phi[i].norm() > phi[largest].norm()) largest = i;
  }
  const double phiMax = phi[largest].norm();
  if (!(phiMax > 0.0)) {
    out.reason = QStringLiteral("the base gyro shows no rotation");
    return out;
  }
  const Eigen::Vector3d axis = phi[largest] / phiMax;
  double wander = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = phi[i].norm();
    const double noise = geometry::degToRad(track.sigmaBase_deg[i]);
    if (angle < options.axisCheckFrom * phiMax || angle < 10.0 * noise) continue;
    const double c = std::clamp(phi[i].dot(axis) / angle, -1.0, 1.0);
    wander = std::max(wander, geometry::radToDeg(std::acos(c)));
  }
  out.axis_base = axis;
  out.rotation_deg = geometry::radToDeg(phiMax);
  out.axisWander_deg = wander;
  if (wander > options.maxAxisWander_deg) {
    out.reason = QStringLiteral("the base turned about more than one axis (%1° apart)")
                     .arg(wander, 0, 'f', 0);
    return out;
  }
  out.applied = true;
  for (std::size_t i = 0; i < n; ++i) {
    out.R_start_base[i] = track.R_start_base[i];
    out.progress[i] = phi[i].dot(axis) / phiMax;
    const SampleCheck& s = check.perSample[i];
    out.leftOut[i] = s.checked && s.flagged;
    (out.leftOut[i] ? out.leftOutCount : out.reframed) += 1;
  }
  return out;
}

}  // namespace turmell::device
