#include "sweep/pruned_plan.hpp"

#include <algorithm>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

enum class Group { outer, wheels, rear };

// Sub-grids larger than this are not listed; the plain enumeration takes such studies.
constexpr std::uint64_t kMaxListed = 10'000'000;
// The K_rear window is widened by this much before the exact check, so that round-off in the
// window's arithmetic can never drop a design the exact check would pass.
constexpr double kWindowSlack = 1e-9;

Group group_of(const ParameterInfo* p) {
  if (p->member == &Design::front_wheel_diameter_in ||
      p->member == &Design::rear_wheel_diameter_in) {
    return Group::wheels;
  }
  if (p->member == &Design::rear_pulley_teeth || p->member == &Design::rear_motor_pulley_teeth) {
    return Group::rear;
  }
  return Group::outer;
}

bool is_varying(const Study& study, const ParameterInfo* p) {
  const ParameterAxis* a = study.axis(p);
  return a != nullptr && a->varies();
}

// Calls f(digit index part, design) for every combination of `slots` on top of `base`.
template <class Slots, class F>
void for_each_combination(const Slots& slots, const Grid& grid, F&& f) {
  std::uint64_t count = 1;
  for (const auto& s : slots) count *= s.axis->values.size();
  for (std::uint64_t c = 0; c < count; ++c) {
    Design d = grid.base();
    std::uint64_t rest = c;
    std::uint64_t index_part = 0;
    for (auto it = slots.rbegin(); it != slots.rend(); ++it) {
      const std::uint64_t n = it->axis->values.size();
      const std::uint64_t digit = rest % n;
      rest /= n;
      d.*it->axis->parameter->member = it->axis->values[static_cast<std::size_t>(digit)];
      index_part += digit * it->stride;
    }
    grid.apply_links(d);
    f(index_part, d);
  }
}

}  // namespace

std::optional<PrunedPlan> PrunedPlan::make(const Study& study, const Grid& grid,
                                           const Evaluator& evaluator) {
  PrunedPlan plan(study, grid, evaluator);
  std::vector<AxisSlot> wheels, rear;
  std::uint64_t wheel_count = 1, rear_count = 1;
  for (std::size_t k = 0; k < grid.varying().size(); ++k) {
    const AxisSlot slot{grid.varying()[k], grid.stride(k)};
    switch (group_of(slot.axis->parameter)) {
      case Group::outer:
        plan.outer_.push_back(slot);
        plan.outer_count_ *= slot.axis->values.size();
        break;
      case Group::wheels:
        wheels.push_back(slot);
        wheel_count *= slot.axis->values.size();
        break;
      case Group::rear:
        rear.push_back(slot);
        rear_count *= slot.axis->values.size();
        break;
    }
  }
  if (wheel_count > kMaxListed || rear_count > kMaxListed) return std::nullopt;
  for (const Grid::Link& link : grid.links()) {
    const Group target = group_of(link.target);
    const bool root_varies = is_varying(study, link.root);
    const Group root = group_of(link.root);
    if (!root_varies || root == target) continue;  // a constant, or inside one group
    if (target != Group::rear || root != Group::outer) return std::nullopt;
  }
  auto from_rear = [&](double Design::*member) {
    for (const AxisSlot& s : rear) {
      if (s.axis->parameter->member == member) return true;
    }
    for (const Grid::Link& link : grid.links()) {
      if (link.target->member == member) {
        return group_of(link.root) == Group::rear && is_varying(study, link.root);
      }
    }
    return false;
  };
  plan.pulley_in_rear_ = from_rear(&Design::rear_pulley_teeth);
  plan.motor_in_rear_ = from_rear(&Design::rear_motor_pulley_teeth);
  plan.build_wheel_pairs(wheels);
  plan.build_rear_combos(rear);
  plan.ride_rejected_ = (wheel_count - plan.pairs_.size()) * plan.outer_count_ * rear_count;
  return plan;
}

void PrunedPlan::build_wheel_pairs(const std::vector<AxisSlot>& wheels) {
  for_each_combination(wheels, *grid_, [&](std::uint64_t index_part, const Design& d) {
    if (evaluator_->meets_ride_height(d)) {
      pairs_.push_back({d.front_wheel_diameter_in, d.rear_wheel_diameter_in, index_part});
    }
  });
}

void PrunedPlan::build_rear_combos(const std::vector<AxisSlot>& rear) {
  for_each_combination(rear, *grid_, [&](std::uint64_t index_part, const Design& d) {
    const double motor = motor_in_rear_ ? d.rear_motor_pulley_teeth : 1.0;
    const double pulley = pulley_in_rear_ ? d.rear_pulley_teeth : 1.0;
    rear_.push_back({motor / pulley, d.rear_pulley_teeth, d.rear_motor_pulley_teeth, index_part});
  });
  std::sort(rear_.begin(), rear_.end());
  rear_ratios_.reserve(rear_.size());
  for (const RearCombo& c : rear_) rear_ratios_.push_back(c.ratio_part);
}

