#pragma once

// The stopping rules the area's small solves (ceres::TinySolver: the geometric circle, inverse
// kinematics, the geodesic) share: they run until a step no longer changes anything at double
// precision, because exact data must come back exact (the tests hold noise-free fits to 1e-6°),
// and a stop at Ceres' default cost threshold (ε, about 1e-8 mm of residual) would not.
namespace turmell::analysis::detail {

template <typename Solver>
void iterateToRounding(Solver& solver, int maxIterations) {
  solver.options.max_num_iterations = maxIterations;
  solver.options.gradient_tolerance = 1e-12;
  solver.options.parameter_tolerance = 1e-12;
  solver.options.function_tolerance = 1e-15;
  solver.options.cost_threshold = 0.0;
}

}  // namespace turmell::analysis::detail
