#pragma once

// How much the fit's residuals' serial correlation widens its confidences.
//
// The covariance σ² (JᵀJ)⁻¹ of a least-squares fit assumes independent residuals. The device
// smooths its counts (an EWMA, α = 0.25 by default) and a moving foot leaves slowly varying
// errors besides, so neighbouring samples' residuals are alike: the data hold fewer independent
// observations than samples, and the covariance is too small by the integrated autocorrelation
// time τ = 1 + 2 Σₖ ρₖ (for an EWMA of white noise, (2 − α) / α = 7). docs/axis-estimation.md,
// "Serially correlated residuals", derives it and gives the coverage measured with it.

#include <Eigen/Core>
#include <vector>

namespace turmell::analysis::detail {

// One run of consecutive samples of a trial, in capture order: each sample's residual vector
// (the nine vertex coordinates, mm or whitened). A sample the robust loss set aside is a zero
// vector, which keeps the lags of the others right.
using ResidualRun = std::vector<Eigen::Matrix<double, 9, 1>>;

// τ of the residuals, pooled over the runs and the nine coordinates: ρₖ = Σ rₜ·rₜ₊ₖ / Σ rₜ·rₜ
// within runs, summed by Geyer's initial monotone sequence (pairs ρ₂ₘ + ρ₂ₘ₊₁ while positive and
// not increasing), so that noise in the far lags does not add up. Never below 1: correlation is
// allowed to widen an interval, not to narrow it. 1 when the residuals are all zero.
double integratedAutocorrelationTime(const std::vector<ResidualRun>& runs);

}  // namespace turmell::analysis::detail
