#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <QLoggingCategory>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "analysis/AnalysisLog.h"
#include "analysis/PoeResidual.h"
#include "analysis/PoeSolver.h"

namespace turmell::analysis::detail {
namespace {

// A neutral sample observes the neutral vertices directly (θ1 = θ2 = 0).
struct NeutralSampleResidual {
  Eigen::Matrix<double, 9, 1> observed;
  std::optional<Eigen::Matrix<double, 9, 9>> sqrtInformation;

  template <typename T>
  bool evaluate(const T* X0, const T* shift, T* residual) const {
    Eigen::Matrix<T, 9, 1> r;
    for (int i = 0; i < 9; ++i) {
      r[i] = X0[i] - T(observed[i]);
      if (shift) r[i] -= shift[i % 3];
    }
    if (sqrtInformation) r = sqrtInformation->cast<T>() * r;
    for (int i = 0; i < 9; ++i) residual[i] = r[i];
    return true;
  }
  template <typename T>
  bool operator()(const T* X0, T* residual) const {
    return evaluate(X0, static_cast<const T*>(nullptr), residual);
  }
};

struct ShiftedNeutralResidual {
  NeutralSampleResidual sample;
  double scale = 0.0;

  template <typename T>
  bool operator()(const T* X0, const T* s, T* residual) const {
    const T shift[3] = {T(scale) * s[0], T(scale) * s[1], T(scale) * s[2]};
    return sample.evaluate(X0, shift, residual);
  }
};

// The anatomical prior on the two directions: the four angles of the paper's parametrisation
// (vTC = Rz(c)·Rx(a)·ẑ, vST = Rz(d)·Ry(b)·x̂; AnatomicalAngles.h) read from the unit directions
// as tcAnglesOf / stAnglesOf do (TC taken with y ≤ 0, ST with x ≥ 0, so either sign of the
// fitted direction reads the same line), each minus its population mean and scaled by σ/SD: in
// the units of the sample residuals, its square adds −log prior (times σ²) to the cost, which
// makes the solution the MAP estimate and the prior part of the information the covariance is
// computed from. The angles are atan2 forms, smooth away from the poles (TC along z, ST along
// z), far from any ankle.
struct AnglePriorResidual {
  AnglePriorTerms terms;

  template <typename T>
  bool operator()(const T* w1, const T* w2, T* residual) const {
    const T my = T(terms.mirrorY ? -1.0 : 1.0);
    T v[3] = {w1[0], my * w1[1], w1[2]};
    if (v[1] > T(0)) {
      for (T& x : v) x = -x;
    }
    T u[3] = {w2[0], my * w2[1], w2[2]};
    if (u[0] < T(0)) {
      for (T& x : u) x = -x;
    }
    const T angles[4] = {atan2(sqrt(v[0] * v[0] + v[1] * v[1]), v[2]), atan2(v[0], -v[1]),
                         atan2(-u[2], sqrt(u[0] * u[0] + u[1] * u[1])), atan2(u[1], u[0])};
    for (int k = 0; k < 4; ++k)
      residual[k] =
          T(terms.weight[std::size_t(k)]) * (angles[k] - T(terms.mean_rad[std::size_t(k)]));
    return true;
  }
};

Eigen::Matrix<double, 9, 1> stack(const kinematics::PlatformPoints& p) {
  Eigen::Matrix<double, 9, 1> v;
  v << p.A, p.B, p.C;
  return v;
}

class CancelCallback : public ceres::IterationCallback {
 public:
  explicit CancelCallback(std::function<bool()> keepGoing) : m_keepGoing(std::move(keepGoing)) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    if (m_keepGoing && !m_keepGoing()) {
      m_cancelled = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool cancelled() const { return m_cancelled; }

 private:
  std::function<bool()> m_keepGoing;
  bool m_cancelled = false;
};

// Ceres logs through glog. The library must not initialise glog (the application may), but its
// warnings must not reach a CLI's stderr: keep only errors.
void quietGlog() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (FLAGS_minloglevel < google::GLOG_ERROR) FLAGS_minloglevel = google::GLOG_ERROR;
  });
}

// Sagittal point (x, z) of the line through q(ab) along w, and whether it exists.
bool sagittalPoint(const AxisChart& chart, const double* w, const double* ab, Eigen::Vector2d* xz) {
  double q[3];
  chart.point(ab, q);
  if (std::abs(w[1]) < 1e-6) return false;
  const double t = -q[1] / w[1];
  *xz = Eigen::Vector2d(q[0] + t * w[0], q[2] + t * w[2]);
  return true;
}

