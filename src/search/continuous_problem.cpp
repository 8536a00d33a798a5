#include "drivesweep/search/continuous_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/wheel_sync.hpp"

namespace drivesweep {
namespace {

const ParameterInfo* param(const char* name) { return find_parameter(name); }

// Everything eq. (23) and the wheel-speed match read.
const ParameterInfo* const* wheel_speed_inputs() {
  static const ParameterInfo* const inputs[] = {
      param("gearbox_reduction"),        param("front_wheel_diameter_in"),
      param("rear_wheel_diameter_in"),   param("front_pulley_teeth"),
      param("front_motor_pulley_teeth"), param("rear_pulley_teeth"),
      param("rear_motor_pulley_teeth")};
  return inputs;
}
constexpr std::size_t kWheelSpeedInputs = 7;

// The quantity the wheel-speed match limits: the mismatch in percent, or |K_front - K_rear|.
double wheel_speed_measure(const WheelSpeedMatch& w, const DriveConstants& k) {
  return w.max_mismatch_percent ? wheel_speed_mismatch_percent(k)
                                : std::fabs(k.k_sys_front_m_per_rad - k.k_sys_rear_m_per_rad);
}

// The constrained quantity a point reached, for messages: rise, mismatch or metric value.
double reached_value(const Study& study, const ProblemConstraint& c, const Design& d,
                     const Metrics& m) {
  switch (c.verdict) {
    case Verdict::ride_height:
      return wheel_radius_difference_in(d);
    case Verdict::wheel_speed_match:
      return wheel_speed_measure(*study.constraints.wheel_speed_match, derive_constants(d));
    default:
      return m[study.constraints.limits[c.limit].metric];
  }
}

// The NLopt value of an objective: minimised, and the penalty where it is not finite.
double nlopt_value(const Objective& objective, double value) {
  if (!std::isfinite(value)) return kNloptPenalty;
  return objective.maximize ? -value : value;
}

// The fewest of `count` scenarios that make a share of at least p, as RobustJudge counts it.
std::uint64_t scenarios_for_share(double p, std::uint64_t count) {
  const auto s = static_cast<double>(count);
  auto k = static_cast<std::uint64_t>(std::ceil(p * s));
  while (k > 1 && static_cast<double>(k - 1) / s >= p) --k;
  while (k < count && static_cast<double>(k) / s < p) ++k;
  return std::clamp<std::uint64_t>(k, 1, count);
}

}  // namespace

std::string describe_limit(const MetricLimit& l, bool is_max) {
  return std::string(to_string(l.metric)) +
         (is_max ? " <= " + format_value(*l.max) : " >= " + format_value(*l.min));
}

ContinuousProblem::ContinuousProblem(const StudyEvaluation& evaluation, const SearchSpace& space,
                                     Mode mode, const Design& fixed)
    : study_(evaluation.study()),
      space_(space),
      evaluator_(evaluation.nominal()),
      fixed_(fixed),
      points_(study_, evaluator_, constraints_),
      judge_(evaluation.make_judge()),
      hear_([this](const Design& d, const Metrics& m) { hear_scenario(d, m); }) {
  const auto& axes = space.axes();
  for (const SpaceAxis& a : axes) {
    const bool varies = mode == Mode::relaxation || a.continuous;
    roles_.push_back(varies ? Role::variable : Role::fixed);
    lo_.push_back(a.lo);
    hi_.push_back(a.hi);
  }
  eliminate_ride_height();
  if (mode == Mode::relaxation) eliminate_rear_pulley();
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (roles_[i] != Role::variable) continue;
    if (hi_[i] - lo_[i] <= 1e-12 * std::max(1.0, std::fabs(hi_[i]))) {
      roles_[i] = Role::fixed;  // an interval shrunk to a point
      fixed_.*axes[i].parameter->member = lo_[i];
      continue;
    }
    variables_.push_back({i, lo_[i], hi_[i]});
  }
  space_.apply_links(fixed_);
  add_constraints();
}

