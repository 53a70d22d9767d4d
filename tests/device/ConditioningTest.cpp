#include "turmell/device/Conditioning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "DeviceTestUtil.h"
#include "EigenMatchers.h"
#include "FiniteDifference.h"
#include "turmell/device/NoiseStudy.h"
#include "turmell/device/PoseEstimator.h"
#include "turmell/device/Trilateration.h"

namespace turmell::device {
namespace {

using test::IsNear;

using Vector9 = Eigen::Matrix<double, 9, 1>;

Eigen::Matrix<double, 9, 1> stack(const kinematics::PlatformPoints& v) {
  Eigen::Matrix<double, 9, 1> x;
  x << v.A, v.B, v.C;
  return x;
}

Eigen::VectorXd lengthVector(const WireLengths& l) {
  return Eigen::Map<const Eigen::VectorXd>(l.data(), kSensorCount);
}

WireLengths lengthsOf(const Eigen::VectorXd& x) {
  WireLengths l{};
  for (int w = 0; w < kSensorCount; ++w) l[static_cast<std::size_t>(w)] = x[w];
  return l;
}

// The stacked vertices of a solve; NaN (which no Jacobian matches) when it failed.
template <typename Solve>
Eigen::VectorXd verticesOf(const Solve& s) {
  if (!s.ok()) return Eigen::VectorXd::Constant(9, std::numeric_limits<double>::quiet_NaN());
  return stack(s.vertices_base);
}

TEST(Conditioning, AnalyticJacobianMatchesFiniteDifferencesOfTheSolver) {
  const DeviceProfile& p = defaultDeviceProfile();
  const AnalyticTrilateration solver(p);
  std::mt19937 rng(23);
  for (int k = 0; k < 10; ++k) {
    const kinematics::PlatformPoints truth = p.verticesAt(test::randomPoseNearHome(p, rng));
    const auto M = analyticJacobian(p, truth);
    ASSERT_TRUE(M.has_value());
    const Eigen::MatrixXd fd = test::centralDifferenceJacobian(
        [&](const Eigen::VectorXd& x) { return verticesOf(solver.solve(lengthsOf(x))); },
        lengthVector(p.lengthsFor(truth)), 1e-5);
    for (int w = 0; w < kSensorCount; ++w)
      EXPECT_THAT(Vector9(fd.col(w)),
                  IsNear(Eigen::Matrix<double, 9, 1>(M->col(w)), 1e-4 * (1 + M->col(w).norm())))
          << "pose " << k << " wire " << w;
  }
}

TEST(Conditioning, LeastSquaresJacobianMatchesFiniteDifferencesOfTheEstimator) {
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseEstimator estimator(p);
  std::mt19937 rng(29);
  for (int k = 0; k < 5; ++k) {
    const Eigen::Isometry3d T = test::randomPoseNearHome(p, rng);
    const auto M = lsqJacobian(p, T);
    ASSERT_TRUE(M.has_value());
    const Eigen::MatrixXd fd = test::centralDifferenceJacobian(
        [&](const Eigen::VectorXd& x) { return verticesOf(estimator.estimate(lengthsOf(x))); },
        lengthVector(p.lengthsAt(T)), 1e-4);
    for (int w = 0; w < kSensorCount; ++w)
      EXPECT_THAT(Vector9(fd.col(w)),
                  IsNear(Eigen::Matrix<double, 9, 1>(M->col(w)), 1e-4 * (1 + M->col(w).norm())))
          << "pose " << k << " wire " << w;
  }
}

TEST(Conditioning, SixWireJacobianMatchesFiniteDifferencesOfTheSixWireEstimator) {
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseEstimator estimator(p);
  std::mt19937 rng(37);
  int compared = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Isometry3d T = test::randomPoseNearHome(p, rng, 15.0, 10.0);
    const WireLengths l = p.lengthsAt(T);
    for (int without = 0; without < kSensorCount; ++without) {
      const auto M = lsqJacobian(p, T, without);
      ASSERT_TRUE(M.has_value()) << "pose " << k << " without " << without;
      EXPECT_EQ(M->col(without).norm(), 0.0);
      // Fewer wires never amplify less (Gauss–Markov again).
      EXPECT_GE(worstVertexGain(p, T, without), worstVertexGain(p, T) * (1 - 1e-9));
      // Where B keeps one wire the six are nearly singular and far from linear over any step
      // the solver resolves (the repair refuses those poses): compared where they are not.
      if (worstVertexGain(p, T, without) > 30.0) continue;
      ++compared;
      PoseOptions six;
      six.withoutSensor = without;
      six.initialGuess = T;
      // Six wires fit exactly, so the solver stops at a residual of about 1e-9 mm, and where a
      // vertex keeps one wire the second-order term grows as the gain squared: 1 % agreement.
      const Eigen::MatrixXd fd = test::centralDifferenceJacobian(
          [&](const Eigen::VectorXd& x) {
            return verticesOf(estimator.estimate(lengthsOf(x), six));
          },
          lengthVector(l), 1e-4);
      for (int w = 0; w < kSensorCount; ++w) {
        if (w == without) continue;
        EXPECT_THAT(Vector9(fd.col(w)),
                    IsNear(Eigen::Matrix<double, 9, 1>(M->col(w)), 1e-2 * (1 + M->col(w).norm())))
            << "pose " << k << " without " << without << " wire " << w;
      }
    }
  }
  EXPECT_GE(compared, 10);
}

// The six-wire amplification over the range a session covers, per wire left out (printed for
// docs/device.md, "Repairing a named wire fault"; some wires leave a pose the six do not fix).
TEST(Conditioning, PrintsTheSixWireAmplificationOverTheGrid) {
  const DeviceProfile& p = defaultDeviceProfile();
  PoseGrid grid;
  grid.step_deg = 5.0;
  std::printf("worst vertex gain over the +-20 deg grid: all seven");
  double all = 0.0;
  for (double a : grid.values1())
    for (double b : grid.values2()) all = std::max(all, worstVertexGain(p, grid.poseAt(p, a, b)));
  std::printf(" %.1f\n", all);
  for (int w = 0; w < kSensorCount; ++w) {
    double worst = 0.0, atHome = worstVertexGain(p, p.T_base_platform_home, w);
    for (double a : grid.values1())
      for (double b : grid.values2())
        worst = std::max(worst, worstVertexGain(p, grid.poseAt(p, a, b), w));
    std::printf("  without %s: at home %.1f, worst %.1f\n",
                p.sensors[static_cast<std::size_t>(w)].id.toStdString().c_str(), atHome, worst);
    EXPECT_GE(worst, all);
  }
}

TEST(Conditioning, VertexCIsTheBadlyConditionedOneAtHome) {
  const DeviceProfile& p = defaultDeviceProfile();
  const Conditioning c = conditioningAt(p, p.T_base_platform_home);
  ASSERT_TRUE(c.analyticValid && c.lsqValid);
  // The reported weakness of this design: C amplifies wire errors by tens.
  EXPECT_GT(c.analytic[2].worst, 10.0);
  EXPECT_GT(c.analytic[2].worst, 3.0 * c.analytic[0].worst);
  for (const VertexGain& g : c.analytic) {
    EXPECT_GE(g.perWire, g.worst);                   // ‖M‖_F ≥ σ_max
    EXPECT_LE(g.perWire, std::sqrt(3.0) * g.worst);  // rank ≤ 3
  }
}

TEST(Conditioning, LeastSquaresNeverAmplifiesMoreThanTheAnalyticMethod) {
  // Gauss–Markov: to first order both are unbiased linear estimators of the vertices from the
  // same seven lengths, and the least-squares one has the smallest covariance, so per vertex
  // both its Frobenius norm and its largest singular value are at most the analytic ones.
  const DeviceProfile& p = defaultDeviceProfile();
  std::mt19937 rng(31);
  for (int k = 0; k < 200; ++k) {
    const Conditioning c = conditioningAt(p, test::randomPoseNearHome(p, rng));
    ASSERT_TRUE(c.analyticValid && c.lsqValid);
    for (int v = 0; v < 3; ++v) {
      const auto i = static_cast<std::size_t>(v);
      EXPECT_LE(c.lsq[i].perWire, c.analytic[i].perWire * (1 + 1e-9)) << k << " " << v;
      EXPECT_LE(c.lsq[i].worst, c.analytic[i].worst * (1 + 1e-9)) << k << " " << v;
    }
  }
}

TEST(Conditioning, SingularAnalyticSystemHasNoJacobian) {
  // A in the plane of its anchors: the three wire normals lie in that plane, the system is
  // singular (the apex height is not determined to first order).
  const DeviceProfile& p = defaultDeviceProfile();
  kinematics::PlatformPoints v = p.homeVertices_base();
  v.A.z() = 0.0;
  EXPECT_FALSE(analyticJacobian(p, v).has_value());
}

TEST(PoseGrid, IsAProductOfExponentialsAboutTheHomePose) {
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseGrid grid;
  EXPECT_THAT(grid.poseAt(p, 0, 0).matrix(), IsNear(p.T_base_platform_home.matrix(), 1e-12));
  // A point on the first axis does not move under θ1.
  const Eigen::Isometry3d T = grid.poseAt(p, 15, 0) * p.T_base_platform_home.inverse();
  EXPECT_THAT(Eigen::Vector3d(T * grid.axis1.point_mm), IsNear(grid.axis1.point_mm, 1e-12));
  const Eigen::AngleAxisd aa(T.linear());
  EXPECT_NEAR(aa.angle(), geometry::degToRad(15.0), 1e-12);
  EXPECT_EQ(grid.values1().size(), 9u);  // −20:5:20
}

TEST(ConditioningMap, CoversTheGridInOrder) {
  const DeviceProfile& p = defaultDeviceProfile();
  PoseGrid grid;
  grid.theta1 = {-10, 10};
  grid.theta2 = {0, 7};
  grid.step_deg = 5;
  const auto cells = conditioningMap(p, grid);
  ASSERT_EQ(cells.size(), 5u * 3u);  // θ1 −10, −5, 0, 5, 10; θ2 0, 5, 7
  EXPECT_DOUBLE_EQ(cells[0].theta1_deg, -10);
  EXPECT_DOUBLE_EQ(cells[2].theta2_deg, 7);
  for (const ConditioningCell& c : cells) {
    EXPECT_TRUE(c.conditioning.lsqValid);
    const Conditioning direct = conditioningAt(p, grid.poseAt(p, c.theta1_deg, c.theta2_deg));
    EXPECT_DOUBLE_EQ(direct.lsq[2].worst, c.conditioning.lsq[2].worst);
  }
}

TEST(NoiseStudy, LeastSquaresBeatsTheAnalyticMethodAtHalfAMillimetre) {
  const DeviceProfile& p = defaultDeviceProfile();
  NoiseStudyOptions options;
  options.sigma_mm = 0.5;
  options.samplesPerPose = 100;
  options.grid.theta1 = {-10, 10};
  options.grid.theta2 = {-10, 10};
  options.grid.step_deg = 10;
  const NoiseStudy study = runNoiseStudy(p, options);
  ASSERT_EQ(study.cells.size(), 9u);
  EXPECT_EQ(study.samples, 900);
  EXPECT_EQ(study.lsqFailures, 0);
  // C gains the most; the total error is smaller with least squares.
  EXPECT_LT(study.lsqRms_mm[2], study.analyticRms_mm[2]);
  const double analyticTotal =
      std::hypot(study.analyticRms_mm[0], study.analyticRms_mm[1], study.analyticRms_mm[2]);
  const double lsqTotal = std::hypot(study.lsqRms_mm[0], study.lsqRms_mm[1], study.lsqRms_mm[2]);
  EXPECT_LT(lsqTotal, analyticTotal);
  // The Monte-Carlo error agrees with the first-order prediction at home (within sampling
  // error and the nonlinearity of the badly conditioned C).
  const Conditioning home = conditioningAt(p, p.T_base_platform_home);
  const NoiseCell& centre = study.cells[4];
  ASSERT_DOUBLE_EQ(centre.theta1_deg, 0.0);
  ASSERT_DOUBLE_EQ(centre.theta2_deg, 0.0);
  EXPECT_NEAR(centre.lsqRms_mm[0] / (0.5 * home.lsq[0].perWire), 1.0, 0.25);
  EXPECT_NEAR(centre.lsqRms_mm[2] / (0.5 * home.lsq[2].perWire), 1.0, 0.25);
}

TEST(NoiseStudy, ProgressCanCancel) {
  NoiseStudyOptions options;
  options.samplesPerPose = 5;
  int calls = 0;
  options.progress = [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, 81);
    return done < 3;
  };
  const NoiseStudy study = runNoiseStudy(defaultDeviceProfile(), options);
  EXPECT_TRUE(study.cancelled);
  EXPECT_EQ(study.cells.size(), 3u);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace turmell::device
