// The match model's cost (docs/match-model.md) against the physical model's sprint: a 150 s
// match of sprint, push, half turn and rest per design, items its moving segments (sprints and
// turns), against compute_metrics of the same designs' plain sprint, measured in the same run.
// The counter sprints_per_moving_segment is the ratio, timed (CPU time) in the same benchmark.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <ctime>
#include <vector>

#include "drivesweep/model/match.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/units.hpp"

namespace {

using namespace drivesweep;

constexpr double kDistance16Ft = 16.0 * units::kMetresPerFoot;
constexpr SimulationSettings kPhysical{.model = DriveModel::physical};

// physical-sweep's spread of wheels, pulleys and limits with an assumed motor, pack, thermal
// network and footprint; a third with a battery current limit.
std::vector<Design> match_designs() {
  std::vector<Design> out;
  std::size_t i = 0;
  for (double wheel = 1.5; wheel <= 4.5; wheel += 0.5) {
    for (double teeth = 14; teeth <= 38; teeth += 4) {
      for (double amps = 40; amps <= 100; amps += 20) {
        Design d;
        d.speed_factor = 1.0;
        d.front_wheel_diameter_in = wheel;
        d.rear_wheel_diameter_in = wheel + 1.0;
        d.front_pulley_teeth = teeth;
        d.current_limit_a = amps;
        d.motor_resistance_ohm = 0.035;
        d.motor_no_load_current_a = 1.8;
        d.battery_resistance_ohm = 0.015;
        d.esc_battery_current_limit_a = i++ % 3 == 0 ? 30.0 : 0.0;
        d.motor_heat_capacity_j_per_k = 30.0;
        d.motor_case_heat_capacity_j_per_k = 200.0;
        d.motor_winding_to_case_k_per_w = 0.8;
        d.motor_case_to_ambient_k_per_w = 2.5;
        d.wheelbase_in = 10.0;
        d.track_width_in = 12.0;
        out.push_back(d);
      }
    }
  }
  return out;
}

Match a_match() {
  Match m;
  m.duration_s = 150.0;
  m.cycle = {{MatchSegment::Kind::sprint, kDistance16Ft},
             {MatchSegment::Kind::push, 3.0},
             {MatchSegment::Kind::turn, units::kPi},
             {MatchSegment::Kind::rest, 2.0}};
  return m;
}

// The moving segments a match runs: those the trace shows as sprints and turns.
std::int64_t moving_segments(const Design& d, const Match& m) {
  std::vector<MatchSample> trace;
  SimulationSettings s = kPhysical;
  s.time_step_s = m.duration_s;  // boundaries only
  (void)run_match(d, s, m, &trace);
  std::int64_t n = 0;
  for (std::size_t i = 0; i + 1 < trace.size(); ++i) {
    const bool moving =
        trace[i].kind == MatchSegment::Kind::sprint || trace[i].kind == MatchSegment::Kind::turn;
    if (moving && (i == 0 || trace[i - 1].segment != trace[i].segment)) ++n;
  }
  return n;
}

// This thread's CPU time, s: on a shared machine the wall clock counts the others' work too.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds_of_sprints(const std::vector<Design>& designs, int rounds) {
  const double start = cpu_seconds();
  for (int r = 0; r < rounds; ++r) {
    for (const Design& d : designs) {
      const Metrics m = compute_metrics(d, kPhysical, kDistance16Ft);
      benchmark::DoNotOptimize(m);
    }
  }
  return cpu_seconds() - start;
}

void BM_PhysicalSprint(benchmark::State& state) {
  const std::vector<Design> designs = match_designs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Metrics m = compute_metrics(designs[i], kPhysical, kDistance16Ft);
    benchmark::DoNotOptimize(m);
    if (++i == designs.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

// Argument: the winding's temperature coefficient alpha in 1/K times 1e5 (0: every sprint of a
// match is the same, solved once; 393: copper's, every segment solved at its own resistance).
void BM_Match(benchmark::State& state) {
  std::vector<Design> designs = match_designs();
  for (Design& d : designs) {
    d.motor_resistance_temperature_coefficient_per_k = static_cast<double>(state.range(0)) * 1e-5;
  }
  const Match m = a_match();
  std::vector<std::int64_t> moving;
  for (const Design& d : designs) moving.push_back(moving_segments(d, m));
  std::size_t i = 0;
  std::int64_t items = 0;
  const double start = cpu_seconds();
  for (auto _ : state) {
    const MatchOutcome o = run_match(designs[i], kPhysical, m);
    benchmark::DoNotOptimize(o);
    items += moving[i];
    if (++i == designs.size()) i = 0;
  }
  const double match_s = cpu_seconds() - start;
  state.SetItemsProcessed(items);
  // As many sprints as matches' moving segments, timed now: the cost ratio within this run.
  const int rounds = static_cast<int>(items / static_cast<std::int64_t>(designs.size())) + 1;
  const double sprint_s = seconds_of_sprints(designs, rounds) /
                          static_cast<double>(rounds * static_cast<int>(designs.size()));
  state.counters["sprints_per_moving_segment"] = match_s / static_cast<double>(items) / sprint_s;
}

// The push and turn metrics every physical design gains, against BM_PhysicalSprint.
void BM_PushTurnMetrics(benchmark::State& state) {
  const std::vector<Design> designs = match_designs();
  std::size_t i = 0;
  for (auto _ : state) {
    const PushTurnMetrics m = compute_push_turn_metrics(designs[i], kPhysical);
    benchmark::DoNotOptimize(m);
    if (++i == designs.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_PhysicalSprint);
BENCHMARK(BM_PushTurnMetrics);
BENCHMARK(BM_Match)->ArgName("alpha_1e5")->Arg(0)->Arg(393);

}  // namespace

BENCHMARK_MAIN();
