#include "turmell/analysis/ClinicalSummary.h"

#include <utility>

#include "turmell/geometry/TangentBasis.h"
#include "turmell/geometry/Units.h"

namespace turmell::analysis {

QString clinicalQuantityKey(ClinicalQuantity quantity) {
  switch (quantity) {
    case ClinicalQuantity::Dorsiflexion:
      return QStringLiteral("dorsiflexion_deg");
    case ClinicalQuantity::Plantarflexion:
      return QStringLiteral("plantarflexion_deg");
    case ClinicalQuantity::Inversion:
      return QStringLiteral("inversion_deg");
    case ClinicalQuantity::Eversion:
      return QStringLiteral("eversion_deg");
    case ClinicalQuantity::TcAboutX:
      return QStringLiteral("tc_about_x_deg");
    case ClinicalQuantity::TcAboutZ:
      return QStringLiteral("tc_about_z_deg");
    case ClinicalQuantity::StAboutY:
      return QStringLiteral("st_about_y_deg");
    case ClinicalQuantity::StAboutZ:
      return QStringLiteral("st_about_z_deg");
  }
  return {};
}

bool isRangeOfMotion(ClinicalQuantity quantity) {
  return quantity == ClinicalQuantity::Dorsiflexion ||
         quantity == ClinicalQuantity::Plantarflexion || quantity == ClinicalQuantity::Inversion ||
         quantity == ClinicalQuantity::Eversion;
}

RomSense romSense(const Eigen::Vector3d& tcDirection_base, const Eigen::Vector3d& stDirection_base,
                  const AnatomicalOptions& options) {
  Eigen::Matrix3d R =
      options.frame ? options.frame->R_anatomical_base : Eigen::Matrix3d::Identity();
  if (options.side == AnkleSide::Left) R.row(1) *= -1.0;
  // An axis of rotation is a pseudovector: under an improper R it turns as det(R)·R·ω.
  const double parity = R.determinant() < 0.0 ? -1.0 : 1.0;
  RomSense s;
  s.tcReversed = parity * (R * tcDirection_base).y() < 0.0;
  s.stReversed = parity * (R * stDirection_base).x() < 0.0;
  return s;
}

RomEstimate clinicalRom(const RomEstimate& fitted, RomSense sense) {
  RomEstimate r = fitted;
  if (sense.tcReversed) std::swap(r.dorsiflexion, r.plantarflexion);
  if (sense.stReversed) std::swap(r.inversion, r.eversion);
  return r;
}

std::optional<Eigen::Matrix3d> angleCovariance_rad2(const AxisEstimate& a) {
  if (!a.identifiable || !a.directionCovariance_rad2.allFinite() ||
      !a.directionTangentBasis.allFinite())
    return std::nullopt;
  const Eigen::Matrix2d cov = intervalDirectionCovariance_rad2(a);
  return Eigen::Matrix3d(a.directionTangentBasis * cov * a.directionTangentBasis.transpose());
}

std::pair<AngleValue, AngleValue> axisAnglesFromCovariance(
    const Eigen::Vector3d& direction_base, const std::optional<Eigen::Matrix3d>& covariance_rad2,
    bool tc, const AnatomicalOptions& options) {
  const Eigen::Vector3d d = direction_base.normalized();
  // Any orthonormal tangent basis will do: the angles' covariance does not depend on it.
  const auto [t1, t2] = geometry::tangentBasis(d);
  Eigen::Matrix<double, 3, 2> B;
  B << t1, t2;
  const Eigen::Matrix2d sigma =
      covariance_rad2 ? Eigen::Matrix2d(B.transpose() * *covariance_rad2 * B)
                      : Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return axisAngles(d, B, sigma, tc, options);
}

ClinicalSummary clinicalSummary(const FitResult& fit, const AnatomicalOptions& options) {
  ClinicalSummary s;
  s.side = options.side;
  s.frame = options.frame ? AngleFrame::Registration : AngleFrame::Device;
  const RomEstimate rom =
      clinicalRom(fit.rom, romSense(fit.tc.line.direction, fit.st.line.direction, options));
  auto put = [&](ClinicalQuantity q, double value, double ci) { s[q] = ClinicalValue{value, ci}; };
  put(ClinicalQuantity::Dorsiflexion, rom.dorsiflexion.value_deg, rom.dorsiflexion.ci95_deg);
  put(ClinicalQuantity::Plantarflexion, rom.plantarflexion.value_deg, rom.plantarflexion.ci95_deg);
  put(ClinicalQuantity::Inversion, rom.inversion.value_deg, rom.inversion.ci95_deg);
  put(ClinicalQuantity::Eversion, rom.eversion.value_deg, rom.eversion.ci95_deg);
  const AnatomicalAngles a = anatomicalAngles(fit, options);
  put(ClinicalQuantity::TcAboutX, a.tcAboutX.value_deg, a.tcAboutX.ci95_deg);
  put(ClinicalQuantity::TcAboutZ, a.tcAboutZ.value_deg, a.tcAboutZ.ci95_deg);
  put(ClinicalQuantity::StAboutY, a.stAboutY.value_deg, a.stAboutY.ci95_deg);
  put(ClinicalQuantity::StAboutZ, a.stAboutZ.value_deg, a.stAboutZ.ci95_deg);
  return s;
}

}  // namespace turmell::analysis
