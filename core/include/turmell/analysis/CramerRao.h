#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "turmell/analysis/Poses.h"
#include "turmell/analysis/TwoAxisModel.h"

// The Cramér–Rao bound of the two-axis PoE estimation problem: the smallest covariance any
// unbiased estimator of the axes can reach from samples at the given (θ1, θ2) with isotropic
// Gaussian noise σ on each vertex coordinate. Computed numerically from the Fisher information
// σ⁻² JᵀJ of all unknowns (axes, neutral vertices, every moving sample's θ), with the θ and
// neutral-vertex nuisance parameters eliminated by the Schur complement.
namespace turmell::analysis {

struct AxisBound {
  Eigen::Matrix2d directionCov_rad2;  // in an orthonormal tangent basis of the direction
  Eigen::Matrix2d pointCov_mm2;       // sagittal point (x, z)
  double directionRms_deg = 0.0;      // √trace: RMS angle between estimate and truth
  double pointRms_mm = 0.0;           // √trace: RMS distance of the sagittal points
};

struct CramerRaoBound {
  AxisBound tc;
  AxisBound st;
};

// `trials` and `angles_deg` describe each sample (neutral samples must have zero angles).
// No value if the information matrix is singular (the design cannot identify the axes).
std::optional<CramerRaoBound> cramerRaoBound(const TwoAxisModel& truth,
                                             const std::vector<Trial>& trials,
                                             const std::vector<Eigen::Vector2d>& angles_deg,
                                             double sigma_mm);

}  // namespace turmell::analysis
