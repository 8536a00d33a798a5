#include "drivesweep/search/buildable_search.hpp"

#include "drivesweep/search/continuous_problem.hpp"
#include "drivesweep/search/multi_start.hpp"
#include "drivesweep/sweep/rank_targets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/search/wheel_from_ride_height.hpp"
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/stop_request.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"
#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {
namespace {

const ParameterInfo* param(const char* name) { return find_parameter(name); }

// The rear belt's pulley-and-motor combinations are listed (and sorted) up to this many.
constexpr double kMaxBeltCombos = 1e7;

// What the search keeps of a ranked design: no model evaluation is repeated to list it.
struct KeptDesign {
  Design design;
  Metrics metrics;
  bool has_metrics = true;  // false: judged across scenarios alone, its nominal metrics to come
};

class Enumerator {
 public:
  Enumerator(const StudyEvaluation& evaluation, const SearchSpace& space,
             const BuildableOptions& options)
      : study_(evaluation.study()),
        evaluation_(evaluation),
        space_(space),
        options_(options),
        evaluator_(evaluation.nominal()),
        judge_(evaluation.make_judge()),
        top_(options.top),
        targets_(options.count_ahead_of) {
    result_.counts = counts_for(study_);
    result_.counts.total = space.discrete_count();
    judge_->stop_on(options.stop);
    plan_ride_height();
    plan_wheel_speed();
    for (std::size_t i = 0; i < space.axes().size(); ++i) {
      const bool looked_up = i == rh_dep_ || i == belt_pulley_ || i == belt_motor_;
      if (!space.axes()[i].continuous && !looked_up) free_.push_back(i);
    }
  }

  double combinations() const {
    double n = 1;
    for (std::size_t i : free_) n *= static_cast<double>(space_.axes()[i].values.size());
    return n;
  }