void ContinuousProblem::eliminate_ride_height() {
  const auto& rh = study_.constraints.ride_height;
  if (!rh || !rh->within_round_off()) return;
  auto is_variable = [&](std::size_t i) { return roles_[i] == Role::variable; };
  rh_ = wheel_from_ride_height(study_, space_, is_variable);
  if (!rh_) return;
  const std::size_t dep = rh_->dependent_axis;
  const std::optional<std::size_t> other = rh_->other_axis;
  const std::string dependent_name(rh_->dependent->name);
  const std::string other_name(rh_->other->name);
  roles_[dep] = Role::eliminated;
  eliminations_.push_back(
      {rh_->dependent, Verdict::ride_height,
       dependent_name + " = " + rh_->expression() + " (ride_height at tolerance 0)"});
  const double lo_dep = lo_[dep], hi_dep = hi_[dep];
  std::string why;
  if (other && is_variable(*other)) {
    lo_[*other] = std::max(lo_[*other], lo_dep - rh_->shift_in);
    hi_[*other] = std::min(hi_[*other], hi_dep - rh_->shift_in);
    if (lo_[*other] <= hi_[*other]) return;
    why = "no " + other_name + " in its range gives a " + dependent_name + " in " +
          format_value(lo_dep) + ".." + format_value(hi_dep);
  } else {
    const double v = rh_->dependent_value(fixed_);
    const double eps = 1e-12 * std::max(1.0, std::fabs(v));
    if (v >= lo_dep - eps && v <= hi_dep + eps) return;
    why = other_name + " " + format_value(fixed_.*rh_->other->member) + " needs " + dependent_name +
          " " + format_value(v) + ", outside " + format_value(lo_dep) + ".." + format_value(hi_dep);
  }
  infeasible_ = Binding{Verdict::ride_height,
                        0,
                        "ride_height (rear - front wheel radius = " +
                            format_value(rh->rear_radius_minus_front_radius_in) + " in)",
                        why,
                        0.0,
                        false,
                        fixed_,
                        Metrics{}};
}

void ContinuousProblem::eliminate_rear_pulley() {
  if (!study_.constraints.wheel_speed_match) return;
  const ParameterInfo* rear_pulley = param("rear_pulley_teeth");
  if (space_.root(rear_pulley) != rear_pulley) return;
  const auto i = space_.axis_of(rear_pulley);
  if (!i || roles_[*i] != Role::variable) return;
  // With a rear pulley inertia the metrics depend on T_bp (eq. 44): keep it a variable.
  if (space_.axis_of(param("rear_pulley_inertia_kg_m2")) || fixed_.rear_pulley_inertia_kg_m2 != 0) {
    return;
  }
  const ParameterInfo* const* inputs = wheel_speed_inputs();
  for (std::size_t k = 0; k < kWheelSpeedInputs; ++k) {
    if (inputs[k] != rear_pulley && space_.root(inputs[k]) == rear_pulley) return;
  }
  roles_[*i] = Role::eliminated;
  rear_pulley_from_sync_ = true;
  eliminations_.push_back({rear_pulley, Verdict::wheel_speed_match,
                           "rear_pulley_teeth = rear_motor_pulley_teeth * r_bw / (G K_front), "
                           "eq. (23), within " +
                               format_value(lo_[*i]) + ".." + format_value(hi_[*i])});
}

bool ContinuousProblem::depends_on_variables(std::span<const ParameterInfo* const> inputs) const {
  for (const ParameterInfo* p : inputs) {
    const auto i = space_.axis_of(p);
    if (i && roles_[*i] != Role::fixed) return true;
  }
  return false;
}

void ContinuousProblem::add_constraints() {
  for (const Verdict v : kConstraintOrder) {
    switch (v) {
      case Verdict::ride_height:
        add_ride_height();
        break;
      case Verdict::wheel_speed_match:
        add_wheel_speed_match();
        break;
      case Verdict::belt:
        check_fixed_belts();
        break;
      case Verdict::limits:
        add_limits();
        break;
      default:  // the weight budget and reaching the objective: judged at each point only
        break;
    }
  }
}

void ContinuousProblem::fail_fixed(Verdict v, const std::string& what, double reached) {
  if (infeasible_) return;  // the first constraint the fixed parameters fail
  infeasible_ =
      Binding{v,       0,     what,   "the fixed parameters reach " + format_value(reached),
              reached, false, fixed_, Metrics{}};
}

void ContinuousProblem::add_ride_height() {
  const Constraints& c = study_.constraints;
  if (!c.ride_height || rh_) return;
  const ParameterInfo* wheels[] = {param("front_wheel_diameter_in"),
                                   param("rear_wheel_diameter_in")};
  const std::string what = "ride_height: rear - front wheel radius = " +
                           format_value(c.ride_height->rear_radius_minus_front_radius_in) +
                           " in within " + format_value(c.ride_height->applied_tolerance_in()) +
                           " in";
  if (depends_on_variables(wheels)) {
    constraints_.push_back({Verdict::ride_height, 0, false, what});
  } else if (!evaluator_.meets_ride_height(fixed_)) {
    fail_fixed(Verdict::ride_height, what, wheel_radius_difference_in(fixed_));
  }
}

