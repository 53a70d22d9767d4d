#pragma once

#include <Eigen/Core>
#include <utility>

// The one finite-difference check the tests hold analytic Jacobians against: the central
// difference (f(x + h eₖ) − f(x − h eₖ)) / 2h of each coordinate, with an error of O(h²) times
// f's third derivative. f maps an Eigen vector to an Eigen vector (any fixed or dynamic sizes);
// coordinates on a manifold are a perturbation of the point, passed in by f itself (a
// rotation vector applied to a pose, a tangent step of a direction).
namespace turmell::test {

template <typename F>
Eigen::MatrixXd centralDifferenceJacobian(F&& f, const Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    Eigen::VectorXd plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    J.col(k) = (Eigen::VectorXd(f(plus)) - Eigen::VectorXd(f(minus))) / (2.0 * h);
  }
  return J;
}

// The same at x = 0: the Jacobian of a perturbation f(δ) of a point, δ in its tangent space.
template <typename F>
Eigen::MatrixXd centralDifferenceJacobianAtZero(F&& f, Eigen::Index dimension, double h) {
  return centralDifferenceJacobian(std::forward<F>(f), Eigen::VectorXd::Zero(dimension), h);
}

}  // namespace turmell::test
