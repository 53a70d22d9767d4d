#include "turmell/analysis/AnatomicalAngles.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "turmell/geometry/Units.h"

namespace turmell::analysis {

using geometry::degToRad;
using geometry::radToDeg;

QString ankleSideName(AnkleSide side) {
  return side == AnkleSide::Left ? QStringLiteral("left") : QStringLiteral("right");
}

std::optional<AnkleSide> parseAnkleSide(const QString& name) {
  if (name == QLatin1String("right")) return AnkleSide::Right;
  if (name == QLatin1String("left")) return AnkleSide::Left;
  return std::nullopt;
}

QString angleFrameName(AngleFrame frame) {
  return frame == AngleFrame::Registration ? QStringLiteral("registration")
                                           : QStringLiteral("device");
}

Eigen::Vector3d tcDirectionFromAngles(double aboutX_deg, double aboutZ_deg) {
  return Eigen::AngleAxisd(degToRad(aboutZ_deg), Eigen::Vector3d::UnitZ()) *
         (Eigen::AngleAxisd(degToRad(aboutX_deg), Eigen::Vector3d::UnitX()) *
          Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d stDirectionFromAngles(double aboutY_deg, double aboutZ_deg) {
  return Eigen::AngleAxisd(degToRad(aboutZ_deg), Eigen::Vector3d::UnitZ()) *
         (Eigen::AngleAxisd(degToRad(aboutY_deg), Eigen::Vector3d::UnitY()) *
          Eigen::Vector3d::UnitX());
}

namespace {

// Rz(c)·Rx(a)·ẑ = (sin c sin a, −cos c sin a, cos a): with y ≤ 0 and a ∈ [0°, 180°], sin a ≥ 0
// and cos c ≥ 0 recover a and c uniquely.
Eigen::Vector3d tcRepresentative(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d v = direction.normalized();
  return v.y() > 0.0 ? Eigen::Vector3d(-v) : v;
}

// Rz(d)·Ry(b)·x̂ = (cos d cos b, sin d cos b, −sin b): with x ≥ 0, cos b ≥ 0 and cos d ≥ 0.
Eigen::Vector3d stRepresentative(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d v = direction.normalized();
  return v.x() < 0.0 ? Eigen::Vector3d(-v) : v;
}

// The direction in the frame the angles are read in: the registration's anatomical frame or
// the base frame, then mirrored into the right-ankle convention for a left ankle.
Eigen::Matrix3d readingRotation(const AnatomicalOptions& o) {
  Eigen::Matrix3d R = o.frame ? o.frame->R_anatomical_base : Eigen::Matrix3d::Identity();
  if (o.side == AnkleSide::Left) R.row(1) *= -1.0;  // y → −y after the frame
  return R;
}

}  // namespace

AxisAnglePair tcAnglesOf(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d v = tcRepresentative(direction);
  return {radToDeg(std::acos(std::clamp(v.z(), -1.0, 1.0))), radToDeg(std::atan2(v.x(), -v.y()))};
}

AxisAnglePair stAnglesOf(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d v = stRepresentative(direction);
  return {radToDeg(std::atan2(-v.z(), std::hypot(v.x(), v.y()))),
          radToDeg(std::atan2(v.y(), v.x()))};
}

std::optional<AnatomicalFrame> anatomicalFrame(const Eigen::Vector3d& mmp_base_mm,
                                               const Eigen::Vector3d& mlp_base_mm, AnkleSide side,
                                               const Eigen::Vector3d& shank_base) {
  if (!mmp_base_mm.allFinite() || !mlp_base_mm.allFinite() || !shank_base.allFinite() ||
      shank_base.norm() < 1e-12)
    return std::nullopt;
  const Eigen::Vector3d z = shank_base.normalized();
  const Eigen::Vector3d toRight =
      side == AnkleSide::Right ? mlp_base_mm - mmp_base_mm : mmp_base_mm - mlp_base_mm;
  const Eigen::Vector3d across = toRight - z * z.dot(toRight);
  // At least 1 mm across the shank and 10° from it: else the line names no direction.
  if (across.norm() < 1.0 || across.norm() < std::sin(degToRad(10.0)) * toRight.norm())
    return std::nullopt;
  const Eigen::Vector3d y = across.normalized();
  const Eigen::Vector3d x = y.cross(z);
  AnatomicalFrame f;
  f.R_anatomical_base.row(0) = x.transpose();
  f.R_anatomical_base.row(1) = y.transpose();
  f.R_anatomical_base.row(2) = z.transpose();
  f.origin_base_mm = 0.5 * (mmp_base_mm + mlp_base_mm);
  return f;
}

std::pair<AngleValue, AngleValue> axisAngles(const Eigen::Vector3d& direction_base,
                                             const Eigen::Matrix<double, 3, 2>& tangentBasis,
                                             const Eigen::Matrix2d& covariance_rad2, bool tc,
                                             const AnatomicalOptions& options) {
  const Eigen::Matrix3d R = readingRotation(options);
  const Eigen::Vector3d read = R * direction_base;
  const AxisAnglePair angles = tc ? tcAnglesOf(read) : stAnglesOf(read);
  std::pair<AngleValue, AngleValue> out;
  out.first.value_deg = angles.first_deg;
  out.second.value_deg = angles.second_deg;
  if (!tangentBasis.allFinite() || !covariance_rad2.allFinite()) return out;

  // Gradients on the unit sphere (tangent perturbations keep the norm to first order): a and b
  // both move with −dv_z / √(1 − v_z²); c and d, the azimuths, with (−v_y dv_x + v_x dv_y)/ρ²,
  // ρ the transverse length. The same for either representative's sign (the variance is even).
  const Eigen::Vector3d v = read.normalized();
  const double rho2 = v.x() * v.x() + v.y() * v.y();
  if (rho2 < 1e-24) return out;  // along z: the azimuth is undefined
  Eigen::Matrix<double, 2, 3> G;
  G << 0.0, 0.0, -1.0 / std::sqrt(rho2), -v.y() / rho2, v.x() / rho2, 0.0;
  const Eigen::Matrix2d J = G * R * tangentBasis;  // rad per tangent coordinate
  const Eigen::Matrix2d S = J * covariance_rad2 * J.transpose();
  out.first.ci95_deg = 1.96 * radToDeg(std::sqrt(std::max(S(0, 0), 0.0)));
  out.second.ci95_deg = 1.96 * radToDeg(std::sqrt(std::max(S(1, 1), 0.0)));
  return out;
}

Eigen::Matrix2d intervalDirectionCovariance_rad2(const AxisEstimate& a) {
  Eigen::Matrix2d cov = a.directionCovariance_rad2;
  // The bootstrap widened the direction cone: widen the angles by the same ratio.
  const double cone_deg = radToDeg(radius95(cov));
  if (a.ciFromBootstrap && std::isfinite(cone_deg) && cone_deg > 0.0 &&
      a.directionCi95_deg > cone_deg) {
    const double ratio = a.directionCi95_deg / cone_deg;
    cov *= ratio * ratio;
  }
  return cov;
}

AnatomicalAngles anatomicalAngles(const FitResult& fit, const AnatomicalOptions& options) {
  AnatomicalAngles out;
  out.frame = options.frame ? AngleFrame::Registration : AngleFrame::Device;
  out.side = options.side;
  auto one = [&](const AxisEstimate& a, bool tc, AngleValue* first, AngleValue* second) {
    if (!a.identifiable) return;  // withheld, like the ROM
    const auto [f, s] = axisAngles(a.line.direction, a.directionTangentBasis,
                                   intervalDirectionCovariance_rad2(a), tc, options);
    *first = f;
    *second = s;
  };
  one(fit.tc, true, &out.tcAboutX, &out.tcAboutZ);
  one(fit.st, false, &out.stAboutY, &out.stAboutZ);
  return out;
}

std::span<const PublishedAngle> publishedAxisAngles() {
  // The paper (§2.1.2, Listing 1) builds its model from these means and cites for its data
  // Isman & Inman 1969 (its ref. 82). It prints no spread, so none is given here.
  static constexpr const char* kSource =
      "Isman RE, Inman VT. Anthropometric studies of the human foot and ankle. Bull Prosthet Res "
      "1969;11:97-129, as the Turmell-Meter paper (s2.1.2, Listing 1) uses them; mean only";
  static constexpr std::array<PublishedAngle, 4> kTable{{
      {"tc_about_x_deg", "TC axis angle to the shank axis", "TC: z rotated about x", 80.0,
       std::nullopt, kSource},
      {"tc_about_z_deg", "TC axis transverse-plane deviation", "TC: then rotated about z", -6.0,
       std::nullopt, kSource},
      {"st_about_y_deg", "ST axis inclination above the transverse plane", "ST: x rotated about y",
       41.0, std::nullopt, kSource},
      {"st_about_z_deg", "ST axis medial deviation", "ST: then rotated about z", 23.0, std::nullopt,
       kSource},
  }};
  return kTable;
}

}  // namespace turmell::analysis
