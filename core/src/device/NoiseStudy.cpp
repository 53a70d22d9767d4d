#include "turmell/device/NoiseStudy.h"

#include <cmath>
#include <random>

#include "turmell/device/PoseEstimator.h"
#include "turmell/device/Trilateration.h"

namespace turmell::device {

NoiseStudy runNoiseStudy(const DeviceProfile& profile, const NoiseStudyOptions& options) {
  NoiseStudy study;
  const AnalyticTrilateration analytic(profile);
  const PoseEstimator lsq(profile);
  PoseOptions poseOptions;
  poseOptions.wireSigma_mm = options.sigma_mm;
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> noise(0.0, options.sigma_mm);

  std::array<double, 3> sumA{}, sumL{};
  int solvedA = 0, solvedL = 0;
  const std::vector<double> t1 = options.grid.values1();
  const std::vector<double> t2 = options.grid.values2();
  const int total = static_cast<int>(t1.size() * t2.size());
  for (double a : t1) {
    for (double b : t2) {
      const Eigen::Isometry3d T = options.grid.poseAt(profile, a, b);
      const kinematics::PlatformPoints truth = profile.verticesAt(T);
      const WireLengths exact = profile.lengthsFor(truth);
      NoiseCell cell{a, b};
      std::array<double, 3> cellA{}, cellL{};
      int cellSolvedA = 0, cellSolvedL = 0;
      for (int s = 0; s < options.samplesPerPose; ++s) {
        WireLengths l = exact;
        for (double& x : l) x += noise(rng);
        const TrilaterationResult ra = analytic.solve(l);
        if (ra.ok()) {
          ++cellSolvedA;
          for (int v = 0; v < 3; ++v) {
            const double e2 = (vertexOf(ra.vertices_base, static_cast<Vertex>(v)) -
                               vertexOf(truth, static_cast<Vertex>(v)))
                                  .squaredNorm();
            cellA[static_cast<std::size_t>(v)] += e2;
          }
        } else {
          ++cell.analyticFailures;
        }
        const PoseEstimate rl = lsq.estimate(l, poseOptions);
        if (rl.ok()) {
          ++cellSolvedL;
          for (int v = 0; v < 3; ++v) {
            const double e2 = (vertexOf(rl.vertices_base, static_cast<Vertex>(v)) -
                               vertexOf(truth, static_cast<Vertex>(v)))
                                  .squaredNorm();
            cellL[static_cast<std::size_t>(v)] += e2;
          }
        } else {
          ++cell.lsqFailures;
        }
      }
      cell.samples = options.samplesPerPose;
      for (std::size_t v = 0; v < 3; ++v) {
        cell.analyticRms_mm[v] = cellSolvedA > 0 ? std::sqrt(cellA[v] / cellSolvedA) : 0.0;
        cell.lsqRms_mm[v] = cellSolvedL > 0 ? std::sqrt(cellL[v] / cellSolvedL) : 0.0;
        sumA[v] += cellA[v];
        sumL[v] += cellL[v];
      }
      solvedA += cellSolvedA;
      solvedL += cellSolvedL;
      study.samples += cell.samples;
      study.analyticFailures += cell.analyticFailures;
      study.lsqFailures += cell.lsqFailures;
      study.cells.push_back(cell);
      if (options.progress && !options.progress(static_cast<int>(study.cells.size()), total)) {
        study.cancelled = true;
        break;
      }
    }
    if (study.cancelled) break;
  }
  for (std::size_t v = 0; v < 3; ++v) {
    study.analyticRms_mm[v] = solvedA > 0 ? std::sqrt(sumA[v] / solvedA) : 0.0;
    study.lsqRms_mm[v] = solvedL > 0 ? std::sqrt(sumL[v] / solvedL) : 0.0;
  }
  return study;
}

}  // namespace turmell::device
