#include "turmell/device/PoseEstimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "DeviceTestUtil.h"
#include "EigenMatchers.h"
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
    const double h = 1e-6;
    for (int c = 0; c < 6; ++c) {
      auto perturbed = [&](double s) {
        Eigen::Isometry3d Tp = T;
        Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
        d[c] = s * h;
        Tp.linear() =
            Eigen::AngleAxisd(d.head<3>().norm(), d.head<3>().norm() > 0 ? d.head<3>().normalized()
                                                                         : Eigen::Vector3d::UnitX())
                .matrix() *
            T.linear();
        Tp.translation() += d.tail<3>();
        return p.lengthsAt(Tp);
      };
      const WireLengths plus = perturbed(1.0), minus = perturbed(-1.0);
      for (int w = 0; w < kSensorCount; ++w) {
        const auto i = static_cast<std::size_t>(w);
        EXPECT_NEAR(J(w, c), (plus[i] - minus[i]) / (2 * h), 1e-5) << "wire " << w << " col " << c;
      }
    }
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

TEST(BestRigidPose, RecoversAnExactPose) {
  const DeviceProfile& p = defaultDeviceProfile();
  std::mt19937 rng(17);
  const Eigen::Isometry3d T = test::randomPoseNearHome(p, rng);
  EXPECT_THAT(bestRigidPose(p, p.verticesAt(T)).matrix(), IsNear(T.matrix(), 1e-9));
}

}  // namespace
}  // namespace turmell::device
