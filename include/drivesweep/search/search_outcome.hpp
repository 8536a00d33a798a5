#pragma once
// What a search's continuous problems give their callers and the outputs: the constraints NLopt
// gets, the parameters eliminated, the points judged, the constraint that binds when none is
// feasible, and each NLopt run's record.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/search/nlopt_runner.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/verdict.hpp"

namespace drivesweep {

// A constraint NLopt gets as g(x) <= 0, scaled to be of order one.
struct ProblemConstraint {
  Verdict verdict = Verdict::limits;  // ride_height, wheel_speed_match or limits
  std::size_t limit = 0;              // for limits: the index in study.constraints.limits
  bool is_max = false;                // for limits: the limit's "max" (else its "min")
  std::string description;            // "traction_ratio >= 1"
};

// One side of a metric limit, as NLopt's constraint and a binding name it: "traction_ratio >= 1"
// (the limit's max when is_max, else its min).
[[nodiscard]] std::string describe_limit(const MetricLimit& limit, bool is_max);

// A parameter removed analytically, and the rule that gives its value.
struct Elimination {
  const ParameterInfo* parameter = nullptr;
  Verdict by = Verdict::ride_height;
  std::string rule;  // "rear_wheel_diameter_in = front_wheel_diameter_in + 1"
};

struct ProblemVariable {
  std::size_t axis = 0;  // index in SearchSpace::axes()
  double lo = 0, hi = 0;
};

// A design the search judged: its metrics (at the nominal values) and objective value (an
// uncertain study's: the statistic across the scenarios).
struct SearchPoint {
  Design design;
  Metrics metrics;
  double objective = 0;
  // The objective's "then" metric (an uncertain study's: its statistic across the scenarios),
  // where the study names one: what breaks a tie on the objective between two points.
  double secondary = 0;
};

// What keeps a problem from having any feasible design, seen at the closest point judged.
struct Binding {
  Verdict verdict = Verdict::limits;
  std::size_t limit = 0;    // Verdict::limits: the index in study.constraints.limits
  std::string description;  // the constraint: "top_speed_mph >= 1000"
  std::string detail;       // why, when decided without evaluations
  double reached = 0;       // the closest point's value of the constrained quantity
  bool has_point = false;   // false: decided before any evaluation (an empty interval)
  Design closest;
  Metrics metrics;  // the closest point's (when has_point)

  [[nodiscard]] Rejection rejection() const noexcept { return {verdict, limit}; }
};

struct StartPoint {
  std::string label;  // "best buildable design 1", "seeded 2", "centre"
  std::vector<double> x;
};

struct RunRecord {
  std::string start;
  NloptSummary summary;
  std::optional<double> best_objective;  // the best feasible objective after this run
};

}  // namespace drivesweep
