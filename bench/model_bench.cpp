// Per-design cost of the model: the exact evaluator against the spec's Euler loop, for the spec
// model and the physical one (docs/physical-model.md), and the cost of a (design, scenario) pair of
// an uncertain study against that of a plain design. Run by scripts/bench (never by ctest); ratios
// are taken within one run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "drivesweep/model/detail/portable_exp.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/sweep.hpp"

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

// The same designs in the physical model: physical-sweep.json's assumed motor and pack, one or
// two motors per side, with and without a battery current limit, so that every segment kind
// (traction-, phase-, battery-limited, full duty) occurs.
std::vector<Design> physical_designs() {
  std::vector<Design> out = sample_designs();
  for (std::size_t i = 0; i < out.size(); ++i) {
    Design& d = out[i];
    d.speed_factor = 1.0;
    d.motor_resistance_ohm = 0.035;
    d.motor_no_load_current_a = 1.8;
    d.battery_resistance_ohm = 0.015;
    d.motors_per_side = i % 2 == 0 ? 1.0 : 2.0;
    d.esc_battery_current_limit_a = i % 3 == 0 ? 30.0 : 0.0;
    d.motor_heat_capacity_j_per_k = 30.0;
  }
  return out;
}

constexpr SimulationSettings kPhysicalExact{.model = DriveModel::physical};

// The method's error in time to 16 ft on the spec's design, against the exact solution.
double time_error_16ft(const SimulationSettings& s) {
  const double exact =
      compute_metrics({}, SimulationSettings{}, kDistance16Ft)[Metric::time_to_distance_s];
  return compute_metrics({}, s, kDistance16Ft)[Metric::time_to_distance_s] - exact;
}

