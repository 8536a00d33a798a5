#pragma once
// One continuous problem for NLopt, built from a study: the variables, the constraints NLopt
// gets as g(x) <= 0 and the ones eliminated analytically, and a point's objective and constraint
// values. Every point judged is offered to the problem's PointTracker, judged by the grid's own
// Evaluator rules (not NLopt's verdict); solve_from_starts (multi_start.hpp) runs NLopt on it.
//
// A point is judged by a DesignJudge taken from the run's StudyEvaluation (the grid's verdict
// and objective value), which tells the problem each scenario's metrics: at the nominal values
// the one design's, across an uncertain study's scenarios each scenario's (through the batch
// path). NLopt minimises the objective value (the statistic across the scenarios), and a
// constraint's value is its worst over the scenarios, or, for a limit with a "probability", the
// value that share of the scenarios meets (where the objective is not reached it is failed).
// One objective call is one design, whatever the number of scenarios.
//
// Eliminations (spec Section 4):
// - ride_height with tolerance 0 fixes one wheel from the other: d_b = d_f + 2 * offset (the
//   rear wheel when it varies, else the front); the other wheel's interval shrinks so that both
//   stay in range.
// - in the relaxation, the wheel-speed match fixes the rear driven pulley from eq. (23),
//   T_bp = T_bm r_bw / (G K_front) (wheel_sync.hpp), clamped to its range; the match stays a
//   constraint, active only where the clamp bites. Only when no rear pulley inertia is given,
//   as the metrics then do not depend on T_bp (eq. 44).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/search/nlopt_runner.hpp"
#include "drivesweep/search/point_tracker.hpp"
#include "drivesweep/search/search_outcome.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/search/wheel_from_ride_height.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"

namespace drivesweep {

class ContinuousProblem {
 public:
  enum class Mode {
    relaxation,   // every axis varies, discrete ones over [lo, hi]: a bound on any part choice
    combination,  // discrete axes fixed to the values in `fixed`; continuous axes vary
  };
  // `fixed`: the design the non-variables are read from (links applied). Refers to the
  // evaluation (and its study) and the space: keep them alive.
  ContinuousProblem(const StudyEvaluation& evaluation, const SearchSpace& space, Mode mode,
                    const Design& fixed);
  ContinuousProblem(const ContinuousProblem&) = delete;
  ContinuousProblem& operator=(const ContinuousProblem&) = delete;

  [[nodiscard]] std::size_t dimension() const noexcept { return variables_.size(); }
  [[nodiscard]] const std::vector<ProblemVariable>& variables() const noexcept {
    return variables_;
  }
  [[nodiscard]] const std::vector<ProblemConstraint>& constraints() const noexcept {
    return constraints_;
  }
  [[nodiscard]] const std::vector<Elimination>& eliminations() const noexcept {
    return eliminations_;
  }
  // Set when no point can be feasible whatever NLopt does (decided without evaluations).
  [[nodiscard]] const std::optional<Binding>& infeasible() const noexcept { return infeasible_; }

  // The design at x: the fixed values, x, the links, then the eliminated parameters.
  [[nodiscard]] Design design_at(std::span<const double> x) const;
  // d's values of the variables, clamped to their intervals.
  [[nodiscard]] std::vector<double> coordinates_of(const Design& d) const;
  [[nodiscard]] std::vector<double> centre() const;

  // A point's values: NLopt's objective (minimised) and constraint values, in the order of
  // constraints(). The last point's are kept, so that NLopt asking for the objective and then
  // each constraint at one point judges it once.
  struct PointValue {
    std::vector<double> x;
    double f = 0;
    std::vector<double> g;
  };
  const PointValue& value_at(std::span<const double> x);
  // A set flag cuts an uncertain study's point short of its scenarios (nullptr: never).
  void stop_on(const std::atomic<bool>* stop);

  // The best feasible point and the closest infeasible one of the points judged so far.
  [[nodiscard]] const PointTracker& points() const noexcept { return points_; }
  [[nodiscard]] PointTracker& points() noexcept { return points_; }
  // The constraint that binds when points().best() is empty.
  [[nodiscard]] std::optional<Binding> binding() const;
  // Model evaluations: a design in every scenario of an uncertain study, one each.
  [[nodiscard]] std::uint64_t model_evaluations() const noexcept { return evaluations_; }

 private:
  enum class Role { fixed, variable, eliminated };

  void eliminate_ride_height();
  void eliminate_rear_pulley();
  // NLopt's constraints, and the ones the fixed parameters fail, in kConstraintOrder.
  void add_constraints();
  void add_ride_height();
  void add_wheel_speed_match();
  void check_fixed_belts();
  void add_limits();
  // Records the first constraint the fixed parameters fail (what: its description).
  void fail_fixed(Verdict v, const std::string& what, double reached);
  bool depends_on_variables(std::span<const ParameterInfo* const> inputs) const;
  [[nodiscard]] std::vector<double> constraint_values(const Design& d, const Metrics& m) const;
  // Judges d into last_ and offers it to points_.
  void judge_point(const Design& d);
  void hear_scenario(const Design& d, const Metrics& m);
  void aggregate_scenarios();

  const Study& study_;
  const SearchSpace& space_;
  const Evaluator& evaluator_;
  Design fixed_;
  std::vector<Role> roles_;
  std::vector<double> lo_, hi_;  // per axis
  std::vector<ProblemVariable> variables_;
  std::vector<ProblemConstraint> constraints_;
  std::vector<Elimination> eliminations_;
  std::optional<Binding> infeasible_;
  std::optional<WheelFromRideHeight> rh_;  // ride height: the wheel computed from the other
  bool rear_pulley_from_sync_ = false;
  PointTracker points_;
  PointValue last_;
  bool has_last_ = false;
  std::uint64_t evaluations_ = 0;
  // The problem's judge and what it tells of each scenario; of the point being judged, the
  // scenarios heard, per scenario and constraint (flattened) the constraint values and the
  // values they constrain, and per constraint the one picked for NLopt's.
  std::unique_ptr<DesignJudge> judge_;
  DesignJudge::ScenarioListener hear_;
  std::uint64_t heard_ = 0;
  std::vector<double> scenario_g_, scenario_reached_;
  std::vector<double> reached_;
};

}  // namespace drivesweep
