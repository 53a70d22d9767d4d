// The host side of the device link: decode + calibrate + trilaterate throughput, the latency
// from a frame's last byte to its pose, and the CPU share of the whole live path (simulated
// transport, pipeline, trigger, Qt signals) at 200 Hz.
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <ctime>

#include "turmell/acquisition/DeviceLink.h"
#include "turmell/acquisition/Pipeline.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/acquisition/SimulatedTransport.h"

namespace {

using namespace turmell;
using namespace turmell::acquisition;

const SimulatedRecording& recording() {
  static const SimulatedRecording r = [] {
    SimulatorOptions o;
    o.trial = TrialKind::Session;
    return simulateRecording(o, 30.0);
  }();
  return r;
}

void pipelineThroughput(benchmark::State& state, PoseMethod method) {
  const auto& bytes = recording().bytes;
  PipelineOptions po;
  po.pose = method;
  std::uint64_t frames = 0;
  for (auto _ : state) {
    Pipeline p(device::defaultDeviceProfile(), po);
    PipelineOutput out;
    out.samples.reserve(recording().truth.size());
    for (std::size_t at = 0; at < bytes.size(); at += 4096) {
      p.feed(std::span<const std::uint8_t>(bytes).subspan(
                 at, std::min<std::size_t>(4096, bytes.size() - at)),
             0, out);
      frames += out.samples.size();
      out.clear();
    }
    benchmark::DoNotOptimize(p.counters().posesSolved);
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

void BM_DecodeCalibrateTrilaterate(benchmark::State& state) {
  pipelineThroughput(state, PoseMethod::Analytic);
}
BENCHMARK(BM_DecodeCalibrateTrilaterate)->Unit(benchmark::kMillisecond);

void BM_DecodeCalibrateLeastSquares(benchmark::State& state) {
  pipelineThroughput(state, PoseMethod::LeastSquares);
}
BENCHMARK(BM_DecodeCalibrateLeastSquares)->Unit(benchmark::kMillisecond);

void BM_DecodeCalibrateOnly(benchmark::State& state) {
  pipelineThroughput(state, PoseMethod::None);
}
BENCHMARK(BM_DecodeCalibrateOnly)->Unit(benchmark::kMillisecond);

// From the last byte (the delimiter) of a sample frame to its solved pose.
void latency(benchmark::State& state, PoseMethod method) {
  const auto& r = recording();
  // The wire bytes of each sample frame.
  std::vector<std::vector<std::uint8_t>> frames;
  for (const auto& f : protocol::decodeAll(r.bytes)) {
    if (f.sample() == nullptr) continue;
    frames.emplace_back(
        r.bytes.begin() + static_cast<std::ptrdiff_t>(f.streamOffset),
        r.bytes.begin() + static_cast<std::ptrdiff_t>(f.streamOffset + f.wireBytes));
  }
  PipelineOptions po;
  po.pose = method;
  Pipeline p(device::defaultDeviceProfile(), po);
  PipelineOutput out;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& f = frames[i++ % frames.size()];
    state.PauseTiming();
    out.clear();
    p.feed(std::span<const std::uint8_t>(f).first(f.size() - 1), 0, out);
    state.ResumeTiming();
    p.feed(std::span<const std::uint8_t>(f).last(1), 0, out);
    benchmark::DoNotOptimize(out.samples.back().vertices_base.A);
  }
}

void BM_LastByteToPose(benchmark::State& state) { latency(state, PoseMethod::Analytic); }
BENCHMARK(BM_LastByteToPose)->Unit(benchmark::kMicrosecond);

void BM_LastByteToPoseLeastSquares(benchmark::State& state) {
  latency(state, PoseMethod::LeastSquares);
}
BENCHMARK(BM_LastByteToPoseLeastSquares)->Unit(benchmark::kMicrosecond);

double processCpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

// The live path in real time: simulated device at 200 Hz on its 5 ms timer, DeviceLink with the
// pipeline and the trigger, a slot per sample. Reports the process CPU time over wall time (the
// simulator's own work, which real hardware does not need, is included: an upper bound).
void BM_LivePathCpuShareAt200Hz(benchmark::State& state) {
  const double seconds = static_cast<double>(state.range(0));
  const bool leastSquares = state.range(1) != 0;
  double share = 0.0;
  std::uint64_t samples = 0;
  for (auto _ : state) {
    SimulatorOptions o;
    o.trial = TrialKind::Session;
    o.scriptSeconds = seconds;
    SimulatedTransport transport(o);
    PipelineOptions po;
    po.pose = leastSquares ? PoseMethod::LeastSquares : PoseMethod::Analytic;
    DeviceLink link(o.profile, po);
    std::uint64_t n = 0;
    QObject::connect(&link, &DeviceLink::sampleReady, [&n](const Sample&) { ++n; });
    link.setTransport(&transport);
    link.startStreaming();
    QElapsedTimer wall;
    const double cpu0 = processCpu_s();
    wall.start();
    transport.open();
    QEventLoop loop;
    QTimer::singleShot(static_cast<int>(seconds * 1000.0), &loop, &QEventLoop::quit);
    loop.exec();
    const double cpu = processCpu_s() - cpu0;
    share = cpu / (wall.nsecsElapsed() * 1e-9);
    samples = n;
    transport.close();
  }
  state.counters["cpu_percent"] = share * 100.0;
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_LivePathCpuShareAt200Hz)
    ->Args({5, 0})
    ->Args({5, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
