#include "turmell/device/PoseEstimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "DeviceTestUtil.h"
#include "EigenMatchers.h"
#include "FiniteDifference.h"
#include "device/WireResiduals.h"
#include "turmell/device/Conditioning.h"

namespace turmell::device {
namespace {

using test::IsNear;

// δ = (ω, v) with T_estimate = (Exp(ω) R, t + v) for T_true = (R, t).
Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& estimate,
                                      const Eigen::Isometry3d& truth) {
  const Eigen::AngleAxisd aa(estimate.linear() * truth.linear().transpose());
  Eigen::Matrix<double, 6, 1> d;
  d.head<3>() = aa.axis() * aa.angle();
  d.tail<3>() = estimate.translation() - truth.translation();
  return d;
}

// The estimator's analytic Jacobian (device/WireResiduals.h) against central differences of its
// own residuals, at the identity chart point ω = 0, at small and at large ω (up to 0.8 rad, far
// beyond a solver step), with one wire left out.
TEST(PoseEstimator, TheWireResidualsJacobianMatchesCentralDifferences) {
  const DeviceProfile& p = defaultDeviceProfile();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Isometry3d T0 = test::randomPoseNearHome(p, rng);
    detail::WireResiduals f;
    const WireLengths l = p.lengthsAt(test::randomPoseNearHome(p, rng));
    for (int k = 0; k < kSensorCount; ++k) {
      const auto i = static_cast<std::size_t>(k);
      f.q_rotated[i] = T0.linear() * p.vertex_platform(p.sensors[i].vertex);
      f.anchor[i] = p.sensors[i].anchor_base_mm;
      f.length[i] = l[i];
    }
    f.without = trial % 8 == 7 ? trial % kSensorCount : -1;
    Eigen::Matrix<double, 6, 1> x;
    const double scale = trial == 0 ? 0.0 : (trial < 20 ? 1e-3 : 0.8);
    x << scale * unit(rng), scale * unit(rng), scale * unit(rng), T0.translation();
    x.head<3>() = x.head<3>().norm() > 0.8 ? Eigen::Vector3d(x.head<3>().normalized() * 0.8)
                                           : Eigen::Vector3d(x.head<3>());
    Eigen::Matrix<double, kSensorCount, 1> r;
    Eigen::Matrix<double, kSensorCount, 6> J;
    ASSERT_TRUE(f(x.data(), r.data(), J.data()));
    const auto residuals = [&](const Eigen::VectorXd& y) {
      Eigen::Matrix<double, kSensorCount, 1> out;
      f(y.data(), out.data(), nullptr);
      return Eigen::VectorXd(out);
    };
    const Eigen::MatrixXd numeric = test::centralDifferenceJacobian(residuals, x, 1e-6);
    EXPECT_LT((J - numeric).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, numeric.norm()))
        << "trial " << trial << "\n"
        << J << "\n"
        << numeric;
    if (f.without >= 0) {
      EXPECT_EQ(r[f.without], 0.0);
      EXPECT_TRUE(J.row(f.without).isZero());
    }
  }
}

TEST(PoseEstimator, RecoversRandomPosesExactly) {
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseEstimator estimator(p);
  std::mt19937 rng(11);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Isometry3d T = test::randomPoseNearHome(p, rng);
    const PoseEstimate e = estimator.estimate(p.lengthsAt(T));
    ASSERT_TRUE(e.ok()) << statusWord(e.status);
    EXPECT_TRUE(e.startedFromAnalytic);
    const kinematics::PlatformPoints truth = p.verticesAt(T);
    EXPECT_THAT(e.vertices_base.A, IsNear(truth.A, 1e-6)) << k;
    EXPECT_THAT(e.vertices_base.B, IsNear(truth.B, 1e-6)) << k;
    EXPECT_THAT(e.vertices_base.C, IsNear(truth.C, 1e-6)) << k;
    EXPECT_THAT(e.T_base_platform.linear(), test::IsRotation(1e-12));
    EXPECT_LT(e.rms_mm, 1e-6);
  }
}

