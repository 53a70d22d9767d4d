#include <benchmark/benchmark.h>

#include "turmell/kinematics/AnkleModel.h"

namespace {

void BM_ForwardKinematics(benchmark::State& state) {
  const turmell::kinematics::AnkleModel model;
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.platformAt(t, -t));
    t += 0.001;
  }
}
BENCHMARK(BM_ForwardKinematics);

}  // namespace

BENCHMARK_MAIN();