void ContinuousProblem::add_wheel_speed_match() {
  if (!study_.constraints.wheel_speed_match) return;
  const WheelSpeedMatch& w = *study_.constraints.wheel_speed_match;
  const std::string what =
      w.max_mismatch_percent
          ? "wheel_speed_match: mismatch <= " + format_value(*w.max_mismatch_percent) + " %"
          : "wheel_speed_match: |K_front - K_rear| <= " +
                format_value(*w.max_k_sys_difference_m_per_rad) + " m/rad";
  if (depends_on_variables({wheel_speed_inputs(), kWheelSpeedInputs})) {
    constraints_.push_back({Verdict::wheel_speed_match, 0, false, what});
  } else if (!evaluator_.meets_wheel_speed_match(fixed_)) {
    fail_fixed(Verdict::wheel_speed_match, what,
               wheel_speed_mismatch_percent(derive_constants(fixed_)));
  }
}

// The belts depend on the pulleys' tooth counts alone, which a combination fixes (the
// relaxation, a bound, leaves them out).
void ContinuousProblem::check_fixed_belts() {
  const ParameterInfo* pulleys[] = {param("front_pulley_teeth"), param("front_motor_pulley_teeth"),
                                    param("rear_pulley_teeth"), param("rear_motor_pulley_teeth")};
  if (!study_.constraints.belts || depends_on_variables(pulleys) ||
      evaluator_.meets_belts(fixed_)) {
    return;
  }
  const BeltFit front = evaluator_.front_belt(fixed_);
  const BeltFit failed = front.fits ? evaluator_.rear_belt(fixed_) : front;
  fail_fixed(Verdict::belt,
             std::string("belt: no stock ") + (front.fits ? "rear" : "front") +
                 " belt within its tolerance of the chassis's centre distance (error, in)",
             failed.center_error_in);
}

// Each side of each limit, in the listed order: a minimum then a maximum.
void ContinuousProblem::add_limits() {
  const std::vector<MetricLimit>& limits = study_.constraints.limits;
  for (std::size_t i = 0; i < limits.size(); ++i) {
    if (limits[i].min)
      constraints_.push_back({Verdict::limits, i, false, describe_limit(limits[i], false)});
    if (limits[i].max)
      constraints_.push_back({Verdict::limits, i, true, describe_limit(limits[i], true)});
  }
}

Design ContinuousProblem::design_at(std::span<const double> x) const {
  Design d = fixed_;
  const auto& axes = space_.axes();
  for (std::size_t j = 0; j < variables_.size(); ++j) {
    d.*axes[variables_[j].axis].parameter->member = x[j];
  }
  space_.apply_links(d);
  if (rh_) {
    d.*rh_->dependent->member = rh_->dependent_value(d);
    space_.apply_links(d);
  }
  if (rear_pulley_from_sync_) {
    const std::size_t i = *space_.axis_of(param("rear_pulley_teeth"));
    d.rear_pulley_teeth = std::clamp(rear_pulley_teeth_for_sync(d), lo_[i], hi_[i]);
    space_.apply_links(d);
  }
  return d;
}

std::vector<double> ContinuousProblem::coordinates_of(const Design& d) const {
  std::vector<double> x;
  for (const ProblemVariable& v : variables_) {
    x.push_back(std::clamp(d.*space_.axes()[v.axis].parameter->member, v.lo, v.hi));
  }
  return x;
}

std::vector<double> ContinuousProblem::centre() const {
  std::vector<double> x;
  for (const ProblemVariable& v : variables_) x.push_back(0.5 * (v.lo + v.hi));
  return x;
}

