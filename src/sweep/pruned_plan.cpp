#include "sweep/pruned_plan.hpp"

#include "sweep/pruned_plan_axes.hpp"

#include <algorithm>
#include <span>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

// Sub-grids larger than this are not listed; the plain enumeration takes such studies.
constexpr std::uint64_t kMaxListed = 10'000'000;

// Sets the digits of combination `index` of `slots` (the last slot fastest) in d, with a part
// axis's followers under kFollowers (none of the slots has any without it); returns their part of
// the grid index.
// Inlined: it runs once per group, where a call costs as much as its work.
template <bool kFollowers, class Slots>
[[gnu::always_inline]] inline std::uint64_t set_digits(const Slots& slots, std::uint64_t index,
                                                       Design& d) noexcept {
  std::uint64_t index_part = 0;
  for (auto it = slots.rbegin(); it != slots.rend(); ++it) {
    const std::uint64_t n = it->axis->values.size();
    const std::uint64_t digit = index % n;
    index /= n;
    const auto i = static_cast<std::size_t>(digit);
    d.*it->axis->parameter->member = it->axis->values[i];
    if constexpr (kFollowers) {
      if (it->followers != nullptr) {
        for (const ParameterAxis* f : *it->followers) d.*f->parameter->member = f->values[i];
      }
    }
    index_part += digit * it->stride;
  }
  return index_part;
}

// Calls f(grid index part, design) for every combination of `slots` on top of the grid's base.
template <class Slots, class F>
void for_each_combination(const Slots& slots, const Grid& grid, F&& f) {
  std::uint64_t count = 1;
  for (const auto& s : slots) count *= s.axis->values.size();
  for (std::uint64_t c = 0; c < count; ++c) {
    Design d = grid.base();
    const std::uint64_t index_part = set_digits<true>(slots, c, d);
    grid.apply_links(d);
    f(index_part, d);
  }
}

// The secondary objective's value for a design of a group whose motion metrics are `shared`:
// a rear-axle metric from the design's own K_rear (the shared metrics are of another rear belt).
// (A rear belt's metric is no group's: a study ranked by one judges each design on its own.)
double secondary_value(Metric secondary, const Metrics& shared, double k_front,
                       double k_rear) noexcept {
  switch (secondary) {
    case Metric::k_sys_rear_m_per_rad:
      return k_rear;
    case Metric::wheel_speed_mismatch_percent:
      return wheel_speed_mismatch_percent(k_front, k_rear);
    default:
      return shared[secondary];
  }
}

}  // namespace

std::optional<PrunedPlan> PrunedPlan::make(const Study& study, const Grid& grid,
                                           const Evaluator& evaluator) {
  PrunedPlan plan(study, grid, evaluator);
  std::vector<AxisSlot> wheels, rear;
  std::uint64_t wheel_count = 1, rear_count = 1;
  for (std::size_t k = 0; k < grid.varying().size(); ++k) {
    const AxisSlot slot{grid.varying()[k], grid.stride(k), k,
                        grid.followers(k).empty() ? nullptr : &grid.followers(k)};
    const std::optional<AxisClass> axis_class = class_of(grid, k);
    if (!axis_class) return std::nullopt;
    switch (*axis_class) {
      case AxisClass::outer:
        if (is_kinematic(k, grid)) {
          plan.kinematic_.push_back(slot);
          plan.kinematic_count_ *= slot.axis->values.size();
        } else {
          plan.motion_.push_back(slot);
          plan.motion_count_ *= slot.axis->values.size();
        }
        break;
      case AxisClass::wheels:
        wheels.push_back(slot);
        wheel_count *= slot.axis->values.size();
        break;
      case AxisClass::rear:
        rear.push_back(slot);
        rear_count *= slot.axis->values.size();
        break;
    }
  }
  if (wheel_count > kMaxListed || rear_count > kMaxListed) return std::nullopt;
  // The robot's mass is set per group: no part of the rear belt may carry mass.
  for (const std::size_t k : grid.parts_mass().varying_axes_with_mass()) {
    if (class_of(grid.varying()[k]->parameter) == AxisClass::rear) return std::nullopt;
  }
  for (const Grid::Link& link : grid.links()) {
    const AxisClass target = class_of(link.target);
    const bool root_varies = is_varying(study, link.root);
    const AxisClass root = class_of(link.root);
    if (!root_varies || root == target) continue;  // a constant, or inside one group
    if (target != AxisClass::rear || root != AxisClass::outer) return std::nullopt;
  }
  auto from_rear = [&](double Design::*member) {
    for (const AxisSlot& s : rear) {
      if (s.axis->parameter->member == member) return true;
      for (const ParameterAxis* f : grid.followers(s.varying)) {
        if (f->parameter->member == member) return true;
      }
    }
    for (const Grid::Link& link : grid.links()) {
      if (link.target->member == member) {
        return class_of(link.root) == AxisClass::rear && is_varying(study, link.root);
      }
    }
    return false;
  };
  auto leads_parts = [](const AxisSlot& s) { return s.followers != nullptr; };
  plan.parts_ = grid.parts_mass().active() || std::ranges::any_of(plan.kinematic_, leads_parts) ||
                std::ranges::any_of(plan.motion_, leads_parts);
  plan.fits_belts_ = evaluator.has_belts() || evaluator.has_weight();
  plan.pulley_in_rear_ = from_rear(&Design::rear_pulley_teeth);
  plan.motor_in_rear_ = from_rear(&Design::rear_motor_pulley_teeth);
  plan.build_wheel_pairs(wheels);
  plan.build_rear_combos(rear);
  plan.ride_rejected_ =
      (wheel_count - plan.pairs_.size()) * plan.kinematic_count_ * plan.motion_count_ * rear_count;
  return plan;
}