  BuildableResult run() {
    std::vector<std::size_t> digits(free_.size(), 0);
    Design d;
    const auto total = static_cast<std::uint64_t>(combinations());
    for (std::uint64_t combo = 0;; ++combo) {
      if ((combo & 255u) == 0) {
        if (stopped()) break;
        if (options_.progress) options_.progress(combo, total);
      }
      d = space_.base();
      std::uint64_t index = 0;
      for (std::size_t k = 0; k < free_.size(); ++k) {
        const SpaceAxis& a = space_.axes()[free_[k]];
        d.*a.parameter->member = a.values[digits[k]];
        index += digits[k] * a.stride;
      }
      space_.apply_links(d);
      stage<0>(d, index);
      if (halted() || !advance(digits)) break;
    }
    for (const TopK<KeptDesign>::Entry& e : top_.sorted()) {
      Metrics metrics = e.payload.metrics;
      if (!e.payload.has_metrics) {  // the ranked designs' nominal metrics
        metrics = evaluator_.evaluate(e.payload.design).metrics;
        ++result_.model_evaluations;
      }
      result_.candidates.push_back({result_.candidates.size() + 1, e.index, e.payload.design,
                                    metrics, std::nullopt, std::nullopt, e.key, std::nullopt});
    }
    for (std::size_t i = 0; i < options_.count_ahead_of.size(); ++i) {
      result_.ahead_of_places.push_back(targets_.ahead(i));
    }
    return std::move(result_);
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  bool stopped() {
    if (stop_requested(options_.stop)) {
      result_.interrupted = true;
    }
    return result_.interrupted;
  }

  // Interrupted, or the evaluation budget spent: no further combination is judged.
  bool halted() const noexcept { return result_.interrupted || result_.budget_spent; }

  // The odometer over the free axes, last axis fastest; false after the last combination.
  bool advance(std::vector<std::size_t>& digits) const {
    for (std::size_t k = free_.size(); k-- > 0;) {
      if (++digits[k] < space_.axes()[free_[k]].values.size()) return true;
      digits[k] = 0;
    }
    return false;
  }

  bool any_continuous(std::span<const ParameterInfo* const> inputs) const {
    for (const ParameterInfo* p : inputs) {
      const auto i = space_.axis_of(p);
      if (i && space_.axes()[*i].continuous) return true;
    }
    return false;
  }

  std::vector<std::pair<double, std::size_t>> sorted_values(std::size_t axis) const {
    std::vector<std::pair<double, std::size_t>> out;
    const auto& values = space_.axes()[axis].values;
    for (std::size_t i = 0; i < values.size(); ++i) out.emplace_back(values[i], i);
    std::sort(out.begin(), out.end());
    return out;
  }

  void plan_ride_height() {
    const auto& rh = study_.constraints.ride_height;
    if (!rh) return;
    const ParameterInfo* wheels[] = {param("front_wheel_diameter_in"),
                                     param("rear_wheel_diameter_in")};
    rh_checkable_ = !any_continuous(wheels);
    if (!rh_checkable_) return;
    rh_wheel_ = wheel_from_ride_height(study_, space_, [](std::size_t) { return true; });
    if (!rh_wheel_) return;
    rh_dep_ = rh_wheel_->dependent_axis;
    rh_half_width_in_ = 2.0 * rh->applied_tolerance_in();  // in diameter
    rh_sorted_ = sorted_values(rh_dep_);
    const ParameterInfo* dep = rh_wheel_->dependent;
    result_.lookups.push_back({dep, Verdict::ride_height,
                               std::string(dep->name) + ": only the values within " +
                                   format_value(rh_half_width_in_) + " in of " +
                                   rh_wheel_->expression() + " are built"});
  }

  // The rear belt: the rear driven pulley and the rear motor pulley, where each has values of
  // its own that no other input of eq. (23) takes. Its combinations are listed once, sorted by
  // their share of K_rear = r_bw T_bm / (G T_bp).
  void plan_wheel_speed() {
    if (!study_.constraints.wheel_speed_match) return;
    const ParameterInfo* inputs[] = {
        param("gearbox_reduction"),        param("front_wheel_diameter_in"),
        param("rear_wheel_diameter_in"),   param("front_pulley_teeth"),
        param("front_motor_pulley_teeth"), param("rear_pulley_teeth"),
        param("rear_motor_pulley_teeth")};
    ws_checkable_ = !any_continuous(inputs);
    if (!ws_checkable_) return;
    auto in_belt = [&](const ParameterInfo* p) -> std::optional<std::size_t> {
      if (space_.root(p) != p) return std::nullopt;
      for (const ParameterInfo* q : inputs) {
        if (q != p && space_.root(q) == p) return std::nullopt;  // another input takes its value
      }
      return space_.axis_of(p);
    };
    belt_pulley_ = in_belt(param("rear_pulley_teeth")).value_or(kNone);
    belt_motor_ = in_belt(param("rear_motor_pulley_teeth")).value_or(kNone);
    if (belt_pulley_ == kNone && belt_motor_ == kNone) return;
    const SpaceAxis* pulley = belt_pulley_ == kNone ? nullptr : &space_.axes()[belt_pulley_];
    const SpaceAxis* motor = belt_motor_ == kNone ? nullptr : &space_.axes()[belt_motor_];
    const std::size_t np = pulley ? pulley->values.size() : 1;
    const std::size_t nm = motor ? motor->values.size() : 1;
    if (static_cast<double>(np) * static_cast<double>(nm) > kMaxBeltCombos) {
      // Too many to list: both stay free axes, counted against --max-designs like the others.
      belt_pulley_ = belt_motor_ = kNone;
      return;
    }
    for (std::size_t i = 0; i < np; ++i) {
      for (std::size_t j = 0; j < nm; ++j) {
        BeltCombo c;
        c.pulley_teeth = pulley ? pulley->values[i] : 1.0;
        c.motor_teeth = motor ? motor->values[j] : 1.0;
        c.ratio_part = c.motor_teeth / c.pulley_teeth;
        c.index_part = (pulley ? i * pulley->stride : 0) + (motor ? j * motor->stride : 0);
        belt_.push_back(c);
      }
    }
    std::sort(belt_.begin(), belt_.end());
    rear_pulley_is_inert_ = !space_.axis_of(param("rear_pulley_inertia_kg_m2")) &&
                            space_.base().rear_pulley_inertia_kg_m2 == 0.0;
    std::string which = pulley ? "rear_pulley_teeth" : "";
    if (motor) which += std::string(pulley ? " and " : "") + "rear_motor_pulley_teeth";
    result_.lookups.push_back({pulley ? pulley->parameter : motor->parameter,
                               Verdict::wheel_speed_match,
                               which + ": only the values whose K_rear = r_bw T_bm / (G T_bp) is "
                                       "within the wheel-speed match of K_front, eq. (23), are "
                                       "built"});
  }

  std::uint64_t count_of(std::size_t axis) const {
    return axis == kNone ? 1 : space_.axes()[axis].values.size();
  }

  void reject(Verdict v, std::uint64_t n) { result_.counts.reject({v, 0}, n); }

  template <typename Next>
  void lookup(const std::vector<std::pair<double, std::size_t>>& sorted, std::size_t axis,
              double lo, double hi, Design& d, std::uint64_t index, Next next) {
    const ParameterInfo* p = space_.axes()[axis].parameter;
    const std::uint64_t stride = space_.axes()[axis].stride;
    auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(lo, std::size_t{0}));
    for (; it != sorted.end() && it->first <= hi; ++it) {
      ++result_.designs_checked;
      d.*p->member = it->first;
      space_.apply_links(d);
      next(d, index + it->second * stride);
    }
  }