// Jacobian (2×4) of the sagittal point with respect to [direction tangent (2), ab (2)], by
// central differences through the sphere manifold's own Plus, so that it matches the tangent
// space of the covariance.
bool sagittalJacobian(const AxisChart& chart, const double* w, const double* ab,
                      Eigen::Matrix<double, 2, 4>* J) {
  const ceres::SphereManifold<3> sphere;
  Eigen::Vector2d base;
  if (!sagittalPoint(chart, w, ab, &base)) return false;
  for (int j = 0; j < 4; ++j) {
    const double h = j < 2 ? 1e-6 : 1e-4;
    Eigen::Vector2d plus, minus;
    double wp[3], wm[3], abp[2] = {ab[0], ab[1]}, abm[2] = {ab[0], ab[1]};
    if (j < 2) {
      double d[2] = {0.0, 0.0};
      d[j] = h;
      sphere.Plus(w, d, wp);
      d[j] = -h;
      sphere.Plus(w, d, wm);
    } else {
      std::copy(w, w + 3, wp);
      std::copy(w, w + 3, wm);
      abp[j - 2] += h;
      abm[j - 2] -= h;
    }
    if (!sagittalPoint(chart, wp, abp, &plus) || !sagittalPoint(chart, wm, abm, &minus))
      return false;
    J->col(j) = (plus - minus) / (2.0 * h);
  }
  return true;
}

// Tangent size of the shared blocks: two directions (2 each), two chart points (2 each), the
// neutral vertices (9); each offset group (LabelledPose::offsetGroup) adds 3 after them.
constexpr int kAxesAndNeutralTangent = 17;
// Above this many moving samples the covariance comes from the Schur complement of JᵀJ (the
// θ blocks are 2 × 2 and independent given the shared blocks) instead of ceres::Covariance,
// whose sparse QR of the whole Jacobian takes seconds at 20 000 samples. Both give (JᵀJ)⁻¹.
constexpr int kSchurCovarianceAbove = 2000;

// Shared-block covariance G = S⁻¹, S = Σ JgᵀJg − JgᵀJθ (JθᵀJθ)⁻¹ JθᵀJg, from the (robustified)
// Jacobian in tangent coordinates, and the covariance of the requested θ blocks,
// U⁻¹ + U⁻¹ Wᵀ G W U⁻¹ with U = JθᵀJθ, W = JgᵀJθ.
bool schurCovariance(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& ids,
                     ceres::ResidualBlockId priorId, const std::vector<double*>& order,
                     int globalTangent, const std::vector<int>& thetaColumn,
                     const std::vector<int>& wanted, Eigen::MatrixXd* G,
                     std::vector<Eigen::Matrix2d>* angleCov) {
  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = order;
  eval.residual_blocks = ids;
  ceres::CRSMatrix J;
  if (!problem.Evaluate(eval, nullptr, nullptr, nullptr, &J)) return false;
  const int g = globalTangent;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(g, g);
  std::vector<Eigen::Matrix2d> Uinv(wanted.size());
  std::vector<Eigen::MatrixXd> W(wanted.size());
  Eigen::MatrixXd jg(9, g);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    jg.setZero();
    Eigen::Matrix<double, 9, 2> jt = Eigen::Matrix<double, 9, 2>::Zero();
    for (int rr = 0; rr < 9; ++rr) {
      const int row = static_cast<int>(9 * i) + rr;
      for (int k = J.rows[static_cast<std::size_t>(row)];
           k < J.rows[static_cast<std::size_t>(row) + 1]; ++k) {
        const int c = J.cols[static_cast<std::size_t>(k)];
        const double v = J.values[static_cast<std::size_t>(k)];
        if (c < g)
          jg(rr, c) = v;
        else if (thetaColumn[i] >= 0 && c - thetaColumn[i] >= 0 && c - thetaColumn[i] < 2)
          jt(rr, c - thetaColumn[i]) = v;
      }
    }
    S += jg.transpose() * jg;
    if (thetaColumn[i] < 0) continue;
    const Eigen::Matrix2d U = jt.transpose() * jt;
    if (!(U.determinant() > 0.0)) return false;
    const Eigen::Matrix2d Ui = U.inverse();
    const Eigen::MatrixXd w = jg.transpose() * jt;
    S -= w * Ui * w.transpose();
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      if (wanted[k] == static_cast<int>(i)) {
        Uinv[k] = Ui;
        W[k] = w;
      }
    }
  }
  if (priorId != nullptr) {
    // The prior's rows touch only the two directions (the first tangent columns): JᵀJ adds to S.
    ceres::Problem::EvaluateOptions priorEval;
    priorEval.parameter_blocks = order;
    priorEval.residual_blocks = {priorId};
    ceres::CRSMatrix P;
    if (!problem.Evaluate(priorEval, nullptr, nullptr, nullptr, &P)) return false;
    Eigen::MatrixXd jp = Eigen::MatrixXd::Zero(4, g);
    for (int rr = 0; rr < P.num_rows; ++rr) {
      for (int k = P.rows[static_cast<std::size_t>(rr)];
           k < P.rows[static_cast<std::size_t>(rr) + 1]; ++k) {
        const int c = P.cols[static_cast<std::size_t>(k)];
        if (c < g) jp(rr, c) = P.values[static_cast<std::size_t>(k)];
      }
    }
    S += jp.transpose() * jp;
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
  if (ldlt.info() != Eigen::Success ||
      !(ldlt.vectorD().minCoeff() > 1e-12 * ldlt.vectorD().maxCoeff()))
    return false;
  *G = ldlt.solve(Eigen::MatrixXd::Identity(g, g));
  angleCov->clear();
  for (std::size_t k = 0; k < wanted.size(); ++k)
    angleCov->push_back(Uinv[k] + Uinv[k] * W[k].transpose() * (*G) * W[k] * Uinv[k]);
  return G->allFinite();
}