TEST(PoseEstimator, ConvergesFromTheHomePoseOrAGivenGuess) {
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseEstimator estimator(p);
  const Eigen::Isometry3d T = Eigen::Translation3d(10, -15, 12) *
                              Eigen::AngleAxisd(0.25, Eigen::Vector3d(1, 1, 0).normalized()) *
                              p.T_base_platform_home;
  PoseOptions options;
  options.initialGuess = p.T_base_platform_home;
  const PoseEstimate e = estimator.estimate(p.lengthsAt(T), options);
  ASSERT_TRUE(e.ok()) << statusWord(e.status);
  EXPECT_FALSE(e.startedFromAnalytic);
  EXPECT_THAT(e.vertices_base.C, IsNear(p.verticesAt(T).C, 1e-6));
}

TEST(PoseEstimator, ResidualsAreModelMinusMeasured) {
  const DeviceProfile& p = defaultDeviceProfile();
  WireLengths l = p.lengthsAt(p.T_base_platform_home);
  l[1] += 2.0;  // one wire inconsistent with a rigid platform
  const PoseEstimate e = PoseEstimator(p).estimate(l);
  ASSERT_TRUE(e.ok());
  const WireLengths model = p.lengthsFor(e.vertices_base);
  double sum = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    EXPECT_NEAR(e.residuals_mm[i], model[i] - l[i], 1e-12);
    sum += e.residuals_mm[i] * e.residuals_mm[i];
  }
  EXPECT_NEAR(e.rms_mm, std::sqrt(sum / kSensorCount), 1e-12);
  EXPECT_GT(e.rms_mm, 0.01);
  // At the minimum the gradient Jᵀr vanishes.
  const Eigen::Matrix<double, kSensorCount, 6> J = lengthJacobian(p, e.T_base_platform);
  const Eigen::Map<const Eigen::Matrix<double, kSensorCount, 1>> r(e.residuals_mm.data());
  EXPECT_LT((J.transpose() * r).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(PoseEstimator, LengthJacobianMatchesFiniteDifferences) {
  const DeviceProfile& p = defaultDeviceProfile();
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Isometry3d T = test::randomPoseNearHome(p, rng);
    const Eigen::Matrix<double, kSensorCount, 6> J = lengthJacobian(p, T);
    // δ = (rotation vector applied on the left, translation), the estimator's parameters.
    const Eigen::MatrixXd fd = test::centralDifferenceJacobianAtZero(
        [&](const Eigen::VectorXd& d) {
          Eigen::Isometry3d Tp = T;
          const Eigen::Vector3d w = d.head<3>();
          Tp.linear() =
              Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? w.normalized() : Eigen::Vector3d::UnitX())
                  .matrix() *
              T.linear();
          Tp.translation() += d.tail<3>();
          const WireLengths l = p.lengthsAt(Tp);
          return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(l.data(), kSensorCount));
        },
        6, 1e-6);
    for (int c = 0; c < 6; ++c)
      for (int w = 0; w < kSensorCount; ++w)
        EXPECT_NEAR(J(w, c), fd(w, c), 1e-5) << "wire " << w << " col " << c;
  }
}

TEST(PoseEstimator, CovariancePredictsTheScatterUnderNoise) {
  // Monte Carlo at home: the sample covariance of the pose error against σ²(JᵀJ)⁻¹.
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseEstimator estimator(p);
  const Eigen::Isometry3d T = p.T_base_platform_home;
  const WireLengths exact = p.lengthsAt(T);
  const double sigma = 0.2;
  PoseOptions options;
  options.wireSigma_mm = sigma;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, sigma);
  const int n = 4000;
  Eigen::Matrix<double, 6, 6> scatter = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> predicted = Eigen::Matrix<double, 6, 6>::Zero();
  for (int k = 0; k < n; ++k) {
    WireLengths l = exact;
    for (double& x : l) x += noise(rng);
    const PoseEstimate e = estimator.estimate(l, options);
    ASSERT_TRUE(e.ok()) << statusWord(e.status);
    ASSERT_TRUE(e.covarianceValid);
    const Eigen::Matrix<double, 6, 1> d = poseError(e.T_base_platform, T);
    scatter += d * d.transpose() / n;
    if (k == 0) predicted = e.covariance;
  }
  // Sampling error of a variance over 4000 samples is about 2 %; allow for the nonlinearity
  // of the badly conditioned directions.
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(scatter(i, i) / predicted(i, i), 1.0, 0.15) << "component " << i;
}

