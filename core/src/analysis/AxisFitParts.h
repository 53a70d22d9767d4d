#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <random>
#include <vector>

#include "turmell/analysis/AxisFit.h"
#include "turmell/geometry/Line.h"
#include "turmell/kinematics/AnkleModel.h"

namespace turmell::analysis::detail {

struct AnglePriorTerms;

// The parts of fitAnkleAxes (AxisFit.cpp) that its two methods share (AxisFitParts.cpp), and
// the two methods: the circle method (CircleMethod.cpp) and the PoE fit (PoeMethod.cpp).

// `w`, or −`w`, whichever points along `reference`.
Eigen::Vector3d oriented(const Eigen::Vector3d& w, const Eigen::Vector3d& reference);

// The mean platform points of the neutral trial's samples (base frame, mm).
kinematics::PlatformPoints meanNeutral(const std::vector<LabelledPose>& poses);

// The axis of one trial from the screw axes of every sample's motion relative to neutral:
// angle-weighted mean direction and median sagittal point. Good when one joint dominates.
std::optional<geometry::Line> screwEstimate(const std::vector<LabelledPose>& poses, Trial trial,
                                            const kinematics::PlatformPoints& neutral,
                                            const Eigen::Vector3d& reference);

// The two axes by the circle method (one circle fit per movement trial).
std::optional<TwoAxisModel> circleModel(const std::vector<LabelledPose>& poses, const FitOptions& o,
                                        const kinematics::PlatformPoints& neutral);

// A small rotation of `w` by a random angle of up to maxAngle_rad, and a point shift.
geometry::Line perturbed(const geometry::Line& line, std::mt19937_64& rng, double angle_rad,
                         double shift_mm);

// An axis as the result reports it: its direction oriented along `reference`, its point where it
// crosses the sagittal plane y = 0 (else the point nearest the origin, and flagged).
AxisEstimate describeAxis(const geometry::Line& line, const Eigen::Vector3d& reference);

// The axes' ranges and the ROM from r.angles_deg (one per pose).
void fillRanges(FitResult& r, const std::vector<LabelledPose>& poses);

// Indices of the samples holding max θ1, min θ1, max θ2, min θ2 (−1 when the extreme is 0, at
// neutral).
std::array<int, 4> extremeSamples(const std::vector<Eigen::Vector2d>& angles_deg);

// The circle method with its bootstrap confidences.
FitResult fitCircles(const std::vector<LabelledPose>& poses, const FitOptions& o);

// The PoE fit after the checks of fitAnkleAxes: the multi-start, the final solve with its
// covariance, the rule and, where the linearisation is doubtful, the bootstrap. With `prior`
// every solve is a MAP solve (the bootstrap, which refits without it, is then not used), and
// `extraStarts` are tried besides the usual ones.
FitResult fitPoe(const std::vector<LabelledPose>& poses, const FitOptions& o,
                 const AnglePriorTerms* prior, const std::vector<TwoAxisModel>& extraStarts);

}  // namespace turmell::analysis::detail