std::uint64_t PrunedPlan::set_outer(std::uint64_t outer_index, Design& d) const noexcept {
  d = grid_->base();
  std::uint64_t index_part = 0;
  for (auto it = outer_.rbegin(); it != outer_.rend(); ++it) {
    const std::uint64_t n = it->axis->values.size();
    const std::uint64_t digit = outer_index % n;
    outer_index /= n;
    d.*it->axis->parameter->member = it->axis->values[static_cast<std::size_t>(digit)];
    index_part += digit * it->stride;
  }
  return index_part;
}

std::pair<std::size_t, std::size_t> PrunedPlan::rear_window(const Design& d,
                                                            double k_front) const noexcept {
  const auto& match = study_->constraints.wheel_speed_match;
  if (!match) return {0, rear_.size()};
  const double tolerance = match->max_k_sys_difference_m_per_rad
                               ? *match->max_k_sys_difference_m_per_rad
                               : *match->max_mismatch_percent / 100.0 * k_front;
  // K_rear = r_b (T_motor / T_pulley) / G, and T_motor / T_pulley = ratio_part * multiplier.
  const double multiplier = (motor_in_rear_ ? 1.0 : d.rear_motor_pulley_teeth) /
                            (pulley_in_rear_ ? 1.0 : d.rear_pulley_teeth);
  const double rear_radius_m = d.rear_wheel_diameter_in / 2.0 * units::kMetresPerInch;
  const double to_ratio = d.gearbox_reduction / (rear_radius_m * multiplier);
  const double lo = std::max(0.0, (k_front - tolerance) * to_ratio) * (1.0 - kWindowSlack);
  const double hi = (k_front + tolerance) * to_ratio * (1.0 + kWindowSlack);
  const auto first = std::lower_bound(rear_ratios_.begin(), rear_ratios_.end(), lo);
  const auto last = std::upper_bound(first, rear_ratios_.end(), hi);
  return {static_cast<std::size_t>(first - rear_ratios_.begin()),
          static_cast<std::size_t>(last - rear_ratios_.begin())};
}

void PrunedPlan::evaluate_group(std::uint64_t g, WorkerState& state) const {
  const WheelPair& pair = pairs_[static_cast<std::size_t>(g % pairs_.size())];
  Design d;
  const std::uint64_t index_base = set_outer(g / pairs_.size(), d) + pair.index_part;
  d.front_wheel_diameter_in = pair.front_in;
  d.rear_wheel_diameter_in = pair.rear_in;
  grid_->apply_links(d);  // rear-belt parameters linked to outer ones
  const double k_front = axle_k_sys_m_per_rad(d.front_wheel_diameter_in, d.gearbox_reduction,
                                              d.front_pulley_teeth, d.front_motor_pulley_teeth);
  const auto [first, last] = rear_window(d, k_front);
  state.reject(Verdict::wheel_speed_match, rear_.size() - (last - first));
  // The motion depends on K_front only, so it is computed once per group; unless the rear
  // pulley has inertia, whose reflected share I_rp / (G R_b)^2 (eq. 44) depends on R_b.
  const bool motion_needs_rear = d.rear_pulley_inertia_kg_m2 != 0.0;
  // Then, unless a limit or the objective reads a rear-axle metric, so are the verdict and the
  // rank key, and a design without an observer costs its K_rear and one comparison.
  const bool verdict_shared = !motion_needs_rear && !evaluator_->reads_rear_axle_metrics();
  std::optional<Metrics> front;
  Verdict shared_verdict = Verdict::feasible;
  double shared_key = 0;
  for (std::size_t i = first; i < last; ++i) {
    const RearCombo& combo = rear_[i];
    if (pulley_in_rear_) d.rear_pulley_teeth = combo.pulley_teeth;
    if (motor_in_rear_) d.rear_motor_pulley_teeth = combo.motor_pulley_teeth;
    const double k_rear = axle_k_sys_m_per_rad(d.rear_wheel_diameter_in, d.gearbox_reduction,
                                               d.rear_pulley_teeth, d.rear_motor_pulley_teeth);
    if (!evaluator_->meets_wheel_speed_match(k_front, k_rear)) {
      state.reject(Verdict::wheel_speed_match);
      continue;
    }
    if (!front || motion_needs_rear) {
      front = compute_metrics(d, study_->simulation, study_->distance_m);
      double objective = 0;
      shared_verdict = evaluator_->judge(*front, objective);
      if (shared_verdict == Verdict::feasible) shared_key = evaluator_->rank_key(objective);
    }
    const std::uint64_t index = index_base + combo.index_part;
    if (verdict_shared && !state.observer) {
      if (shared_verdict == Verdict::feasible) {
        state.accept(shared_key, index);
      } else {
        state.reject(shared_verdict);
      }
      continue;
    }
    Metrics m = *front;
    m[Metric::k_sys_rear_m_per_rad] = k_rear;
    m[Metric::wheel_speed_mismatch_percent] = wheel_speed_mismatch_percent(k_front, k_rear);
    double objective = 0;
    const Verdict v = verdict_shared ? shared_verdict : evaluator_->judge(m, objective);
    if (v == Verdict::feasible) {
      state.accept(verdict_shared ? shared_key : evaluator_->rank_key(objective), index, d, m);
    } else {
      state.reject(v);
    }
  }
}

}  // namespace drivesweep
