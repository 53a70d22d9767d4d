// The integrated autocorrelation time the PoE fit widens its axes' covariance by
// (core/src/analysis/SerialCorrelation.h), against processes whose τ is known in closed form:
// white noise (τ = 1) and a first-order autoregression xₜ = φ xₜ₋₁ + eₜ, τ = (1 + φ) / (1 − φ).
// The device's EWMA of white counts is that process with φ = 1 − α: τ = 7 at α = 0.25.
#include <gtest/gtest.h>

#include <vector>

#include "analysis/PortableNormal.h"
#include "analysis/SerialCorrelation.h"

namespace turmell::analysis::detail {
namespace {

// `count` residual vectors of an AR(1) process per coordinate, started in its stationary state.
ResidualRun autoregression(double phi, std::size_t count, std::uint64_t seed) {
  PortableNormal normal(seed);
  ResidualRun run(count);
  Eigen::Matrix<double, 9, 1> x;
  for (int k = 0; k < 9; ++k) x[k] = normal() / std::sqrt(1.0 - phi * phi);
  for (auto& r : run) {
    for (int k = 0; k < 9; ++k) x[k] = phi * x[k] + normal();
    r = x;
  }
  return run;
}

TEST(SerialCorrelation, WhiteNoiseCountsEverySample) {
  const double tau = integratedAutocorrelationTime({autoregression(0.0, 5000, 1)});
  EXPECT_GE(tau, 1.0);
  EXPECT_LT(tau, 1.15);
}

TEST(SerialCorrelation, TheDevicesEwmaGivesSeven) {
  // α = 0.25: the EWMA yₜ = (1 − α) yₜ₋₁ + α cₜ is an AR(1) with φ = 0.75, τ = 7. 9 × 5000
  // values; the estimate's spread is a few per cent.
  const double tau = integratedAutocorrelationTime({autoregression(0.75, 5000, 2)});
  EXPECT_NEAR(tau, 7.0, 0.7);
}

TEST(SerialCorrelation, AStrongerSmoothingGivesTheLargerTime) {
  const double tau = integratedAutocorrelationTime({autoregression(0.9, 8000, 3)});
  EXPECT_NEAR(tau, 19.0, 2.5);
}

TEST(SerialCorrelation, ShortTrialsPoolTheirLags) {
  // 60 trials of 150 samples each (a session's length): no trial alone says much, together
  // they give τ, and no lag reaches from one trial into the next.
  std::vector<ResidualRun> runs;
  for (std::uint64_t s = 0; s < 60; ++s) runs.push_back(autoregression(0.75, 150, 100 + s));
  EXPECT_NEAR(integratedAutocorrelationTime(runs), 7.0, 1.0);
}

TEST(SerialCorrelation, ASlowMisfitCountsAsCorrelation) {
  // White noise plus an error that changes sign once per trial, as a misfit of a slow motion
  // would: the samples do not average it away, and τ says so.
  std::vector<ResidualRun> runs;
  for (std::uint64_t s = 0; s < 40; ++s) {
    ResidualRun run = autoregression(0.0, 100, 10 + s);
    for (std::size_t t = 0; t < run.size(); ++t)
      run[t] += Eigen::Matrix<double, 9, 1>::Constant(t < run.size() / 2 ? 1.0 : -1.0);
    runs.push_back(run);
  }
  EXPECT_GT(integratedAutocorrelationTime(runs), 5.0);
}

TEST(SerialCorrelation, NeverNarrowsAndIsOneWithoutResiduals) {
  // Alternating residuals (φ < 0) have τ = 1/3 < 1: the interval is not narrowed below σ².
  EXPECT_DOUBLE_EQ(integratedAutocorrelationTime({autoregression(-0.5, 2000, 4)}), 1.0);
  EXPECT_DOUBLE_EQ(
      integratedAutocorrelationTime({ResidualRun(50, Eigen::Matrix<double, 9, 1>::Zero())}), 1.0);
  EXPECT_DOUBLE_EQ(integratedAutocorrelationTime({}), 1.0);
}

}  // namespace
}  // namespace turmell::analysis::detail
