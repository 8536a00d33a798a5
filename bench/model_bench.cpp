// Per-design cost of the model: the exact evaluator against the spec's Euler loop.
// Run by scripts/bench (never by ctest); ratios are taken within one run.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/units.hpp"

namespace {

using namespace drivesweep;

constexpr double kDistance16Ft = 16.0 * units::kMetresPerFoot;

// Designs spread over the sweep study's range, so the branch predictor sees real variety.
std::vector<Design> sample_designs() {
  std::vector<Design> out;
  for (double wheel = 1.5; wheel <= 4.5; wheel += 0.25) {
    for (double teeth = 12; teeth <= 40; teeth += 1) {
      for (double amps = 40; amps <= 100; amps += 10) {
        Design d;
        d.front_wheel_diameter_in = wheel;
        d.rear_wheel_diameter_in = wheel + 1.0;
        d.front_pulley_teeth = teeth;
        d.current_limit_a = amps;
        out.push_back(d);
      }
    }
  }
  return out;
}

void run(benchmark::State& state, const SimulationSettings& s) {
  const std::vector<Design> designs = sample_designs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Metrics m = compute_metrics(designs[i], s, kDistance16Ft);
    benchmark::DoNotOptimize(m);
    if (++i == designs.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_ExactEvaluator(benchmark::State& state) { run(state, SimulationSettings{}); }
void BM_EulerEvaluator_dt0_02(benchmark::State& state) {
  run(state, SimulationSettings{Method::euler, 0.02, 5.0});
}
void BM_EulerEvaluator_dt0_002(benchmark::State& state) {
  run(state, SimulationSettings{Method::euler, 0.002, 5.0});
}

BENCHMARK(BM_ExactEvaluator);
BENCHMARK(BM_EulerEvaluator_dt0_02);
BENCHMARK(BM_EulerEvaluator_dt0_002);

}  // namespace

BENCHMARK_MAIN();