TEST(PoseEstimator, VertexCovarianceAgreesWithTheConditioningJacobian) {
  const DeviceProfile& p = defaultDeviceProfile();
  PoseOptions options;
  options.wireSigma_mm = 0.5;
  const PoseEstimate e = PoseEstimator(p).estimate(p.lengthsAt(p.T_base_platform_home), options);
  ASSERT_TRUE(e.ok() && e.covarianceValid);
  const auto M = lsqJacobian(p, e.T_base_platform);
  ASSERT_TRUE(M.has_value());
  for (Vertex v : {Vertex::A, Vertex::B, Vertex::C}) {
    const int r = 3 * static_cast<int>(v);
    const Eigen::Matrix3d fromJacobian =
        0.25 * M->middleRows<3>(r) * M->middleRows<3>(r).transpose();
    EXPECT_THAT(e.pointCovariance(p.vertex_platform(v)), IsNear(fromJacobian, 1e-9));
  }
}

TEST(PoseEstimator, BadLengthsAreAStatusNotANaN) {
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseEstimator estimator(p);
  WireLengths l = p.lengthsAt(p.T_base_platform_home);
  l[3] = std::numeric_limits<double>::quiet_NaN();
  PoseEstimate e = estimator.estimate(l);
  EXPECT_EQ(e.status, PoseStatus::NonFiniteLength);
  EXPECT_EQ(e.failedSensor, 3);
  EXPECT_TRUE(e.T_base_platform.matrix().allFinite());
  l = p.lengthsAt(p.T_base_platform_home);
  l[5] = 1e4;
  e = estimator.estimate(l);
  EXPECT_EQ(e.status, PoseStatus::LengthOutOfRange);
  EXPECT_EQ(e.failedSensor, 5);
  EXPECT_STREQ(statusWord(e.status), "out_of_range");
}

TEST(PoseEstimator, InfeasibleLengthsStillGiveAFiniteBestFit) {
  // Lengths no rigid platform can meet (A's spheres miss each other): the analytic start fails,
  // the solver starts at home and returns the least-squares compromise, finite, with its RMS.
  const DeviceProfile& p = defaultDeviceProfile();
  WireLengths l = p.lengthsAt(p.T_base_platform_home);
  l[0] = 20.0;
  const PoseEstimate e = PoseEstimator(p).estimate(l);
  EXPECT_FALSE(e.startedFromAnalytic);
  EXPECT_TRUE(e.T_base_platform.matrix().allFinite());
  EXPECT_TRUE(std::isfinite(e.rms_mm));
  EXPECT_GT(e.rms_mm, 1.0);
}