// Direction and sagittal-point covariances from the 8 × 8 tangent covariance of
// (ω1, ab1, ω2, ab2).
bool finishAxisCovariance(const Eigen::Matrix<double, 8, 8>& C, const AxisChart& tcChart,
                          const AxisChart& stChart, const double* w1, const double* ab1,
                          const double* w2, const double* ab2, PoeSolveOutput* out) {
  if (!C.allFinite()) return false;
  out->covarianceOk = true;
  // Ceres' sphere manifold turns the direction by half the norm of its tangent vector (its Plus
  // goes through the half-angle), so angles in radians are half the tangent coordinates.
  out->tcDirectionCov = C.block<2, 2>(0, 0) / 4.0;
  out->stDirectionCov = C.block<2, 2>(4, 4) / 4.0;
  // The manifold's Plus Jacobian at δ = 0 is half an orthonormal tangent basis (times ‖ω‖);
  // with the halved coordinates above, that basis names them.
  const ceres::SphereManifold<3> sphere;
  for (auto [w, basis] : {std::pair{w1, &out->tcDirectionBasis}, {w2, &out->stDirectionBasis}}) {
    Eigen::Matrix<double, 3, 2, Eigen::RowMajor> J;
    sphere.PlusJacobian(w, J.data());
    *basis = 2.0 * J / Eigen::Map<const Eigen::Vector3d>(w).norm();
  }
  Eigen::Matrix<double, 2, 4> J;
  out->tcPointValid = sagittalJacobian(tcChart, w1, ab1, &J);
  out->tcPointCov = out->tcPointValid ? (J * C.block<4, 4>(0, 0) * J.transpose()).eval()
                                      : Eigen::Matrix2d::Constant(std::nan(""));
  out->stPointValid = sagittalJacobian(stChart, w2, ab2, &J);
  out->stPointCov = out->stPointValid ? (J * C.block<4, 4>(4, 4) * J.transpose()).eval()
                                      : Eigen::Matrix2d::Constant(std::nan(""));
  return true;
}

}  // namespace

