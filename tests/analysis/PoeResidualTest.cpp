// The PoE fit's moving-sample residual: the analytic Jacobian the solver uses (MovingSampleCost)
// against Ceres' automatic differentiation of the residual's template definition, at random
// points, with and without a sample's square-root information and a slip offset.
#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <random>
#include <vector>

#include "analysis/PoeResidual.h"

namespace turmell::analysis::detail {
namespace {

struct Point {
  std::vector<std::vector<double>> blocks;
  MovingSampleResidual sample;
};

Point randomPoint(std::mt19937& rng, bool whitened) {
  std::normal_distribution<double> n(0.0, 1.0);
  const auto vec = [&](int size, double scale) {
    std::vector<double> v(static_cast<std::size_t>(size));
    for (double& x : v) x = scale * n(rng);
    return v;
  };
  // Directions near unit length but not exactly (a manifold step leaves them within rounding;
  // the Jacobian is of the ambient coordinates either way).
  const auto direction = [&]() {
    std::vector<double> w = vec(3, 1.0);
    const double norm = Eigen::Map<Eigen::Vector3d>(w.data()).norm() * (1.0 + 0.01 * n(rng));
    for (double& x : w) x /= norm;
    return w;
  };
  Point p;
  p.blocks = {vec(2, 0.4), direction(),  vec(2, 5.0), direction(),
              vec(2, 5.0), vec(9, 60.0), vec(3, 2.0)};
  p.sample.observed = Eigen::Matrix<double, 9, 1>::Random() * 60.0;
  const geometry::Line tc{Eigen::Vector3d(0.0, 0.0, -40.0), Eigen::Vector3d(0.1, -1.0, 0.05)};
  const geometry::Line st{Eigen::Vector3d(10.0, 5.0, -60.0), Eigen::Vector3d(0.8, 0.3, 0.5)};
  p.sample.tc = AxisChart::around(tc);
  p.sample.st = AxisChart::around(st);
  if (whitened) {
    Eigen::Matrix<double, 9, 9> S = Eigen::Matrix<double, 9, 9>::Random() * 0.3;
    S.diagonal().array() += 2.0;
    p.sample.sqrtInformation = S.triangularView<Eigen::Upper>().toDenseMatrix();
  }
  return p;
}

// Residuals and every block's Jacobian of `analytic` and `reference` at the same point agree to
// the rounding of their different operation orders.
void expectSame(const ceres::CostFunction& analytic, const ceres::CostFunction& reference,
                const std::vector<std::vector<double>>& blocks) {
  const std::size_t count = analytic.parameter_block_sizes().size();
  ASSERT_EQ(count, reference.parameter_block_sizes().size());
  std::vector<const double*> parameters;
  for (std::size_t b = 0; b < count; ++b) parameters.push_back(blocks[b].data());
  std::vector<std::vector<double>> ja(count), jr(count);
  std::vector<double*> pa, pr;
  for (std::size_t b = 0; b < count; ++b) {
    ja[b].assign(9 * blocks[b].size(), -7.0);
    jr[b].assign(9 * blocks[b].size(), 7.0);
    pa.push_back(ja[b].data());
    pr.push_back(jr[b].data());
  }
  double ra[9], rr[9];
  ASSERT_TRUE(analytic.Evaluate(parameters.data(), ra, pa.data()));
  ASSERT_TRUE(reference.Evaluate(parameters.data(), rr, pr.data()));
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(ra[i], rr[i], 1e-9 * (1.0 + std::abs(rr[i]))) << i;
  for (std::size_t b = 0; b < count; ++b)
    for (std::size_t i = 0; i < ja[b].size(); ++i)
      EXPECT_NEAR(ja[b][i], jr[b][i], 1e-9 * (1.0 + std::abs(jr[b][i])))
          << "block " << b << " entry " << i;
  // Without Jacobians the residuals are the same.
  double rn[9];
  ASSERT_TRUE(analytic.Evaluate(parameters.data(), rn, nullptr));
  for (int i = 0; i < 9; ++i) EXPECT_EQ(rn[i], ra[i]);
  // A null block (a constant parameter block) is skipped and the others are still written.
  std::vector<double*> some = pa;
  some[0] = nullptr;
  ASSERT_TRUE(analytic.Evaluate(parameters.data(), rn, some.data()));
}

TEST(PoeResidual, AnalyticJacobianEqualsAutomaticDifferentiation) {
  std::mt19937 rng(20261221);
  for (bool whitened : {false, true}) {
    for (int trial = 0; trial < 20; ++trial) {
      SCOPED_TRACE(testing::Message() << (whitened ? "whitened" : "plain") << " point " << trial);
      Point p = randomPoint(rng, whitened);
      const MovingSampleCost analytic(p.sample);
      const ceres::AutoDiffCostFunction<MovingSampleResidual, 9, 2, 3, 2, 3, 2, 9> reference(
          new MovingSampleResidual(p.sample));
      expectSame(analytic, reference, p.blocks);

      const double scale = 0.2 + 0.8 * trial / 20.0;
      const MovingSampleCost shiftedAnalytic(p.sample, scale);
      const ceres::AutoDiffCostFunction<ShiftedMovingResidual, 9, 2, 3, 2, 3, 2, 9, 3>
          shiftedReference(new ShiftedMovingResidual{p.sample, scale});
      expectSame(shiftedAnalytic, shiftedReference, p.blocks);
    }
  }
}

TEST(PoeResidual, ZeroAtTheModelsOwnPrediction) {
  // The observed vertices set to the prediction give a zero residual: the analytic cost
  // evaluates the model it differentiates.
  std::mt19937 rng(7);
  Point p = randomPoint(rng, false);
  std::vector<const double*> parameters;
  for (std::size_t b = 0; b < 6; ++b) parameters.push_back(p.blocks[b].data());
  p.sample.observed.setZero();
  double predicted[9];
  ASSERT_TRUE(MovingSampleCost(p.sample).Evaluate(parameters.data(), predicted, nullptr));
  p.sample.observed = Eigen::Map<Eigen::Matrix<double, 9, 1>>(predicted);
  double r[9];
  ASSERT_TRUE(MovingSampleCost(p.sample).Evaluate(parameters.data(), r, nullptr));
  for (double x : r) EXPECT_EQ(x, 0.0);
  // At θ = 0 the prediction is the neutral vertices themselves.
  p.blocks[0] = {0.0, 0.0};
  parameters[0] = p.blocks[0].data();
  p.sample.observed.setZero();
  ASSERT_TRUE(MovingSampleCost(p.sample).Evaluate(parameters.data(), r, nullptr));
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r[i], p.blocks[5][std::size_t(i)], 1e-12);
}

}  // namespace
}  // namespace turmell::analysis::detail
