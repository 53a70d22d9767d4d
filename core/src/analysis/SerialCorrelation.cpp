#include "analysis/SerialCorrelation.h"

#include <algorithm>
#include <cstddef>

namespace turmell::analysis::detail {
namespace {

constexpr std::size_t kMaxLag = 400;

// Σ rₜ·rₜ₊ₖ over every run long enough for lag k.
double lagProduct(const std::vector<ResidualRun>& runs, std::size_t k) {
  double sum = 0.0;
  for (const ResidualRun& run : runs)
    for (std::size_t t = 0; t + k < run.size(); ++t) sum += run[t].dot(run[t + k]);
  return sum;
}

}  // namespace

double integratedAutocorrelationTime(const std::vector<ResidualRun>& runs) {
  std::size_t longest = 0;
  for (const ResidualRun& run : runs) longest = std::max(longest, run.size());
  const double c0 = lagProduct(runs, 0);
  if (!(c0 > 0.0)) return 1.0;
  // Lags up to half the longest run (beyond that too few pairs remain to say anything) and at
  // most kMaxLag, which keeps the cost linear in the samples; a correlation still positive
  // there is a misfit the residual check reports, and τ is then a lower bound.
  const std::size_t maxLag = std::min(longest / 2, kMaxLag);
  double tau = -1.0;
  double previousPair = 2.0;  // Γ₀ ≤ 1 + ρ₁ ≤ 2
  for (std::size_t m = 0; 2 * m + 1 <= maxLag; ++m) {
    const double rhoEven = m == 0 ? 1.0 : lagProduct(runs, 2 * m) / c0;
    const double pair = rhoEven + lagProduct(runs, 2 * m + 1) / c0;
    if (!(pair > 0.0)) break;
    const double monotone = std::min(pair, previousPair);
    tau += 2.0 * monotone;
    previousPair = monotone;
  }
  return std::max(tau, 1.0);
}

}  // namespace turmell::analysis::detail