void run(benchmark::State& state, const SimulationSettings& s,
         const std::vector<Design>& designs = sample_designs()) {
  std::size_t i = 0;
  for (auto _ : state) {
    const Metrics m = compute_metrics(designs[i], s, kDistance16Ft);
    benchmark::DoNotOptimize(m);
    if (++i == designs.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  if (s.method == Method::euler && s.model == DriveModel::spec) {
    state.counters["t16_error_s"] = time_error_16ft(s);
  }
}

void BM_ExactEvaluator(benchmark::State& state) { run(state, SimulationSettings{}); }

// The same designs through the batch evaluator, kBatchLanes at a time; items are designs.
// Argument 0: in the sample's (grid) order, as the sweep hands them over; 1: shuffled, so that
// the lanes of a batch need different numbers of Newton steps.
// The kernel: the one in use (the fastest this CPU runs, or DRIVESWEEP_LANES's), or a given one.
void run_batch(benchmark::State& state, const SimulationSettings& s, std::vector<Design> designs,
               LaneKernel kernel = lane_kernel_in_use()) {
  designs.resize(designs.size() / kBatchLanes * kBatchLanes);
  if (state.range(0) != 0) std::shuffle(designs.begin(), designs.end(), std::mt19937_64(1));
  std::array<Metrics, kBatchLanes> out;
  std::size_t i = 0;
  for (auto _ : state) {
    compute_metrics_batch(std::span(designs).subspan(i, kBatchLanes), s, kDistance16Ft, out,
                          Axle::front, kernel);
    benchmark::DoNotOptimize(out);
    i += kBatchLanes;
    if (i == designs.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(kBatchLanes));
}
void BM_BatchEvaluator(benchmark::State& state) {
  run_batch(state, SimulationSettings{}, sample_designs());
}

// The same designs judged across robust-sweep.json's 25 scenarios (friction coefficient and
// drivetrain efficiency, 5 by 5); items are (design, scenario) pairs, to set beside
// BM_BatchEvaluator's designs. Argument 1: kBatchLanes designs at a time, as its sweep judges
// them (RobustJudge::judge_batch); 0: one design at a time, as the NLopt search and a sweep that
// streams Pareto statistics do.
void BM_RobustPairs(benchmark::State& state) {
  const Study study = load_study_file(std::string(DRIVESWEEP_STUDIES_DIR) + "/robust-sweep.json");
  const Evaluator evaluator(study);
  const ScenarioSet scenarios(*study.uncertainty);
  RobustJudge judge(study, evaluator, scenarios);
  std::vector<Design> designs = sample_designs();
  designs.resize(designs.size() / kBatchLanes * kBatchLanes);
  const bool grouped = state.range(0) != 0;
  std::array<RobustOutcome, kBatchLanes> outcomes;
  std::size_t i = 0;
  for (auto _ : state) {
    if (grouped) {
      judge.judge_batch(std::span(designs).subspan(i, kBatchLanes), outcomes);
      i += kBatchLanes;
    } else {
      outcomes[0] = judge.judge(designs[i++]);
    }
    benchmark::DoNotOptimize(outcomes);
    if (i == designs.size()) i = 0;
  }
  const std::size_t designs_per_iteration = grouped ? kBatchLanes : 1;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(designs_per_iteration * scenarios.size()));
}

void BM_PhysicalExactEvaluator(benchmark::State& state) {
  run(state, kPhysicalExact, physical_designs());
}
void BM_PhysicalBatchEvaluator(benchmark::State& state) {
  run_batch(state, kPhysicalExact, physical_designs());
}
// The same designs without the battery-current limit, as in physical-sweep.json: every design's
// curve is one the lanes cover (no battery-limited arc).
void BM_PhysicalBatchEvaluatorNoBatteryLimit(benchmark::State& state) {
  std::vector<Design> designs = physical_designs();
  for (Design& d : designs) d.esc_battery_current_limit_a = 0.0;
  run_batch(state, kPhysicalExact, designs);
}
void BM_PhysicalEulerEvaluator_dt0_002(benchmark::State& state) {
  run(state, SimulationSettings{Method::euler, 0.002, 5.0, DriveModel::physical},
      physical_designs());
}

void BM_EulerEvaluator_dt0_02(benchmark::State& state) {
  run(state, SimulationSettings{Method::euler, 0.02, 5.0});
}
void BM_EulerEvaluator_dt0_002(benchmark::State& state) {
  run(state, SimulationSettings{Method::euler, 0.002, 5.0});
}

// One libm exp on the arguments the time solve sees (0.5 to 8), the calls independent of one
// another: the baseline for portable_exp, which the model uses instead.
void BM_LibmExp(benchmark::State& state) {
  std::vector<double> arguments;
  for (double x = -8.0; x <= -0.5; x += 0.01) arguments.push_back(x);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(std::exp(arguments[i]));
    if (++i == arguments.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// The same on portable_exp, which the exact motion uses (scalar here; the batch evaluator runs it
// eight lanes at a time).
void BM_PortableExp(benchmark::State& state) {
  std::vector<double> arguments;
  for (double x = -8.0; x <= -0.5; x += 0.01) arguments.push_back(x);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(portable_exp(arguments[i]));
    if (++i == arguments.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// The engine on a shipped sweep study, in-process: run_sweep alone, without loading the study or
// writing files. Arguments: prune (1) or --no-prune (0), threads. Wall time:
// the sweep runs on worker threads.
void sweep_study(benchmark::State& state, const char* file) {
  const Study study = load_study_file(std::string(DRIVESWEEP_STUDIES_DIR) + "/" + file);
  SweepOptions options;
  options.prune = state.range(0) != 0;
  options.jobs = static_cast<unsigned>(state.range(1));
  std::uint64_t designs = 0;
  for (auto _ : state) {
    const SweepResult r = run_sweep(study, options);
    designs = r.counts.total;
    benchmark::DoNotOptimize(r.counts.feasible);
  }
  state.counters["raw_designs"] = static_cast<double>(designs);
}
// shear-force-sweep.json: about 1e6 raw designs.
void BM_SweepStudy(benchmark::State& state) { sweep_study(state, "shear-force-sweep.json"); }
// physical-sweep.json: the sweep study's grid in the physical model (about 4e6 raw designs).
void BM_PhysicalSweepStudy(benchmark::State& state) { sweep_study(state, "physical-sweep.json"); }

BENCHMARK(BM_ExactEvaluator);
BENCHMARK(BM_BatchEvaluator)->ArgName("shuffled")->Arg(0)->Arg(1);
BENCHMARK(BM_RobustPairs)->ArgName("grouped")->Arg(0)->Arg(1);
BENCHMARK(BM_LibmExp);
BENCHMARK(BM_PortableExp);
BENCHMARK(BM_SweepStudy)
    ->ArgNames({"prune", "jobs"})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_EulerEvaluator_dt0_02);
BENCHMARK(BM_EulerEvaluator_dt0_002);
BENCHMARK(BM_PhysicalExactEvaluator);
BENCHMARK(BM_PhysicalBatchEvaluator)->ArgName("shuffled")->Arg(0)->Arg(1);
BENCHMARK(BM_PhysicalBatchEvaluatorNoBatteryLimit)->ArgName("shuffled")->Arg(0)->Arg(1);
BENCHMARK(BM_PhysicalEulerEvaluator_dt0_002);
BENCHMARK(BM_PhysicalSweepStudy)
    ->ArgNames({"prune", "jobs"})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The batch evaluator on each kernel this CPU runs (BM_Lanes/MODEL/KERNEL), in grid order; items
// are designs. The models' mixes as above: the spec model's, the physical model's (a third of
// its designs with a battery-current limit, which the lanes leave to the plain path), and the
// physical model's without that limit (every design in the lanes).
void register_lane_kernel_benchmarks() {
  struct Mix {
    const char* name;
    SimulationSettings settings;
    std::vector<Design> designs;
  };
  std::vector<Design> no_limit = physical_designs();
  for (Design& d : no_limit) d.esc_battery_current_limit_a = 0.0;
  const std::vector<Mix> mixes{{"spec", SimulationSettings{}, sample_designs()},
                               {"physical", kPhysicalExact, physical_designs()},
                               {"physical_no_battery_limit", kPhysicalExact, no_limit}};
  for (const Mix& mix : mixes) {
    for (const LaneKernel kernel : supported_lane_kernels()) {
      const std::string name =
          std::string("BM_Lanes/") + mix.name + "/" + std::string(lane_kernel_name(kernel));
      benchmark::RegisterBenchmark(name.c_str(), [mix, kernel](benchmark::State& state) {
        run_batch(state, mix.settings, mix.designs, kernel);
      })->Arg(0);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_lane_kernel_benchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
