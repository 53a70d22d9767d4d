#include <gtest/gtest.h>

#include <cmath>

#include "EigenMatchers.h"
#include "turmell/device/Conditioning.h"
#include "turmell/device/PoseEstimator.h"
#include "turmell/device/Trilateration.h"

// Paper Table 4: four platform positions and the seven lengths, in cm, printed to three
// significant figures. The positions are the exact forward kinematics of the prototype model
// (ERRATA), so the tolerances here come from the printing alone, carried through the Jacobians:
// half a unit of the last digit for a position, a whole unit for a length, because the lengths
// are sometimes truncated rather than rounded (row 1: l2M2 is 10.865 cm from the printed
// positions, printed 10.8; l2M3 11.976, printed 11.9; elsewhere 15.750 is printed 15.8).
namespace turmell::device {
namespace {

struct Row {
  double lengths_cm[kSensorCount];
  double A_cm[3], B_cm[3], C_cm[3];
};

const Row kTable4[] = {
    {{11.0, 12.6, 12.5, 14.8, 10.8, 15.2, 11.9},
     {-11.7, -1.03, -11.0},
     {5.97, -9.94, -8.93},
     {4.88, 9.90, -10.12}},
    {{10.2, 11.7, 11.6, 15.2, 11.3, 15.5, 12.2},
     {-12.1, -0.85, -10.2},
     {5.57, -9.99, -9.40},
     {4.65, 9.89, -10.4}},
    {{9.40, 10.8, 10.8, 15.6, 11.7, 15.8, 12.5},
     {-12.4, -0.66, -9.39},
     {5.14, -10.0, -9.84},
     {4.39, 9.87, -10.6}},
    {{8.56, 9.89, 9.95, 16.0, 12.2, 16.0, 12.7},
     {-12.7, -0.48, -8.53},
     {4.67, -10.0, -10.2},
     {4.12, 9.86, -10.8}},
};

// Half a unit in the last printed decimal of a value in cm, in mm.
double halfUnit_mm(double value_cm, int decimals) {
  (void)value_cm;
  return 0.5 * std::pow(10.0, -decimals) * 10.0;
}

int decimalsOf(double value_cm) {
  const double a = std::abs(value_cm);
  return a >= 10.0 ? 1 : (a >= 1.0 ? 2 : 3);
}

Eigen::Vector3d mm(const double (&v)[3]) { return 10.0 * Eigen::Vector3d(v[0], v[1], v[2]); }

// ‖rounding of a printed vector‖₂, mm. Three significant figures ("−10.12" has one more).
double roundingNorm(const double (&v)[3], int extraDecimalsForZ = 0) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double h = halfUnit_mm(v[k], decimalsOf(v[k]) + (k == 2 ? extraDecimalsForZ : 0));
    s += h * h;
  }
  return std::sqrt(s);
}

WireLengths lengths_mm(const Row& r) {
  WireLengths l;
  for (int k = 0; k < kSensorCount; ++k) l[static_cast<std::size_t>(k)] = 10.0 * r.lengths_cm[k];
  return l;
}

double lengthRoundingNorm(const Row& r) {
  double s = 0.0;
  for (double v : r.lengths_cm) {
    const double h = 2.0 * halfUnit_mm(v, decimalsOf(v));
    s += h * h;
  }
  return std::sqrt(s);
}

kinematics::PlatformPoints printed(const Row& r) {
  kinematics::PlatformPoints v;
  v.A = mm(r.A_cm);
  v.B = mm(r.B_cm);
  v.C = mm(r.C_cm);
  v.PM = (v.A + v.B + v.C) / 3.0;
  return v;
}

