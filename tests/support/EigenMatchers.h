#pragma once

#include <gmock/gmock.h>

#include <Eigen/Core>
#include <sstream>

// GoogleTest matchers for Eigen values. Example:
//   EXPECT_THAT(p, IsNear(Eigen::Vector3d(1, 2, 3), 1e-9));
namespace turmell::test {

MATCHER_P2(IsNear, expected, tolerance,
           std::string(negation ? "is not" : "is") + " within " +
               ::testing::PrintToString(tolerance) +
               " (max abs difference) of the expected matrix") {
  if (arg.rows() != expected.rows() || arg.cols() != expected.cols()) {
    *result_listener << "shape " << arg.rows() << "x" << arg.cols() << " differs";
    return false;
  }
  const double diff = (arg - expected).cwiseAbs().maxCoeff();
  std::ostringstream s;
  s << "max abs difference " << diff << "\nactual:\n" << arg << "\nexpected:\n" << expected;
  *result_listener << s.str();
  return diff <= tolerance;
}

// The matrix is orthonormal with determinant +1 to within tolerance.
MATCHER_P(IsRotation, tolerance, "is a proper rotation matrix") {
  const Eigen::Matrix3d R = arg;
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = R.determinant();
  *result_listener << "orthogonality error " << orth << ", determinant " << det;
  return orth <= tolerance && std::abs(det - 1.0) <= tolerance;
}

}  // namespace turmell::test