  // The stages apply the constraints checked on the design alone, read from kConstraintOrder:
  // stage<I> applies kConstraintOrder[I] to what the stages before it passed and hands what it
  // passes to stage<I + 1>; past the constraints checked before the metrics, leaf judges the
  // rest. A stage's rejections stand for every design beneath it (ride_height_stage counts the
  // rear belt's combinations the wheel-speed stage would look up). The weight budget has no
  // stage: an NLopt study has none (the study's rules).
  template <std::size_t I>
  void stage(Design& d, std::uint64_t index) {
    if constexpr (I == kConstraintsBeforeMetrics) {
      leaf(d, index);
    } else if constexpr (kConstraintOrder[I] == Verdict::ride_height) {
      ride_height_stage<I>(d, index);
    } else if constexpr (kConstraintOrder[I] == Verdict::wheel_speed_match) {
      wheel_speed_stage<I>(d, index);
    } else if constexpr (kConstraintOrder[I] == Verdict::belt) {
      belt_stage<I>(d, index);
    } else {
      static_assert(kConstraintOrder[I] == Verdict::weight);
      stage<I + 1>(d, index);
    }
  }

  template <std::size_t I>
  void ride_height_stage(Design& d, std::uint64_t index) {
    const std::uint64_t below = belt_.empty() ? 1 : belt_.size();
    if (rh_dep_ == kNone) {
      ++result_.designs_checked;
      if (rh_checkable_ && !evaluator_.meets_ride_height(d)) {
        reject(Verdict::ride_height, below);
      } else {
        stage<I + 1>(d, index);
      }
      return;
    }
    const double target = rh_wheel_->dependent_value(d);
    const double half = rh_half_width_in_ + kLookupWindowSlack * std::max(1.0, std::fabs(target));
    std::uint64_t passed = 0;
    lookup(rh_sorted_, rh_dep_, target - half, target + half, d, index,
           [&](Design& at, std::uint64_t i) {
             if (!evaluator_.meets_ride_height(at)) return;
             ++passed;
             stage<I + 1>(at, i);
           });
    reject(Verdict::ride_height, (count_of(rh_dep_) - passed) * below);
  }

  // The window of the belt's ratio share in which K_rear can meet the match (eq. 23).
  Evaluator::Window belt_window(const Design& d) const {
    const double k_front = derive_constants(d).k_sys_front_m_per_rad;
    // K_rear = (r_bw / G) (T_bm / T_bp), eq. (64) for the rear axle; the teeth outside the belt
    // come from d.
    double c = d.rear_wheel_diameter_in / 2.0 * units::kMetresPerInch / d.gearbox_reduction;
    if (belt_motor_ == kNone) c *= d.rear_motor_pulley_teeth;
    if (belt_pulley_ == kNone) c /= d.rear_pulley_teeth;
    return evaluator_.k_rear_window(k_front, 1.0 / c);
  }

