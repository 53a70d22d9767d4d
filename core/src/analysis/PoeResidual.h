#pragma once

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <cmath>
#include <optional>

#include "turmell/geometry/Line.h"
#include "turmell/geometry/TangentBasis.h"

// The moving-sample residual of the two-axis product-of-exponentials fit (PoeSolver.cpp), private
// to the area: its definition as a template (the reference, differentiated by Ceres' automatic
// differentiation in the tests) and the cost function the solver uses, the same residual with
// its Jacobian written out (tests/analysis/PoeResidualTest.cpp holds the two equal).
namespace turmell::analysis::detail {

// A line with four degrees of freedom: its direction on the unit sphere (a Ceres manifold) and
// a point q = ref + a·e1 + b·e2 in the plane through `ref` normal to the starting direction.
// Sliding the point along the line would be a gauge freedom; this chart removes it and stays
// regular as long as the direction turns less than 90° from its start.
struct AxisChart {
  Eigen::Vector3d ref, e1, e2;

  static AxisChart around(const geometry::Line& line) {
    const auto [e1, e2] = geometry::tangentBasis(line.direction.normalized());
    return AxisChart{line.point_mm, e1, e2};
  }
  template <typename T>
  void point(const T* ab, T* q) const {
    for (int k = 0; k < 3; ++k) q[k] = T(ref[k]) + ab[0] * T(e1[k]) + ab[1] * T(e2[k]);
  }
};

// out = q + R(w, angle)(x − q): rotation of x about the line through q along unit w (eq. 29).
template <typename T>
void rotateAbout(const T* w, const T* q, const T& angle, const T* x, T* out) {
  const T v[3] = {x[0] - q[0], x[1] - q[1], x[2] - q[2]};
  const T c = cos(angle);
  const T s = sin(angle);
  const T wxv[3] = {w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2],
                    w[0] * v[1] - w[1] * v[0]};
  const T wv = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
  for (int k = 0; k < 3; ++k) out[k] = q[k] + v[k] * c + wxv[k] * s + w[k] * wv * (T(1) - c);
}

// One moving sample: the nine coordinates of A, B, C predicted by e^{ξ1θ1} e^{ξ2θ2} applied to
// the neutral vertices, minus the observed ones. The residual is in mm (or whitened by the
// sample's square-root information) so that least squares is maximum likelihood under Gaussian
// vertex noise. Its parameters split into the sample's own θ (eliminated by the Schur
// complement) and the shared axes and neutral vertices.
struct MovingSampleResidual {
  Eigen::Matrix<double, 9, 1> observed;
  std::optional<Eigen::Matrix<double, 9, 9>> sqrtInformation;
  AxisChart tc, st;

  // `shift` (null: none) is added to every observed vertex: see ShiftedMovingResidual.
  template <typename T>
  bool evaluate(const T* theta, const T* w1, const T* ab1, const T* w2, const T* ab2, const T* X0,
                const T* shift, T* residual) const {
    T q1[3], q2[3];
    tc.point(ab1, q1);
    st.point(ab2, q2);
    Eigen::Matrix<T, 9, 1> r;
    for (int v = 0; v < 3; ++v) {
      T u[3], p[3];
      rotateAbout(w2, q2, theta[1], X0 + 3 * v, u);
      rotateAbout(w1, q1, theta[0], u, p);
      for (int k = 0; k < 3; ++k) {
        r[3 * v + k] = p[k] - T(observed[3 * v + k]);
        if (shift) r[3 * v + k] -= shift[k];
      }
    }
    if (sqrtInformation) r = sqrtInformation->cast<T>() * r;
    for (int i = 0; i < 9; ++i) residual[i] = r[i];
    return true;
  }
  template <typename T>
  bool operator()(const T* theta, const T* w1, const T* ab1, const T* w2, const T* ab2, const T* X0,
                  T* residual) const {
    return evaluate(theta, w1, ab1, w2, ab2, X0, static_cast<const T*>(nullptr), residual);
  }
};

// A sample re-expressed after a base slip (LabelledPose::offsetGroup): its true vertices are the
// observed ones plus scale · s, s its group's unknown offset (the slip's translation, base frame,
// mm), one more parameter block shared by the group's samples.
struct ShiftedMovingResidual {
  MovingSampleResidual sample;
  double scale = 0.0;

  template <typename T>
  bool operator()(const T* theta, const T* w1, const T* ab1, const T* w2, const T* ab2, const T* X0,
                  const T* s, T* residual) const {
    const T shift[3] = {T(scale) * s[0], T(scale) * s[1], T(scale) * s[2]};
    return sample.evaluate(theta, w1, ab1, w2, ab2, X0, shift, residual);
  }
};

// MovingSampleResidual (shifted: ShiftedMovingResidual) with an analytic Jacobian. Automatic
// differentiation carries all 21 (24) derivatives through every operation of the two rotations;
// the Jacobian in closed form costs a few 3×3 products per vertex, and the fit spends most of its
// time here. Parameter blocks: θ (2), w1 (3), ab1 (2), w2 (3), ab2 (2), X0 (9)[, s (3)]; w1 and w2
// are the ambient coordinates the sphere manifold maps to its tangent.
class MovingSampleCost final : public ceres::CostFunction {
 public:
  explicit MovingSampleCost(MovingSampleResidual sample);
  MovingSampleCost(MovingSampleResidual sample, double shiftScale);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  MovingSampleResidual m_sample;
  std::optional<double> m_shiftScale;  // set: the seventh block is the group's offset s
};

}  // namespace turmell::analysis::detail
