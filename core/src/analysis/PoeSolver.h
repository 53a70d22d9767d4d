#pragma once

#include <Eigen/Core>
#include <QString>
#include <array>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/Poses.h"
#include "turmell/analysis/TwoAxisModel.h"

// The Ceres two-axis product-of-exponentials solve behind fitAnkleAxes (private to the area).
namespace turmell::analysis::detail {

// Gaussian prior terms on the four axis angles of AnatomicalAngles.h (tc_about_x, tc_about_z,
// st_about_y, st_about_z of the directions, base frame, mirrored y → −y first when mirrorY). Each
// adds the residual weight·(angle − mean) to the problem: weight = σ/SD so that it is in the
// data residuals' units (mm, or whitened), and ½Σr² stays −log posterior times σ². Weight 0: no
// term.
struct AnglePriorTerms {
  std::array<double, 4> mean_rad{};
  std::array<double, 4> weight{};
  bool mirrorY = false;
};

struct PoeSolveInput {
  const std::vector<LabelledPose>* poses = nullptr;
  std::vector<int> indices;                      // which poses enter the problem
  TwoAxisModel start;                            // initial axes and neutral vertices
  std::vector<Eigen::Vector2d> startAngles_rad;  // per index (ignored for neutral poses)
  bool robustLoss = false;
  double robustScale_mm = 3.0;
  int maxIterations = 100;
  bool computeCovariance = false;
  std::vector<int> covarianceAngles;     // positions in `indices` whose θ covariance is wanted
  std::function<bool()> keepGoing;       // false cancels
  std::optional<AnglePriorTerms> prior;  // MAP: the prior enters the cost and the covariance
};

struct PoeSolveOutput {
  bool usable = false;
  bool cancelled = false;
  TwoAxisModel model;
  std::vector<Eigen::Vector2d> angles_rad;  // per index
  // The fitted offset s of each LabelledPose::offsetGroup among the indices (base frame, mm),
  // by group, ascending.
  std::vector<std::pair<int, Eigen::Vector3d>> offsets_mm;
  double initialCost = 0.0;
  double finalCost = 0.0;   // ½ Σ r² (after the loss, if any)
  double sumSquares = 0.0;  // Σ r² without the loss
  // ‖r‖ of each index's 9-vector residual without the loss (mm, or whitened), per index.
  std::vector<double> residualNorms;
  std::vector<Eigen::Matrix<double, 9, 1>> residuals;  // the 9-vectors themselves, per index
  int residualCount = 0;
  int tangentParameterCount = 0;
  int iterations = 0;
  bool converged = false;
  QString termination;
  // Covariances for unit noise variance, (JᵀJ)⁻¹ at the solution: per axis the direction in the
  // tangent basis beside it (rad²) and the sagittal point (x, z) (mm²); per requested θ, rad².
  bool covarianceOk = false;
  Eigen::Matrix2d tcDirectionCov, tcPointCov, stDirectionCov, stPointCov;
  // Orthonormal columns ⟂ the solved direction (base frame) such that the direction is
  // normalize(ω + B·u) to first order, u the coordinates of the covariance above.
  Eigen::Matrix<double, 3, 2> tcDirectionBasis, stDirectionBasis;
  bool tcPointValid = true;
  bool stPointValid = true;
  std::vector<Eigen::Matrix2d> angleCov_rad2;  // per covarianceAngles entry
};

PoeSolveOutput solvePoe(const PoeSolveInput& input);

}  // namespace turmell::analysis::detail
