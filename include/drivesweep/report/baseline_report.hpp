#pragma once
// The study's baseline beside the run's pick: where it ranks among the feasible designs (or the
// constraint it fails), its parameters and key metrics beside those of #1, and the objective
// gained by #1 over it, for the console, report.md and results.json.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// What #1 gains over the baseline in the objective (an uncertain study: in the statistic it
// ranks by, across the scenarios): positive when #1 is better.
struct ObjectiveGain {
  double absolute = 0;            // in the objective metric's unit
  std::optional<double> percent;  // of the baseline's value; none when that is 0
};
// None without a pick, or when either objective value cannot be computed.
[[nodiscard]] std::optional<ObjectiveGain> objective_gain(const Study& study,
                                                          const SweepResult& result);

// "feasible; ranks 98th of the 327 feasible designs", "fails wheel_speed_match (the first
// constraint it fails, in the order of the counts)", ...: one sentence, no final period.
[[nodiscard]] std::string baseline_standing_text(const Study& study, const SweepResult& result);

// The console block printed after the ranked table ("" without a baseline).
[[nodiscard]] std::string baseline_console(const Study& study, const SweepResult& result);
// report.md's "## Baseline" section ("" without a baseline).
[[nodiscard]] std::string baseline_markdown(const Study& study, const SweepResult& result);
// results.json's "baseline" object: its source, feasibility (or failing constraint), rank when
// counted, parameters, metrics and the gain of #1 over it. Precondition: result.baseline.
[[nodiscard]] nlohmann::ordered_json baseline_json(const Study& study, const SweepResult& result);

}  // namespace drivesweep
