#pragma once

#include <Eigen/Core>
#include <QString>
#include <vector>

#include "turmell/device/ImuCrossCheck.h"

// A base slip re-expressed instead of left out (docs/device.md, "Re-expressing a slipped
// base"). The wires measure the platform from the base where it is: after the base moved on the
// shank by S (its pose in the base frame of the trial's start), a vertex the wires put at p is at
// R_S·p + t_S in the start's frame. The base gyro gives R_S sample by sample
// (ImuOrientationTrack::R_start_base); nothing measures t_S (the accelerometers would need a
// double integration over seconds). A slip on soft tissue is one rigid motion about one screw
// axis, and over a few degrees its translation grows with the angle turned:
//   t(φ) = (I − R(φ))·c + φ·h·ω ≈ φ·(ω × c + h·ω)   to within φ²·|c|/2
// (0.14 mm for 3° about an axis 100 mm away), so t_S ≈ f·s, f the slip's progress (its rotation
// along the largest rotation's axis, over that angle) and s the translation at the largest
// rotation: one unknown 3-vector per trial, which the axis fit estimates with the axes
// (analysis::LabelledPose::offsetGroup and offsetScale).
namespace turmell::device {

struct SlipReframeOptions {
  // The slip must turn about one axis: where the base has turned by at least `axisCheckFrom` of
  // its largest rotation (and 10 σ of its gyro track), its rotation vector may depart from the
  // largest rotation's axis by at most this angle; otherwise the slip is not re-expressed.
  double maxAxisWander_deg = 20.0;
  double axisCheckFrom = 1.0 / 3.0;
};

struct SlipReframe {
  bool applied = false;
  QString reason;  // why not applied: one line
  // Per sample, in the trial's order: the rotation that takes the wires' frame back to the
  // start's (identity where not applied), the slip's progress f, and whether the sample stays
  // out of the fit all the same (the wire test flagged it).
  std::vector<Eigen::Matrix3d> R_start_base;
  std::vector<double> progress;
  std::vector<bool> leftOut;
  Eigen::Vector3d axis_base = Eigen::Vector3d::UnitX();  // the largest rotation's axis
  double rotation_deg = 0.0;                             // and its angle
  double axisWander_deg = 0.0;                           // the largest departure checked
  int reframed = 0;                                      // samples re-expressed and used
  int leftOutCount = 0;
};

// The re-expression of a checked trial whose only faults are base slips (crossCheckTrial's
// result for the trial's samples). Not applied, with the reason, when the check found no slip,
// found a wire fault or an unnamed disagreement as well, or the base turned about more than one
// axis. Never throws.
SlipReframe reframeBaseSlip(const ImuCrossCheck& check, const SlipReframeOptions& options = {});

}  // namespace turmell::device