TEST(Table4, PrintedPositionsGiveThePrintedLengths) {
  // Each length is a 1-Lipschitz function of its vertex: the printed lengths and those of the
  // printed positions differ by at most the two roundings.
  const DeviceProfile& p = defaultDeviceProfile();
  for (const Row& row : kTable4) {
    const kinematics::PlatformPoints v = printed(row);
    const WireLengths fromPositions = p.lengthsFor(v);
    const Row& r = row;
    // C's z in row 1 is printed with two decimals (−10.12).
    const double vertexRounding[3] = {roundingNorm(r.A_cm), roundingNorm(r.B_cm),
                                      roundingNorm(r.C_cm, &row == &kTable4[0] ? 1 : 0)};
    for (int k = 0; k < kSensorCount; ++k) {
      const double bound =
          2.0 * halfUnit_mm(r.lengths_cm[k], decimalsOf(r.lengths_cm[k])) +
          vertexRounding[static_cast<int>(p.sensors[static_cast<std::size_t>(k)].vertex)];
      EXPECT_NEAR(fromPositions[static_cast<std::size_t>(k)], 10.0 * r.lengths_cm[k], bound)
          << "row " << (&row - kTable4) + 1 << " wire "
          << p.sensors[static_cast<std::size_t>(k)].id.toStdString();
    }
  }
}

TEST(Table4, ResolvedLengthsReproduceThePositionsWithinTheirRounding) {
  // First-order bound per vertex: (largest singular value of ∂vertex/∂l) × ‖length rounding‖ +
  // ‖position rounding‖, times 1.5 for the nonlinearity of the badly conditioned C.
  const DeviceProfile& p = defaultDeviceProfile();
  const AnalyticTrilateration analytic(p);
  const PoseEstimator lsq(p);
  for (const Row& row : kTable4) {
    const int n = static_cast<int>(&row - kTable4) + 1;
    const kinematics::PlatformPoints truth = printed(row);
    const TrilaterationResult a = analytic.solve(lengths_mm(row));
    ASSERT_TRUE(a.ok()) << "row " << n << ": " << statusWord(a.status);
    const auto M = analyticJacobian(p, truth);
    ASSERT_TRUE(M.has_value());
    const double dl = lengthRoundingNorm(row);
    const double positionRounding[3] = {roundingNorm(row.A_cm), roundingNorm(row.B_cm),
                                        roundingNorm(row.C_cm, n == 1 ? 1 : 0)};
    for (Vertex v : {Vertex::A, Vertex::B, Vertex::C}) {
      const int i = static_cast<int>(v);
      const Eigen::JacobiSVD<Eigen::Matrix<double, 3, kSensorCount>> svd(M->middleRows<3>(3 * i));
      const double bound = 1.5 * (svd.singularValues()(0) * dl) + positionRounding[i];
      const double error = (vertexOf(a.vertices_base, v) - vertexOf(truth, v)).norm();
      EXPECT_LE(error, bound) << "row " << n << " vertex " << vertexName(v);
      RecordProperty(QStringLiteral("row%1_%2_error_mm").arg(n).arg(vertexName(v)).toStdString(),
                     QString::number(error, 'f', 2).toStdString());
    }
    // The observation: A comes back within 1 mm.
    EXPECT_LT((a.vertices_base.A - truth.A).norm(), 1.0) << "row " << n;

    const PoseEstimate e = lsq.estimate(lengths_mm(row));
    ASSERT_TRUE(e.ok()) << "row " << n << ": " << statusWord(e.status);
    const auto Ml = lsqJacobian(p, e.T_base_platform);
    ASSERT_TRUE(Ml.has_value());
    for (Vertex v : {Vertex::A, Vertex::B, Vertex::C}) {
      const int i = static_cast<int>(v);
      const Eigen::JacobiSVD<Eigen::Matrix<double, 3, kSensorCount>> svd(Ml->middleRows<3>(3 * i));
      const double bound = 1.5 * (svd.singularValues()(0) * dl) + positionRounding[i];
      EXPECT_LE((vertexOf(e.vertices_base, v) - vertexOf(truth, v)).norm(), bound)
          << "lsq row " << n << " vertex " << vertexName(v);
    }
  }
}

}  // namespace
}  // namespace turmell::device