// A named faulty wire (a slack or snag) is left out: at a known pose with wire noise on every
// wire and one wire off by a large offset (10 mm; the simulator's slack reaches 6 mm), the six
// other wires give the true pose within their own noise (the 6-wire covariance), the seven do not.
// Every wire in turn, at poses across the flexion and inversion range (PoseGrid), both signs of the
// offset, where the six wires are well conditioned (worst vertex gain ≤ 20; several wires of A and
// B are not: docs/device.md, "Repairing a named wire fault").
TEST(PoseEstimator, LeavingOutAWireThatReadsWrongRecoversThePose) {
  const DeviceProfile& p = defaultDeviceProfile();
  const PoseEstimator estimator(p);
  std::mt19937 rng(41);
  const double sigma = 0.2;
  std::normal_distribution<double> noise(0.0, sigma);
  const PoseGrid grid;
  int cases = 0, illConditioned = 0;
  for (const auto& [theta1, theta2] :
       {std::pair{0.0, 0.0}, std::pair{20.0, 0.0}, std::pair{-20.0, 0.0}, std::pair{0.0, 15.0},
        std::pair{0.0, -15.0}, std::pair{10.0, -10.0}}) {
    const Eigen::Isometry3d T = grid.poseAt(p, theta1, theta2);
    const kinematics::PlatformPoints truth = p.verticesAt(T);
    for (int w = 0; w < kSensorCount; ++w) {
      if (worstVertexGain(p, T, w) > 20.0) {
        ++illConditioned;
        continue;
      }
      for (const double offset : {-10.0, 10.0}) {
        SCOPED_TRACE(testing::Message() << "pose (" << theta1 << ", " << theta2 << ") wire " << w
                                        << " offset " << offset);
        WireLengths l = p.lengthsAt(T);
        for (double& x : l) x += noise(rng);
        l[static_cast<std::size_t>(w)] += offset;
        PoseOptions all;
        all.wireSigma_mm = sigma;
        const PoseEstimate seven = estimator.estimate(l, all);
        PoseOptions six = all;
        six.withoutSensor = w;  // starts at the home pose
        const PoseEstimate e = estimator.estimate(l, six);
        ASSERT_TRUE(e.ok()) << statusWord(e.status);
        ASSERT_TRUE(e.covarianceValid);
        ASSERT_TRUE(seven.covarianceValid);
        // The left-out wire's residual is its error (model − measured), within the noise of
        // its own length and of the length the six wires predict for it.
        const Eigen::Matrix<double, 1, 6> Jw = lengthJacobian(p, e.T_base_platform).row(w);
        const double predicted =
            std::sqrt((Jw * e.covariance * Jw.transpose())(0, 0) + sigma * sigma);
        EXPECT_NEAR(e.residuals_mm[static_cast<std::size_t>(w)], -offset, 4.5 * predicted);
        double worstSeven = 0.0;
        for (const Vertex v : {Vertex::A, Vertex::B, Vertex::C}) {
          const Eigen::Vector3d q = p.vertex_platform(v);
          // 4.5 σ of the 3-D error norm (σ from the trace of the vertex covariance).
          const double bound = 4.5 * std::sqrt(e.pointCovariance(q).trace());
          EXPECT_LT((vertexOf(e.vertices_base, v) - vertexOf(truth, v)).norm(), bound)
              << "vertex " << vertexName(v);
          worstSeven =
              std::max(worstSeven, (vertexOf(seven.vertices_base, v) - vertexOf(truth, v)).norm() /
                                       std::sqrt(seven.pointCovariance(q).trace()));
        }
        // With the wrong wire in, some vertex is off by more than the seven wires' noise.
        EXPECT_GT(worstSeven, 4.5);
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases + 2 * illConditioned, 6 * kSensorCount * 2);
  EXPECT_GE(cases, 40);
}

TEST(PoseEstimator, ALeftOutWireIsNeitherRangeCheckedNorUsed) {
  const DeviceProfile& p = defaultDeviceProfile();
  const Eigen::Isometry3d T = PoseGrid{}.poseAt(p, 10.0, 5.0);
  WireLengths l = p.lengthsAt(T);
  l[4] = std::numeric_limits<double>::quiet_NaN();
  PoseOptions six;
  six.withoutSensor = 4;
  const PoseEstimate e = PoseEstimator(p).estimate(l, six);
  ASSERT_TRUE(e.ok()) << statusWord(e.status);
  EXPECT_FALSE(e.startedFromAnalytic);
  EXPECT_THAT(e.vertices_base.C, IsNear(p.verticesAt(T).C, 1e-6));
  EXPECT_LT(e.rms_mm, 1e-6);
  l[4] = 1e4;  // out of range
  EXPECT_TRUE(PoseEstimator(p).estimate(l, six).ok());
  EXPECT_EQ(PoseEstimator(p).estimate(l).status, PoseStatus::LengthOutOfRange);
}

TEST(BestRigidPose, RecoversAnExactPose) {
  const DeviceProfile& p = defaultDeviceProfile();
  std::mt19937 rng(17);
  const Eigen::Isometry3d T = test::randomPoseNearHome(p, rng);
  EXPECT_THAT(bestRigidPose(p, p.verticesAt(T)).matrix(), IsNear(T.matrix(), 1e-9));
}

}  // namespace
}  // namespace turmell::device