PoeSolveOutput solvePoe(const PoeSolveInput& in) {
  quietGlog();
  const std::vector<LabelledPose>& poses = *in.poses;
  const AxisChart tcChart = AxisChart::around(in.start.tc);
  const AxisChart stChart = AxisChart::around(in.start.st);

  double w1[3], ab1[2] = {0.0, 0.0}, w2[3], ab2[2] = {0.0, 0.0}, X0[9];
  Eigen::Map<Eigen::Vector3d>{w1} = in.start.tc.direction.normalized();
  Eigen::Map<Eigen::Vector3d>{w2} = in.start.st.direction.normalized();
  Eigen::Map<Eigen::Matrix<double, 9, 1>>{X0} = stack(in.start.neutral);
  std::vector<std::array<double, 2>> theta(in.indices.size());
  for (std::size_t i = 0; i < in.indices.size(); ++i)
    theta[i] = {in.startAngles_rad[i].x(), in.startAngles_rad[i].y()};

  ceres::Problem::Options problemOptions;
  problemOptions.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problemOptions.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problemOptions);
  std::unique_ptr<ceres::LossFunction> loss;
  if (in.robustLoss) loss = std::make_unique<ceres::CauchyLoss>(in.robustScale_mm);
  ceres::SphereManifold<3> sphere;

  auto orderingGroups = std::make_shared<ceres::ParameterBlockOrdering>();
  // One offset block per offset group among the indices (LabelledPose::offsetGroup), started at
  // zero; its tangent columns follow the axes' and the neutral vertices'.
  std::map<int, std::array<double, 3>> offsets;
  for (int index : in.indices) {
    const int group = poses[static_cast<std::size_t>(index)].offsetGroup;
    if (group >= 0) offsets.try_emplace(group, std::array<double, 3>{0.0, 0.0, 0.0});
  }
  const int globalTangent = kAxesAndNeutralTangent + 3 * static_cast<int>(offsets.size());
  std::vector<ceres::ResidualBlockId> residualIds;
  std::vector<int> thetaColumn(in.indices.size(), -1);  // in the tangent Jacobian, see below
  int movingSamples = 0;
  int residuals = 0;
  int tangentParameters = globalTangent;
  for (std::size_t i = 0; i < in.indices.size(); ++i) {
    const LabelledPose& pose = poses[static_cast<std::size_t>(in.indices[i])];
    double* offset = pose.offsetGroup >= 0 ? offsets.at(pose.offsetGroup).data() : nullptr;
    if (pose.trial == Trial::Neutral) {
      NeutralSampleResidual r{stack(pose.points), pose.sqrtInformation};
      if (offset) {
        auto* f = new ceres::AutoDiffCostFunction<ShiftedNeutralResidual, 9, 9, 3>(
            new ShiftedNeutralResidual{std::move(r), pose.offsetScale});
        residualIds.push_back(problem.AddResidualBlock(f, loss.get(), X0, offset));
      } else {
        auto* f = new ceres::AutoDiffCostFunction<NeutralSampleResidual, 9, 9>(
            new NeutralSampleResidual{std::move(r)});
        residualIds.push_back(problem.AddResidualBlock(f, loss.get(), X0));
      }
    } else {
      MovingSampleResidual r{stack(pose.points), pose.sqrtInformation, tcChart, stChart};
      if (offset) {
        auto* f = new MovingSampleCost(std::move(r), pose.offsetScale);
        residualIds.push_back(
            problem.AddResidualBlock(f, loss.get(), theta[i].data(), w1, ab1, w2, ab2, X0, offset));
      } else {
        auto* f = new MovingSampleCost(std::move(r));
        residualIds.push_back(
            problem.AddResidualBlock(f, loss.get(), theta[i].data(), w1, ab1, w2, ab2, X0));
      }
      thetaColumn[i] = globalTangent + 2 * movingSamples++;
      orderingGroups->AddElementToGroup(theta[i].data(), 0);
      tangentParameters += 2;
    }
    residuals += 9;
  }
  problem.SetManifold(w1, &sphere);
  problem.SetManifold(w2, &sphere);
  ceres::ResidualBlockId priorId = nullptr;  // not in residualIds: it is not a sample
  if (in.prior) {
    auto* f = new ceres::AutoDiffCostFunction<AnglePriorResidual, 4, 3, 3>(
        new AnglePriorResidual{*in.prior});
    priorId = problem.AddResidualBlock(f, nullptr, w1, w2);
  }
  for (double* block : {w1, ab1, w2, ab2, X0}) orderingGroups->AddElementToGroup(block, 1);
  for (auto& [group, offset] : offsets) orderingGroups->AddElementToGroup(offset.data(), 1);

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.linear_solver_ordering = orderingGroups;
  options.max_num_iterations = in.maxIterations;
  options.num_threads = 1;  // deterministic, and the benchmarks measure one core
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.function_tolerance = 1e-10;
  options.parameter_tolerance = 1e-10;
  options.gradient_tolerance = 1e-12;
  CancelCallback cancel(in.keepGoing);
  options.callbacks.push_back(&cancel);

  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  PoeSolveOutput out;
  out.cancelled = cancel.cancelled();
  out.initialCost = summary.initial_cost;
  out.finalCost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.termination = QString::fromStdString(summary.BriefReport());
  out.residualCount = residuals;
  out.tangentParameterCount = tangentParameters;
  out.usable = summary.IsSolutionUsable() && !out.cancelled;
  if (!out.usable) return out;

  double q1[3], q2[3];
  tcChart.point(ab1, q1);
  stChart.point(ab2, q2);
  out.model.tc =
      geometry::Line{Eigen::Map<Eigen::Vector3d>(q1), Eigen::Map<Eigen::Vector3d>(w1).normalized()};
  out.model.st =
      geometry::Line{Eigen::Map<Eigen::Vector3d>(q2), Eigen::Map<Eigen::Vector3d>(w2).normalized()};
  const Eigen::Map<Eigen::Matrix<double, 9, 1>> x0(X0);
  out.model.neutral.A = x0.segment<3>(0);
  out.model.neutral.B = x0.segment<3>(3);
  out.model.neutral.C = x0.segment<3>(6);
  out.model.neutral.PM = (out.model.neutral.A + out.model.neutral.B + out.model.neutral.C) / 3.0;
  out.angles_rad.resize(in.indices.size());
  for (std::size_t i = 0; i < in.indices.size(); ++i)
    out.angles_rad[i] = Eigen::Vector2d(theta[i][0], theta[i][1]);
  for (const auto& [group, offset] : offsets)
    out.offsets_mm.emplace_back(group, Eigen::Vector3d(offset[0], offset[1], offset[2]));

  {
    // The residuals without the robust loss (Evaluate applies it unless told not to), for the
    // RMS, the noise estimate and which samples the loss down-weights.
    ceres::Problem::EvaluateOptions eval;
    eval.residual_blocks = residualIds;
    eval.apply_loss_function = false;
    std::vector<double> r;
    double cost = 0.0;
    problem.Evaluate(eval, &cost, &r, nullptr, nullptr);
    out.sumSquares = 2.0 * cost;
    out.residualNorms.resize(in.indices.size());
    out.residuals.resize(in.indices.size());
    for (std::size_t i = 0; i < in.indices.size(); ++i) {
      out.residuals[i] = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(r.data() + 9 * i);
      out.residualNorms[i] = out.residuals[i].norm();
    }
  }

  if (!in.computeCovariance) return out;
  if (movingSamples > kSchurCovarianceAbove) {
    std::vector<double*> order{w1, ab1, w2, ab2, X0};
    for (auto& [group, offset] : offsets) order.push_back(offset.data());
    for (std::size_t i = 0; i < in.indices.size(); ++i)
      if (thetaColumn[i] >= 0) order.push_back(theta[i].data());
    Eigen::MatrixXd G;
    if (!schurCovariance(problem, residualIds, priorId, order, globalTangent, thetaColumn,
                         in.covarianceAngles, &G, &out.angleCov_rad2))
      return out;
    finishAxisCovariance(G.topLeftCorner<8, 8>(), tcChart, stChart, w1, ab1, w2, ab2, &out);
    return out;
  }
  ceres::Covariance::Options covOptions;
  covOptions.num_threads = 1;
  covOptions.algorithm_type = ceres::SPARSE_QR;
  ceres::Covariance covariance(covOptions);
  std::vector<std::pair<const double*, const double*>> blocks;
  const std::vector<const double*> axisBlocks{w1, ab1, w2, ab2};
  for (const double* a : axisBlocks)
    for (const double* b : axisBlocks) blocks.emplace_back(a, b);
  for (int k : in.covarianceAngles)
    blocks.emplace_back(theta[static_cast<std::size_t>(k)].data(),
                        theta[static_cast<std::size_t>(k)].data());
  if (!covariance.Compute(blocks, &problem)) {
    qCInfo(lcAnalysis) << "covariance of the axis parameters is not available (rank-deficient)";
    return out;
  }
  Eigen::Matrix<double, 8, 8, Eigen::RowMajor> C;
  if (!covariance.GetCovarianceMatrixInTangentSpace(axisBlocks, C.data())) return out;
  if (!finishAxisCovariance(C, tcChart, stChart, w1, ab1, w2, ab2, &out)) return out;
  for (int k : in.covarianceAngles) {
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> A;
    const double* t = theta[static_cast<std::size_t>(k)].data();
    if (!covariance.GetCovarianceBlockInTangentSpace(t, t, A.data())) A.setConstant(std::nan(""));
    out.angleCov_rad2.push_back(A);
  }
  return out;
}

}  // namespace turmell::analysis::detail