void PrunedPlan::build_wheel_pairs(const std::vector<AxisSlot>& wheels) {
  for_each_combination(wheels, *grid_, [&](std::uint64_t index_part, const Design& d) {
    if (evaluator_->meets_ride_height(d)) {
      const double front_radius_m = d.front_wheel_diameter_in / 2.0 * units::kMetresPerInch;
      const double rear_radius_m = d.rear_wheel_diameter_in / 2.0 * units::kMetresPerInch;
      pairs_.push_back({d.front_wheel_diameter_in, d.rear_wheel_diameter_in, front_radius_m,
                        1.0 / rear_radius_m, index_part});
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

void PrunedPlan::set_rear_window(GroupSetup& group, double k_front,
                                 double to_ratio) const noexcept {
  group.first = 0;
  group.last = rear_.size();
  if (!study_->constraints.wheel_speed_match) return;
  // The window's arithmetic multiplies by reciprocals where the exact check divides: a few ulps
  // off, which the window's slack covers.
  const auto [lo, hi] = evaluator_->k_rear_window(k_front, to_ratio);
  const auto first = std::lower_bound(rear_ratios_.begin(), rear_ratios_.end(), lo);
  const auto last = std::upper_bound(first, rear_ratios_.end(), hi);
  group.first = static_cast<std::size_t>(first - rear_ratios_.begin());
  group.last = static_cast<std::size_t>(last - rear_ratios_.begin());
}

void PrunedPlan::start_run(const OuterDesign& outer, const WheelPair& pair,
                           GroupSetup& run) const noexcept {
  Design& d = run.design;
  d = outer.design;
  run.index_base = outer.index_part + pair.index_part;
  d.front_wheel_diameter_in = pair.front_in;
  d.rear_wheel_diameter_in = pair.rear_in;
  grid_->apply_links(d);  // rear-belt parameters linked to outer ones
  // The exact K_front, as the plain enumeration's check computes it.
  run.k_front = axle_k_sys_m_per_rad(pair.front_in, d.gearbox_reduction, d.front_pulley_teeth,
                                     d.front_motor_pulley_teeth);
  run.first_match = run.last;
  for (std::size_t i = run.first; i < run.last; ++i) {
    set_rear(rear_[i], d);
    if (meets_match(d, run.k_front)) {
      run.first_match = i;
      break;
    }
  }
}

void PrunedPlan::set_rear(const RearCombo& combo, Design& d) const noexcept {
  if (pulley_in_rear_) d.rear_pulley_teeth = combo.pulley_teeth;
  if (motor_in_rear_) d.rear_motor_pulley_teeth = combo.motor_pulley_teeth;
}

double PrunedPlan::k_rear(const Design& d) const noexcept {
  return axle_k_sys_m_per_rad(d.rear_wheel_diameter_in, d.gearbox_reduction, d.rear_pulley_teeth,
                              d.rear_motor_pulley_teeth);
}

bool PrunedPlan::meets_match(const Design& d, double k_front) const noexcept {
  return evaluator_->meets_wheel_speed_match(k_front, k_rear(d));
}

void PrunedPlan::set_outer_design(std::uint64_t kinematic_index,
                                  OuterDesign& outer) const noexcept {
  Design& d = outer.design;
  d = grid_->base();
  outer.index_part = parts_ ? set_digits<true>(kinematic_, kinematic_index, d)
                            : set_digits<false>(kinematic_, kinematic_index, d);
  grid_->apply_links(d);  // none leads from a wheel or a rear-belt axis into it (make)
  outer.inverse_front_reduction =
      1.0 / (d.gearbox_reduction * (d.front_pulley_teeth / d.front_motor_pulley_teeth));
  // K_rear = r_b (T_motor / T_pulley) / G, and T_motor / T_pulley = ratio_part * (the rear-belt
  // teeth outside the rear-belt axes), so ratio_part = K_rear * to_ratio.
  outer.ratio_per_inverse_radius = d.gearbox_reduction *
                                   (pulley_in_rear_ ? 1.0 : d.rear_pulley_teeth) /
                                   (motor_in_rear_ ? 1.0 : d.rear_motor_pulley_teeth);
}

void PrunedPlan::evaluate_groups(std::uint64_t begin, std::uint64_t end, GroupQueue& queue,
                                 WorkerState& state) const {
  std::uint64_t motion = begin % motion_count_;
  const std::uint64_t run = begin / motion_count_;
  std::uint64_t kinematic = run / pairs_.size();
  std::size_t pair = static_cast<std::size_t>(run % pairs_.size());
  // Consecutive runs step through the pairs; the outer design is set again when they wrap round.
  OuterDesign outer;
  set_outer_design(kinematic, outer);
  const bool parts = parts_;  // read once: the loop's stores might alias it
  for (std::uint64_t g = begin; g < end;) {
    const std::uint64_t groups = std::min(end - g, motion_count_ - motion);
    if (parts) {
      evaluate_run<true>(outer, pairs_[pair], motion, groups, queue, state);
    } else {
      evaluate_run<false>(outer, pairs_[pair], motion, groups, queue, state);
    }
    g += groups;
    motion = 0;
    if (++pair == pairs_.size() && g < end) {
      pair = 0;
      set_outer_design(++kinematic, outer);
    }
  }
  if (queue.queued > 0) finish_queued(queue, state);
}

template <bool kParts>
void PrunedPlan::evaluate_run(const OuterDesign& outer, const WheelPair& pair, std::uint64_t motion,
                              std::uint64_t groups, GroupQueue& queue, WorkerState& state) const {
  GroupSetup run;
  // The K_rear window needs only the outer design and the wheels: a run with no rear-belt
  // combination in it (most of them) is counted without being built.
  set_rear_window(run, pair.front_radius_m * outer.inverse_front_reduction,
                  outer.ratio_per_inverse_radius * pair.inverse_rear_radius_m);
  if (run.first == run.last) {
    state.reject(Verdict::wheel_speed_match, groups * rear_.size());
    return;
  }
  start_run(outer, pair, run);
  // A judge that does not judge by the nominal metrics (across scenarios) computes every design's
  // own motion: no group of the run shares one.
  if (!state.judges_nominal_metrics) run.first_match = run.last;
  for (std::uint64_t m = motion; m < motion + groups; ++m) {
    GroupSetup& group = queue.groups[queue.queued];
    group = run;
    if (!motion_.empty()) {
      group.index_base += set_digits<kParts>(motion_, m, group.design);
      grid_->apply_links(group.design);
    }
    // The robot's mass, the same for every design of the group (make).
    if constexpr (kParts) {
      if (grid_->parts_mass().active())
        grid_->parts_mass().set_total(group.design, group.index_base);
    }
    // The motion depends on K_front only, so it is shared by the group's designs; unless the
    // rear pulley has inertia, whose reflected share I_rp / (G R_b)^2 (eq. 44) depends on R_b:
    // then per design.
    group.motion_needs_rear = group.design.rear_pulley_inertia_kg_m2 != 0.0;
    if (group.motion_needs_rear) group.first_match = group.last;
    if (group.first_match != group.last) {
      // finish_group sets the rear of every design it visits, so the group's own design can
      // stand for its first match until then.
      set_rear(rear_[group.first_match], group.design);
      queue.lane_of[queue.queued] = queue.lanes;
      queue.shared_designs[queue.lanes++] = &group.design;
    }
    ++queue.queued;
    if (queue.lanes == kBatchLanes || queue.queued == GroupQueue::kSize) {
      finish_queued(queue, state);
    }
  }
}

void PrunedPlan::finish_queued(GroupQueue& queue, WorkerState& state) const {
  if (!state.judges_nominal_metrics) {
    for (std::size_t j = 0; j < queue.queued; ++j) {
      evaluator_->has_belts() ? finish_group_by_judge<true>(queue.groups[j], state)
                              : finish_group_by_judge<false>(queue.groups[j], state);
    }
    queue.queued = 0;
    return;
  }
  compute_metrics_batch(std::span(queue.shared_designs).first(queue.lanes), study_->simulation,
                        study_->distance_m, std::span(queue.shared_metrics).first(queue.lanes));
  const bool targets = !state.targets.empty();
  if (!fits_belts_) {
    targets ? finish_queued_groups<false, false, true>(queue, state)
            : finish_queued_groups<false, false, false>(queue, state);
  } else if (evaluator_->has_weight()) {
    targets ? finish_queued_groups<true, true, true>(queue, state)
            : finish_queued_groups<true, true, false>(queue, state);
  } else {
    targets ? finish_queued_groups<true, false, true>(queue, state)
            : finish_queued_groups<true, false, false>(queue, state);
  }
  queue.queued = 0;
  queue.lanes = 0;
}

template <bool kBelts, bool kWeight, bool kTargets>
void PrunedPlan::finish_queued_groups(GroupQueue& queue, WorkerState& state) const {
  for (std::size_t j = 0; j < queue.queued; ++j) {
    GroupSetup& group = queue.groups[j];
    const bool has_shared = group.first_match != group.last;
    Metrics* shared = has_shared ? &queue.shared_metrics[queue.lane_of[j]] : nullptr;
    BeltFit front_belt;
    if constexpr (kBelts) {
      // The front pulleys are the group's (no link leads into them from the rear belt); a
      // lane's metrics are its group's alone.
      front_belt = evaluator_->front_belt(group.design);
      if (shared != nullptr) Evaluator::set_front_belt_metrics(front_belt, *shared);
    }
    finish_group<kBelts, kWeight, kTargets>(group, shared, front_belt, state);
  }
}

template <bool kBelts, bool kWeight, bool kTargets>
void PrunedPlan::finish_group(GroupSetup& group, const Metrics* shared, const BeltFit& front_belt,
                              WorkerState& state) const {
  Design& d = group.design;
  [[maybe_unused]] bool over_weight = false;
  if constexpr (kWeight) over_weight = !evaluator_->meets_weight(d);
  state.reject(Verdict::wheel_speed_match, rear_.size() - (group.last - group.first));
  // Unless a limit or the objective reads a rear-axle metric, the verdict and the objective's key
  // are shared too, and a design without an observer costs its K_rear, one comparison and, when
  // feasible, its secondary objective.
  const bool verdict_shared = !group.motion_needs_rear && !evaluator_->reads_rear_axle_metrics();
  Rejection shared_verdict;
  RankKey shared_key;
  if (shared != nullptr) {
    shared_verdict = evaluator_->judge(*shared);
    if (shared_verdict.verdict == Verdict::feasible) shared_key = evaluator_->rank_key(*shared);
  }
  const Metric secondary = evaluator_->secondary().metric;
  std::uint64_t rejected_as_shared = 0;    // designs the shared verdict rejects, counted at the end
  std::uint64_t feasible_outside_top = 0;  // feasible ones no secondary key could bring into it
  bool outside_top = false;
  // Feasible designs out of the top that tie a target (the baseline, a design given its nominal
  // rank) on the objective: each is counted by its own key (otherwise they are counted together
  // at the end, ahead of the targets of a larger objective key).
  [[maybe_unused]] bool ties_target = false;
  if constexpr (kTargets) {
    ties_target = shared_verdict.verdict == Verdict::feasible &&
                  state.targets.ties_objective(shared_key.objective);
  }
  for (std::size_t i = group.first; i < group.last; ++i) {
    const RearCombo& combo = rear_[i];
    set_rear(combo, d);
    const double k_rear_here = k_rear(d);
    [[maybe_unused]] BeltFit rear_belt;
    const Verdict failed =
        first_failed_before_metrics([&]<Verdict v>(std::integral_constant<Verdict, v>) {
          if constexpr (v == Verdict::ride_height) return true;  // every wheel pair listed meets it
          if constexpr (v == Verdict::wheel_speed_match) {
            return evaluator_->meets_wheel_speed_match(group.k_front, k_rear_here);
          }
          if constexpr (v == Verdict::belt) {
            if constexpr (kBelts) {
              if (front_belt.fits) rear_belt = evaluator_->rear_belt(d);
              return front_belt.fits && rear_belt.fits;
            }
            return true;
          }
          if constexpr (v == Verdict::weight) return !over_weight;
        });
    if (failed != Verdict::feasible) {
      state.reject(failed);
      continue;
    }
    const std::uint64_t index = group.index_base + combo.index_part;
    if (verdict_shared && !state.observer) {
      if (shared_verdict.verdict == Verdict::feasible) {
        // Once out of the top, always out: the worst kept entry only gets better.
        outside_top = outside_top || state.best.excludes_objective(shared_key.objective);
        if (outside_top) {
          ++feasible_outside_top;
          if constexpr (kTargets) {
            if (ties_target) {
              shared_key.secondary = evaluator_->secondary_key(
                  secondary_value(secondary, *shared, group.k_front, k_rear_here));
              state.count_if_ahead(shared_key, index);
            }
          }
          continue;
        }
        shared_key.secondary = evaluator_->secondary_key(
            secondary_value(secondary, *shared, group.k_front, k_rear_here));
        state.accept(shared_key, index);
      } else {
        ++rejected_as_shared;
      }
      continue;
    }
    Metrics m = group.motion_needs_rear ? compute_metrics(d, study_->simulation, study_->distance_m)
                                        : *shared;
    m[Metric::k_sys_rear_m_per_rad] = k_rear_here;
    m[Metric::wheel_speed_mismatch_percent] =
        wheel_speed_mismatch_percent(group.k_front, k_rear_here);
    if constexpr (kBelts) {
      Evaluator::set_front_belt_metrics(front_belt, m);
      Evaluator::set_rear_belt_metrics(rear_belt, m);
    }
    const Rejection r = verdict_shared ? shared_verdict : evaluator_->judge(m);
    if (r.verdict == Verdict::feasible) {
      state.accept(evaluator_->rank_key(m), index, d, m);
    } else {
      state.reject(r);
    }
  }
  if (rejected_as_shared > 0) state.reject(shared_verdict, rejected_as_shared);
  state.counts.feasible += feasible_outside_top;
  if (feasible_outside_top > 0) state.best_tie.add(shared_key.objective, feasible_outside_top);
  if constexpr (kTargets) {
    if (!ties_target && feasible_outside_top > 0) {
      state.targets.count_all(shared_key.objective, feasible_outside_top);
    }
  }
}

template <bool kBelts>
void PrunedPlan::finish_group_by_judge(GroupSetup& group, WorkerState& state) const {
  Design& d = group.design;
  state.reject(Verdict::wheel_speed_match, rear_.size() - (group.last - group.first));
  BeltFits belts;
  if constexpr (kBelts) belts.front = evaluator_->front_belt(d);
  for (std::size_t i = group.first; i < group.last; ++i) {
    const RearCombo& combo = rear_[i];
    set_rear(combo, d);
    const Verdict failed =
        first_failed_before_metrics([&]<Verdict v>(std::integral_constant<Verdict, v>) {
          if constexpr (v == Verdict::ride_height) return true;  // every wheel pair listed meets it
          if constexpr (v == Verdict::wheel_speed_match) {
            return evaluator_->meets_wheel_speed_match(group.k_front, k_rear(d));
          }
          if constexpr (v == Verdict::belt) {
            if constexpr (kBelts) {
              if (!belts.front.fits) return false;
              belts.rear = evaluator_->rear_belt(d);
              return belts.rear.fits;
            }
            return true;
          }
          if constexpr (v == Verdict::weight) return evaluator_->meets_weight(d);
        });
    if (failed != Verdict::feasible) {
      state.reject(failed);
      continue;
    }
    state.judge_design(d, belts, group.index_base + combo.index_part);
  }
}

}  // namespace drivesweep