  // Without a lookup of the rear belt, the match is checked on the design; with one, only the
  // combinations in its window are built, and while they are (shared_front_ set) designs that
  // differ only in their rear belt may share one model evaluation (exact_sharing_front).
  template <std::size_t I>
  void wheel_speed_stage(Design& d, std::uint64_t index) {
    if (belt_.empty()) {
      if (ws_checkable_ && !evaluator_.meets_wheel_speed_match(d)) {
        reject(Verdict::wheel_speed_match, 1);
      } else {
        stage<I + 1>(d, index);
      }
      return;
    }
    const auto [lo, hi] = belt_window(d);
    std::uint64_t passed = 0;
    std::optional<Metrics> front;  // the motion of this front axle, shared by its rear belts
    const bool share =
        rear_pulley_is_inert_ && !space_.has_continuous() && judge_->judges_nominal_metrics();
    shared_front_ = share ? &front : nullptr;
    auto it = std::lower_bound(belt_.begin(), belt_.end(), lo,
                               [](const BeltCombo& c, double x) { return c.ratio_part < x; });
    for (; it != belt_.end() && it->ratio_part <= hi; ++it) {
      ++result_.designs_checked;
      if (belt_pulley_ != kNone) d.rear_pulley_teeth = it->pulley_teeth;
      if (belt_motor_ != kNone) d.rear_motor_pulley_teeth = it->motor_teeth;
      space_.apply_links(d);
      if (!evaluator_.meets_wheel_speed_match(d)) continue;
      ++passed;
      stage<I + 1>(d, index + it->index_part);
    }
    shared_front_ = nullptr;
    reject(Verdict::wheel_speed_match, belt_.size() - passed);
  }

  // The belts take the pulleys, all of them inputs of the wheel-speed match: they are checked on
  // the design where the match is (no pulley is continuous).
  template <std::size_t I>
  void belt_stage(Design& d, std::uint64_t index) {
    if (ws_checkable_ && !evaluator_.meets_belts(d)) {
      reject(Verdict::belt, 1);
    } else {
      stage<I + 1>(d, index);
    }
  }

  // The motion metrics use K_front (spec Section 10) and, without a rear pulley inertia, do not
  // depend on the rear belt (eq. 44): designs that differ only in it share one model
  // evaluation, and only the rear-axle metrics are recomputed, with the model's own functions.
  void exact_sharing_front(const Design& d, std::uint64_t index, std::optional<Metrics>& front) {
    if (!front) {
      front = compute_metrics(d, study_.simulation, study_.distance_m);
      ++result_.model_evaluations;
    }
    Metrics m = *front;
    const DriveConstants c = derive_constants(d);
    m[Metric::k_sys_rear_m_per_rad] = c.k_sys_rear_m_per_rad;
    m[Metric::wheel_speed_mismatch_percent] = wheel_speed_mismatch_percent(c);
    evaluator_.set_belt_metrics(d, m);
    ++result_.designs_judged;
    record(evaluator_.judge(m), index, d, m);
  }

  void leaf(const Design& d, std::uint64_t index) {
    if (shared_front_ != nullptr) {
      exact_sharing_front(d, index, *shared_front_);
      return;
    }
    if (halted()) return;
    if (!space_.has_continuous()) {
      exact(d, index);
    } else {
      optimise(d, index);
    }
  }

  // A design with every value buildable, judged as the grid judges it: the constraints checked
  // before the metrics (which the stages have checked already: with no continuous axis each is
  // checkable, and an NLopt study has no weight budget), then the run's judge.
  void exact(const Design& d, std::uint64_t index) {
    ++result_.designs_judged;
    BeltFits belts;
    const Verdict v = evaluator_.geometric_verdict(d, belts);
    if (v != Verdict::feasible) {
      record({v, 0}, index, d, Metrics{});
      return;
    }
    const Judgement j = judge_->judge(d, belts);
    if (judge_->interrupted()) {
      result_.interrupted = true;  // cut short: not counted
      return;
    }
    // A model evaluation per scenario, or the one at the nominal values.
    result_.model_evaluations += std::max<std::uint64_t>(judge_->scenario_count(), 1);
    if (j.rejection.verdict != Verdict::feasible) {
      result_.counts.reject(j.rejection);
      return;
    }
    const bool has_metrics = j.nominal_metrics != nullptr;
    keep(index, d, has_metrics ? *j.nominal_metrics : Metrics{}, j.key, has_metrics);
  }

