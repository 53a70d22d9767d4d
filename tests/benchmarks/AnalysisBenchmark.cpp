// Speed of the axis estimation: the PoE fit at session size (20 neutral + 2 × 200 samples) and at
// 20 000 samples, the circle method (with its bootstrap), inverse kinematics, a geodesic and the
// ROM outline. One core (the fit runs single-threaded). Numbers in docs/axis-estimation.md come
// from a Release build.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/Manifold.h"
#include "turmell/analysis/Simulator.h"

namespace {

using namespace turmell::analysis;

Simulation session(int perTrial) {
  SimulationOptions o;
  o.neutralSamples = 20;
  o.flexionSamples = perTrial;
  o.inversionSamples = perTrial;
  return simulateTrials(o);
}

void BM_PoeFit(benchmark::State& state) {
  const Simulation sim = session(static_cast<int>(state.range(0)));
  FitOptions options;
  options.computeCovariance = state.range(1) != 0;
  for (auto _ : state) {
    const FitResult r = fitAnkleAxes(sim.poses, options);
    if (!r.ok()) state.SkipWithError("fit failed");
    benchmark::DoNotOptimize(r.tc.line.direction);
  }
  state.counters["samples"] = static_cast<double>(sim.poses.size());
}
// 20 + 2 × 200 = 420 samples; 20 + 2 × 9990 = 20 000 samples. Second argument: covariance. The
// 20 000-sample fit is timed over 3 runs; CTest's smoke run (TURMELL_BENCHMARK_SMOKE) makes one,
// which is enough to show it still works and saves CI half a minute under the sanitizers.
BENCHMARK(BM_PoeFit)->Args({200, 1})->Args({200, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PoeFit)
    ->Args({9990, 1})
    ->Args({9990, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(std::getenv("TURMELL_BENCHMARK_SMOKE") ? 1 : 3);

void BM_CircleFit(benchmark::State& state) {
  const Simulation sim = session(200);
  FitOptions options;
  options.method = FitMethod::Circles;
  for (auto _ : state) benchmark::DoNotOptimize(fitAnkleAxes(sim.poses, options).rms_mm);
}
BENCHMARK(BM_CircleFit)->Unit(benchmark::kMillisecond);

void BM_InverseKinematics(benchmark::State& state) {
  const Simulation sim = session(200);
  std::size_t i = 20;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inverseKinematics(sim.truth, sim.poses[i].points));
    i = i + 1 < sim.poses.size() ? i + 1 : 20;
  }
}
BENCHMARK(BM_InverseKinematics)->Unit(benchmark::kMicrosecond);

void BM_Geodesic(benchmark::State& state) {
  const Simulation sim = session(20);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        geodesic(sim.truth, {-25.0, -12.0}, {20.0, 15.0}, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_Geodesic)->Arg(64)->Unit(benchmark::kMillisecond);

// The ROM outline of a session's (θ1, θ2), as the results view and the report compute it.
void BM_RomOutline(benchmark::State& state) {
  const Simulation sim = session(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(romOutline(sim.trueAngles_deg).size());
  state.counters["samples"] = static_cast<double>(sim.poses.size());
}
BENCHMARK(BM_RomOutline)->Arg(200)->Arg(9990)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
