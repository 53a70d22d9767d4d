// Speed of the pose methods (numbers in docs/device.md come from a Release build).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "turmell/device/Conditioning.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/device/PoseEstimator.h"
#include "turmell/device/Trilateration.h"

namespace {

using namespace turmell;

// Lengths of 1024 poses around home (±20°, ±20 mm) with 0.5 mm noise, like a recording.
const std::vector<device::WireLengths>& samples() {
  static const std::vector<device::WireLengths> s = [] {
    const device::DeviceProfile& p = device::defaultDeviceProfile();
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.5);
    std::vector<device::WireLengths> out;
    const Eigen::Vector3d centre = p.homeVertices_base().PM;
    for (int k = 0; k < 1024; ++k) {
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      motion.translate(centre + 20.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      motion.rotate(Eigen::AngleAxisd(
          0.35 * unit(rng), Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized()));
      motion.translate(-centre);
      device::WireLengths l = p.lengthsAt(motion * p.T_base_platform_home);
      for (double& x : l) x += noise(rng);
      out.push_back(l);
    }
    return out;
  }();
  return s;
}

void BM_AnalyticTrilateration(benchmark::State& state) {
  const device::AnalyticTrilateration solver(device::defaultDeviceProfile());
  const auto& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(s[i]));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AnalyticTrilateration);

void BM_LeastSquaresPose(benchmark::State& state) {
  const device::PoseEstimator estimator(device::defaultDeviceProfile());
  const auto& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimator.estimate(s[i]));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LeastSquaresPose)->Unit(benchmark::kMicrosecond);

void BM_Conditioning(benchmark::State& state) {
  const device::DeviceProfile& p = device::defaultDeviceProfile();
  for (auto _ : state) benchmark::DoNotOptimize(device::conditioningAt(p, p.T_base_platform_home));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Conditioning)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
