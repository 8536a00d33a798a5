#pragma once
// One continuous problem for NLopt, built from a study: the variables, the constraints NLopt
// gets as g(x) <= 0 and the ones eliminated analytically, the objective, and the bookkeeping
// that keeps NLopt's verdict out of it (the best feasible point, judged by the grid's own Evaluator
// rules, and the closest infeasible one with the constraint that binds there).
//
// An uncertain study's point is judged across its scenarios by the grid's RobustJudge (the same
// verdict and statistic, the scenarios through the batch path): NLopt minimises the statistic,
// and a limit's constraint value is its worst over the scenarios, or, for a limit with a
// "probability", the value that share of the scenarios meets (where the objective is not
// reached it is failed). One objective call is one design, whatever the number of scenarios.
//
// Eliminations (spec Section 4):
// - ride_height with tolerance 0 fixes one wheel from the other: d_b = d_f + 2 * offset (the
//   rear wheel when it varies, else the front); the other wheel's interval shrinks so that both
//   stay in range.
// - in the relaxation, the wheel-speed match fixes the rear driven pulley from eq. (23),
//   T_bp = T_bm r_bw / (G K_front) (wheel_sync.hpp), clamped to its range; the match stays a
//   constraint, active only where the clamp bites. Only when no rear pulley inertia is given,
//   as the metrics then do not depend on T_bp (eq. 44).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/search/nlopt_runner.hpp"
#include "drivesweep/search/search_outcome.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/search/wheel_from_ride_height.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"

namespace drivesweep {

class ContinuousProblem {
 public:
  enum class Mode {
    relaxation,   // every axis varies, discrete ones over [lo, hi]: a bound on any part choice
    combination,  // discrete axes fixed to the values in `fixed`; continuous axes vary
  };
  // `fixed`: the design the non-variables are read from (links applied).
  ContinuousProblem(const Study& study, const SearchSpace& space, Mode mode, const Design& fixed);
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

  // Runs NLopt once per start (seed + i for start i), sharing the bookkeeping; stops early when
  // settings.stop is set or settings.budget is spent (its last run ends budget_reached). With
  // no variables it judges the one design instead.
  std::vector<RunRecord> solve(const NloptSettings& settings,
                               const std::vector<StartPoint>& starts);

  [[nodiscard]] const std::optional<SearchPoint>& best() const noexcept { return best_; }
  // The constraint that binds when best() is empty.
  [[nodiscard]] std::optional<Binding> binding() const;
  // Model evaluations: a design in every scenario of an uncertain study, one each.
  [[nodiscard]] std::uint64_t model_evaluations() const noexcept { return evaluations_; }

 private:
  struct Judged {
    std::vector<double> x;
    double f = 0;
    std::vector<double> g;
  };
  enum class Role { fixed, variable, eliminated };

  void eliminate_ride_height();
  void eliminate_rear_pulley();
  void add_constraints();
  bool depends_on_variables(std::span<const ParameterInfo* const> inputs) const;
  [[nodiscard]] std::vector<double> constraint_values(const Design& d, const Metrics& m) const;
  const Judged& judge(std::span<const double> x);
  void judge_nominal(const Design& d);
  void judge_across_scenarios(const Design& d);
  void hear_scenario(const Design& d, const Metrics& m);
  void aggregate_scenarios();
  // Keeps the best feasible point (by the objective, a tie by `secondary` where the study has a
  // "then"), or while there is none the closest: metrics() gives the point's nominal metrics,
  // reached(i) constraint i's value there, both asked only when kept.
  void track(const Design& d, bool feasible, double objective, double secondary,
             const std::vector<double>& g, const std::function<Metrics()>& metrics,
             const std::function<double(std::size_t)>& reached);

  const Study& study_;
  const SearchSpace& space_;
  Evaluator evaluator_;
  Design fixed_;
  std::vector<Role> roles_;
  std::vector<double> lo_, hi_;  // per axis
  std::vector<ProblemVariable> variables_;
  std::vector<ProblemConstraint> constraints_;
  std::vector<Elimination> eliminations_;
  std::optional<Binding> infeasible_;
  std::optional<WheelFromRideHeight> rh_;  // ride height: the wheel computed from the other
  bool rear_pulley_from_sync_ = false;
  NloptProblem nlopt_;
  Judged last_;
  bool has_last_ = false;
  std::optional<SearchPoint> best_;
  RankKey best_key_;
  std::optional<Binding> closest_;
  double closest_violation_ = 0;
  std::uint64_t evaluations_ = 0;
  EvaluationBudget* budget_ = nullptr;  // during solve(): told of every feasible point
  // An uncertain study's scenarios and judge; of the point being judged, per scenario and
  // constraint (flattened), the constraint values and the values they constrain, and per
  // constraint the one picked for NLopt's.
  std::optional<ScenarioSet> scenarios_;
  std::unique_ptr<RobustJudge> robust_;
  std::vector<double> scenario_g_, scenario_reached_;
  std::vector<double> robust_reached_;
};

}  // namespace drivesweep
