#include "analysis/PoeResidual.h"

#include <Eigen/Dense>
#include <utility>

#include "turmell/kinematics/Twist.h"

namespace turmell::analysis::detail {
namespace {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

using kinematics::hat;  // [w]×

// rotateAbout(w, q, θ, x) = q + M (x − q), M = c I + s [w]× + (1 − c) w wᵀ, written for the
// ambient w (the formula's, not a normalised one, so that the derivatives are those of the
// template residual).
struct Rotation {
  Vector3 w;
  double c = 1.0, s = 0.0;
  Matrix3 M;

  Rotation(const double* axis, double angle)
      : w(axis[0], axis[1], axis[2]), c(std::cos(angle)), s(std::sin(angle)) {
    M = c * Matrix3::Identity() + s * hat(w) + (1.0 - c) * w * w.transpose();
  }
  // ∂(M v)/∂θ
  Vector3 dAngle(const Vector3& v) const { return -s * v + c * w.cross(v) + s * w * w.dot(v); }
  // ∂(M v)/∂w
  Matrix3 dAxis(const Vector3& v) const {
    return -s * hat(v) + (1.0 - c) * (w.dot(v) * Matrix3::Identity() + w * v.transpose());
  }
};

template <int N>
using Block = Eigen::Map<Eigen::Matrix<double, 9, N, Eigen::RowMajor>>;

}  // namespace

MovingSampleCost::MovingSampleCost(MovingSampleResidual sample) : m_sample(std::move(sample)) {
  set_num_residuals(9);
  *mutable_parameter_block_sizes() = {2, 3, 2, 3, 2, 9};
}

MovingSampleCost::MovingSampleCost(MovingSampleResidual sample, double shiftScale)
    : m_sample(std::move(sample)), m_shiftScale(shiftScale) {
  set_num_residuals(9);
  *mutable_parameter_block_sizes() = {2, 3, 2, 3, 2, 9, 3};
}

bool MovingSampleCost::Evaluate(double const* const* parameters, double* residuals,
                                double** jacobians) const {
  const double* theta = parameters[0];
  const double* ab1 = parameters[2];
  const double* ab2 = parameters[4];
  const double* X0 = parameters[5];
  const Rotation tc(parameters[1], theta[0]);
  const Rotation st(parameters[3], theta[1]);
  Vector3 q1, q2;
  m_sample.tc.point(ab1, q1.data());
  m_sample.st.point(ab2, q2.data());
  Vector3 shift = Vector3::Zero();
  if (m_shiftScale) shift = *m_shiftScale * Eigen::Map<const Vector3>(parameters[6]);

  // Per vertex: v2 = X − q2, u = q2 + M2 v2, v1 = u − q1, p = q1 + M1 v1.
  Eigen::Matrix<double, 9, 1> r;
  Eigen::Matrix<double, 9, 2> dTheta;
  Eigen::Matrix<double, 9, 3> dW1, dW2;
  const Matrix3 M12 = tc.M * st.M;
  for (int k = 0; k < 3; ++k) {
    const Vector3 v2 = Eigen::Map<const Vector3>(X0 + 3 * k) - q2;
    const Vector3 v1 = q2 + st.M * v2 - q1;
    r.segment<3>(3 * k) = q1 + tc.M * v1 - m_sample.observed.segment<3>(3 * k) - shift;
    if (!jacobians) continue;
    dTheta.block<3, 1>(3 * k, 0) = tc.dAngle(v1);
    dTheta.block<3, 1>(3 * k, 1) = tc.M * st.dAngle(v2);
    dW1.block<3, 3>(3 * k, 0) = tc.dAxis(v1);
    dW2.block<3, 3>(3 * k, 0) = tc.M * st.dAxis(v2);
  }
  const auto& S = m_sample.sqrtInformation;
  Eigen::Map<Eigen::Matrix<double, 9, 1>> out(residuals);
  if (S)
    out = *S * r;
  else
    out = r;
  if (!jacobians) return true;

  // Raw (unwhitened) Jacobian of one block, then whitened by the square-root information.
  const auto store = [&](int block, const auto& raw) {
    if (!jacobians[block]) return;
    constexpr int N = std::decay_t<decltype(raw)>::ColsAtCompileTime;
    Block<N> J(jacobians[block]);
    if (S)
      J = *S * raw;
    else
      J = raw;
  };
  // The chart points: ∂p/∂q1 = I − M1, ∂p/∂q2 = M1 (I − M2), the same for every vertex.
  Eigen::Matrix<double, 3, 2> tcPlane, stPlane;
  tcPlane << m_sample.tc.e1, m_sample.tc.e2;
  stPlane << m_sample.st.e1, m_sample.st.e2;
  const Eigen::Matrix<double, 3, 2> dAb1 = (Matrix3::Identity() - tc.M) * tcPlane;
  const Eigen::Matrix<double, 3, 2> dAb2 = (tc.M - M12) * stPlane;
  Eigen::Matrix<double, 9, 2> dAb1s, dAb2s;
  Eigen::Matrix<double, 9, 9> dX = Eigen::Matrix<double, 9, 9>::Zero();
  for (int k = 0; k < 3; ++k) {
    dAb1s.block<3, 2>(3 * k, 0) = dAb1;
    dAb2s.block<3, 2>(3 * k, 0) = dAb2;
    dX.block<3, 3>(3 * k, 3 * k) = M12;
  }
  store(0, dTheta);
  store(1, dW1);
  store(2, dAb1s);
  store(3, dW2);
  store(4, dAb2s);
  store(5, dX);
  if (m_shiftScale) {
    Eigen::Matrix<double, 9, 3> dS;
    for (int k = 0; k < 3; ++k) dS.block<3, 3>(3 * k, 0) = -*m_shiftScale * Matrix3::Identity();
    store(6, dS);
  }
  return true;
}

}  // namespace turmell::analysis::detail
