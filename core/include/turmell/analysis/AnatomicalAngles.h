#pragma once

#include <Eigen/Core>
#include <QString>
#include <limits>
#include <optional>
#include <span>
#include <utility>

#include "turmell/analysis/AxisFit.h"

// The axes as clinicians read them: the two angles per axis of the paper's parametrisation
// (§2.1.2, Listing 1), exactly the anthropometry keys tc_about_x_deg, tc_about_z_deg,
// st_about_y_deg, st_about_z_deg, with 95 % intervals. Directions in, degrees out; the frame
// (device base or anatomical) and the side are part of the result. Design, sign rule, frame
// construction and measured coverage: docs/axis-estimation.md, "Anatomical angles".
namespace turmell::analysis {

enum class AnkleSide { Right, Left };
QString ankleSideName(AnkleSide side);  // "right", "left"
std::optional<AnkleSide> parseAnkleSide(const QString& name);

enum class AngleFrame { Device, Registration };
QString angleFrameName(AngleFrame frame);  // "device", "registration"

// Listing 1's forward parametrisation (unit vectors, degrees): vTC = Rz(c)·Rx(a)·ẑ and
// vST = Rz(d)·Ry(b)·x̂, the vectors kinematics::AnkleModel builds its axes from.
Eigen::Vector3d tcDirectionFromAngles(double aboutX_deg, double aboutZ_deg);
Eigen::Vector3d stDirectionFromAngles(double aboutY_deg, double aboutZ_deg);

// The exact inverse for lines. TC: the direction is taken with y ≤ 0, then
// a = acos(v_z) ∈ [0°, 180°], c = atan2(v_x, −v_y) ∈ [−90°, 90°]. ST: taken with x ≥ 0, then
// b = asin(−v_z) ∈ [−90°, 90°], d = atan2(v_y, v_x) ∈ [−90°, 90°]. Inverts the forward functions
// exactly for a ∈ (0°, 180°), b, c, d ∈ (−90°, 90°); other angles describe the same line and
// come back as these representatives. Any non-zero length, either sign; right-ankle frame.
struct AxisAnglePair {
  double first_deg = 0.0;   // about x (TC) or about y (ST)
  double second_deg = 0.0;  // about z
};
AxisAnglePair tcAnglesOf(const Eigen::Vector3d& direction);
AxisAnglePair stAnglesOf(const Eigen::Vector3d& direction);

// The anatomical frame of a registration: origin the malleolar midpoint; z the shank direction
// (proximal, unit); y the malleolar line's component ⟂ z, pointing to the subject's right
// (MMP → MLP on a right ankle, MLP → MMP on a left one); x = y × z (posterior). On a foot
// square in the device it is the base frame. No value when the malleoli coincide or their line
// is (nearly) parallel to the shank. Base frame in, mm.
struct AnatomicalFrame {
  Eigen::Matrix3d R_anatomical_base = Eigen::Matrix3d::Identity();  // v_anat = R · v_base
  Eigen::Vector3d origin_base_mm = Eigen::Vector3d::Zero();
};
std::optional<AnatomicalFrame> anatomicalFrame(
    const Eigen::Vector3d& mmp_base_mm, const Eigen::Vector3d& mlp_base_mm, AnkleSide side,
    const Eigen::Vector3d& shank_base = Eigen::Vector3d::UnitZ());

// One angle and the half-width of its 95 % interval, degrees. NaN when withheld (its axis is
// not identifiable) or, for the interval only, when the fit has no covariance.
struct AngleValue {
  double value_deg = std::numeric_limits<double>::quiet_NaN();
  double ci95_deg = std::numeric_limits<double>::quiet_NaN();
};

struct AnatomicalAngles {
  AngleValue tcAboutX;  // TC axis angle to the shank axis
  AngleValue tcAboutZ;  // TC axis transverse-plane deviation
  AngleValue stAboutY;  // ST axis inclination above the transverse plane
  AngleValue stAboutZ;  // ST axis medial deviation
  AngleFrame frame = AngleFrame::Device;
  AnkleSide side = AnkleSide::Right;
};

struct AnatomicalOptions {
  AnkleSide side = AnkleSide::Right;
  std::optional<AnatomicalFrame> frame;  // the registration's; none: the device (base) frame
};

// The four angles of a fit's axes (the ST axis at the neutral pose): each direction turned
// into the chosen frame, mirrored y → −y for a left ankle, and inverted as tcAnglesOf /
// stAnglesOf. Intervals: 1.96 σ by the delta method, the analytic Jacobian of each angle with
// respect to the tangent coordinates of AxisEstimate::directionCovariance_rad2; where the
// fit's direction interval was widened by its bootstrap, the covariance is scaled by the same
// ratio. The registration frame's own error is not in them. An axis that is not identifiable
// gives NaN angles, like the ROM.
AnatomicalAngles anatomicalAngles(const FitResult& fit, const AnatomicalOptions& options = {});

// An axis' direction covariance in its directionTangentBasis (rad²) as the angles' intervals use
// it: scaled by (directionCi95 / cone)² where the parametric bootstrap widened the direction
// cone beyond the covariance's (ciFromBootstrap), as it is otherwise.
Eigen::Matrix2d intervalDirectionCovariance_rad2(const AxisEstimate& axis);

// The same for one axis given directly (base frame) with its tangent covariance: `tc` chooses
// the TC or the ST parametrisation. Both angles and intervals; intervals NaN if the covariance
// or basis is not finite.
std::pair<AngleValue, AngleValue> axisAngles(const Eigen::Vector3d& direction_base,
                                             const Eigen::Matrix<double, 3, 2>& tangentBasis,
                                             const Eigen::Matrix2d& covariance_rad2, bool tc,
                                             const AnatomicalOptions& options = {});

// A published reference value of one angle, in the keys' convention (degrees). `spread_deg` is
// set only where the source states it and we could check it; otherwise the mean stands alone.
struct PublishedAngle {
  const char* key;           // "tc_about_x_deg", ...
  const char* clinicalName;  // "TC axis angle to the shank axis", ...
  const char* paperName;     // how the paper words the rotation
  double mean_deg;
  std::optional<double> spread_deg;  // ± one SD, as published
  const char* source;
};
std::span<const PublishedAngle> publishedAxisAngles();

}  // namespace turmell::analysis