std::vector<double> ContinuousProblem::constraint_values(const Design& d, const Metrics& m) const {
  const Constraints& c = study_.constraints;
  std::vector<double> g;
  g.reserve(constraints_.size());
  for (const ProblemConstraint& pc : constraints_) {
    double v = 0;
    if (pc.verdict == Verdict::ride_height) {
      const double tol = c.ride_height->applied_tolerance_in();
      v = (c.ride_height->deviation_in(d) - tol) / std::max(tol, 1e-3);
    } else if (pc.verdict == Verdict::wheel_speed_match) {
      const WheelSpeedMatch& w = *c.wheel_speed_match;
      const double limit =
          w.max_mismatch_percent ? *w.max_mismatch_percent : *w.max_k_sys_difference_m_per_rad;
      // Scaled by the limit, or by 0.01 % (1e-6 m/rad) when the limit is smaller.
      const double scale = std::max(limit, w.max_mismatch_percent ? 0.01 : 1e-6);
      v = (wheel_speed_measure(w, derive_constants(d)) - limit) / scale;
    } else {
      const MetricLimit& l = c.limits[pc.limit];
      const double x = m[l.metric];
      const double bound = pc.is_max ? *l.max : *l.min;
      const double scale = bound != 0 ? std::fabs(bound) : 1.0;
      v = pc.is_max ? (x - bound) / scale : (bound - x) / scale;
    }
    g.push_back(std::isfinite(v) ? v : kNloptPenalty);
  }
  return g;
}

const ContinuousProblem::PointValue& ContinuousProblem::value_at(std::span<const double> x) {
  if (has_last_ && std::equal(x.begin(), x.end(), last_.x.begin(), last_.x.end())) return last_;
  const Design d = design_at(x);
  last_.x.assign(x.begin(), x.end());
  judge_point(d);
  has_last_ = !judge_->interrupted();
  return last_;
}

void ContinuousProblem::judge_point(const Design& d) {
  scenario_g_.clear();
  scenario_reached_.clear();
  heard_ = 0;
  const Judgement j = judge_->judge_each_scenario(d, hear_);  // hear_scenario hears every one
  if (judge_->interrupted()) {
    // Cut short by a stop: a value for NLopt, which stops next, and nothing kept.
    last_.f = kNloptPenalty;
    last_.g.assign(constraints_.size(), kNloptPenalty);
    return;
  }
  evaluations_ += heard_;
  last_.f = nlopt_value(*study_.objective, j.objective);
  aggregate_scenarios();
  const bool feasible = evaluator_.geometric_verdict(d) == Verdict::feasible &&
                        j.rejection.verdict == Verdict::feasible;
  // The nominal metrics: the judge's own when it computed them, else computed when kept.
  auto nominal = [&] {
    if (j.nominal_metrics != nullptr) return *j.nominal_metrics;
    Metrics m = compute_metrics(d, study_.simulation, study_.distance_m);
    evaluator_.set_belt_metrics(d, m);
    ++evaluations_;
    return m;
  };
  points_.offer(d, feasible, j.objective, j.secondary, last_.g, nominal,
                [&](std::size_t i) { return reached_[i]; });
}

void ContinuousProblem::hear_scenario(const Design& d, const Metrics& m) {
  ++heard_;
  std::vector<double> g = constraint_values(d, m);
  const bool reached = std::isfinite(m[study_.objective->metric]);
  for (std::size_t i = 0; i < constraints_.size(); ++i) {
    const ProblemConstraint& c = constraints_[i];
    // A limit met with a probability is failed where the objective is not reached.
    const bool by_share =
        c.verdict == Verdict::limits && study_.constraints.limits[c.limit].probability;
    scenario_g_.push_back(by_share && !reached ? kNloptPenalty : g[i]);
    scenario_reached_.push_back(reached_value(study_, c, d, m));
  }
}

void ContinuousProblem::aggregate_scenarios() {
  const std::size_t n = constraints_.size();
  const std::uint64_t count = heard_;
  last_.g.assign(n, 0);
  reached_.assign(n, 0);
  std::vector<std::pair<double, std::uint64_t>> column(count);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint64_t s = 0; s < count; ++s) column[s] = {scenario_g_[s * n + i], s};
    const ProblemConstraint& c = constraints_[i];
    const std::optional<double>& p = c.verdict == Verdict::limits
                                         ? study_.constraints.limits[c.limit].probability
                                         : std::nullopt;
    // Every scenario: the greatest value; a share p: the k-th smallest, met when at least k
    // scenarios meet it.
    const std::uint64_t k = p ? scenarios_for_share(*p, count) : count;
    const auto kth = column.begin() + static_cast<std::ptrdiff_t>(k - 1);
    std::nth_element(column.begin(), kth, column.end());
    last_.g[i] = kth->first;
    reached_[i] = scenario_reached_[kth->second * n + i];
  }
}

std::optional<Binding> ContinuousProblem::binding() const {
  if (infeasible_) return infeasible_;
  return points_.closest();
}

void ContinuousProblem::stop_on(const std::atomic<bool>* stop) { judge_->stop_on(stop); }

}  // namespace drivesweep