  // A combination of the discrete axes: NLopt optimises the continuous ones.
  void optimise(const Design& d, std::uint64_t index) {
    if (stopped()) return;
    if (options_.nlopt.budget != nullptr && options_.nlopt.budget->exhausted()) {
      result_.budget_spent = true;
      return;
    }
    ContinuousProblem p(evaluation_, space_, ContinuousProblem::Mode::combination, d);
    ++result_.designs_judged;
    if (p.infeasible()) {
      record(p.infeasible()->rejection(), index, d, Metrics{});
      return;
    }
    const std::vector<StartPoint> start{
        {"hint", options_.hint ? p.coordinates_of(*options_.hint) : p.centre()}};
    const std::vector<RunRecord> runs = solve_from_starts(p, options_.nlopt, start);
    result_.model_evaluations += p.model_evaluations();
    for (const RunRecord& r : runs) {
      ++result_.continuous_runs;
      ++result_.terminations[static_cast<std::size_t>(r.summary.termination)];
      if (r.summary.interrupted) result_.interrupted = true;
      if (r.summary.termination == Termination::budget_reached) result_.budget_spent = true;
    }
    if (result_.interrupted) return;
    if (result_.budget_spent && !p.points().best())
      return;  // not judged to the end: neither verdict
    if (const auto& best = p.points().best()) {
      record({}, index, best->design, best->metrics,
             judge_->rank_key_of(best->design, best->metrics, best->objective, best->secondary));
    } else {
      const auto binding = p.binding();
      record(binding ? binding->rejection() : Rejection{Verdict::limits, 0}, index, d,
             binding ? binding->metrics : Metrics{});
    }
  }

  // A combination judged: r is feasible or the first constraint it fails; a feasible one
  // ranks by `key` (by default its metrics').
  void record(const Rejection& r, std::uint64_t index, const Design& d, const Metrics& m) {
    record(r, index, d, m, evaluator_.rank_key(m));
  }
  void record(const Rejection& r, std::uint64_t index, const Design& d, const Metrics& m,
              const RankKey& key) {
    if (r.verdict != Verdict::feasible) {
      result_.counts.reject(r);
      return;
    }
    keep(index, d, m, key, true);
  }
  // A feasible combination: counted, ahead of the targets it ranks before, and offered to the
  // top.
  void keep(std::uint64_t index, const Design& d, const Metrics& m, const RankKey& key,
            bool has_metrics) {
    ++result_.counts.feasible;
    if (!targets_.empty()) targets_.count(key, index);
    top_.offer(key, index, d, m, has_metrics);
  }

  const Study& study_;
  const StudyEvaluation& evaluation_;
  const SearchSpace& space_;
  const BuildableOptions& options_;
  const Evaluator& evaluator_;
  std::unique_ptr<DesignJudge> judge_;  // the run's judge, this search's own
  TopK<KeptDesign> top_;
  RankTargets targets_;
  BuildableResult result_;
  std::vector<std::size_t> free_;
  bool rh_checkable_ = true;
  bool ws_checkable_ = true;
  std::optional<WheelFromRideHeight> rh_wheel_;  // the wheel looked up (plan_ride_height)
  std::size_t rh_dep_ = kNone;                   // its axis
  double rh_half_width_in_ = 0;
  std::vector<std::pair<double, std::size_t>> rh_sorted_;
  // The rear belt (plan_wheel_speed).
  struct BeltCombo {
    double ratio_part = 0;  // T_bm / T_bp over the belt's own axes
    std::uint64_t index_part = 0;
    double pulley_teeth = 0, motor_teeth = 0;
    friend bool operator<(const BeltCombo& a, const BeltCombo& b) noexcept {
      return a.ratio_part < b.ratio_part ||
             (a.ratio_part == b.ratio_part && a.index_part < b.index_part);
    }
  };
  std::size_t belt_pulley_ = kNone;
  std::size_t belt_motor_ = kNone;
  std::vector<BeltCombo> belt_;
  bool rear_pulley_is_inert_ = false;
  // While the wheel-speed stage builds a front axle's rear belts and they share its motion: that
  // motion, computed for the first of them to reach the leaf.
  std::optional<Metrics>* shared_front_ = nullptr;
};

}  // namespace

double buildable_combinations(const StudyEvaluation& evaluation, const SearchSpace& space) {
  const BuildableOptions options;
  return Enumerator(evaluation, space, options).combinations();
}

BuildableResult search_buildable(const StudyEvaluation& evaluation, const SearchSpace& space,
                                 const BuildableOptions& options) {
  return Enumerator(evaluation, space, options).run();
}

}  // namespace drivesweep
