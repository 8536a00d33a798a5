#pragma once
// Constraint-aware enumeration of a study's grid. The grid factors into three classes of axes
// (pruned_plan_axes.hpp):
//   wheels: front and rear wheel diameter (the ride-height constraint sees only these);
//   rear belt: rear pulley and rear motor pulley teeth (with the wheels and the front axle they
//     decide the wheel-speed match, eq. 23);
//   outer: everything else, split in two: the kinematic axes, which set the gearbox or a belt
//     (directly or through a same_as link), and the motion axes (current limit, mass, ...), which
//     change only the motion.
// Wheel pairs that fail the ride height are counted arithmetically, never enumerated. For each
// outer combination and level wheel pair (a "group"), the motion depends only on K_front (and on
// R_b through a rear pulley inertia, when there is one; then per design), so the
// metrics are computed once; the rear-belt combinations are sorted once by their tooth ratio and
// only those inside the K_rear window of the wheel-speed match are visited (binary search), each
// re-checked exactly, then checked against the belts (the front belt once per run). The window and
// its matches depend on the kinematic axes and the wheels only, so they are found once per "run",
// the groups that differ in their motion axes alone; a run with an empty window is counted without
// visiting its groups. The counts and the ranking equal the plain enumeration's.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "sweep/worker_state.hpp"

namespace drivesweep {

class PrunedPlan {
 public:
  // nullopt when a same_as link crosses the groups in a way the factorisation cannot follow
  // (an outer parameter linked to a wheel or rear-belt one, a wheel linked to a varying outer
  // one) or a group is too large to list; the plain enumeration serves those studies.
  [[nodiscard]] static std::optional<PrunedPlan> make(const Study& study, const Grid& grid,
                                                      const Evaluator& evaluator);

  [[nodiscard]] std::uint64_t group_count() const noexcept {
    return kinematic_count_ * pairs_.size() * motion_count_;
  }
  [[nodiscard]] std::uint64_t designs_per_group() const noexcept { return rear_.size(); }
  // Raw designs whose wheel pair fails the ride height: counted, not enumerated.
  [[nodiscard]] std::uint64_t ride_height_rejections() const noexcept { return ride_rejected_; }

  // The groups set up and waiting for their shared metrics' batch: a worker's buffer, made once
  // and reused by its evaluate_groups calls (it is large, and so costly to construct).
  struct GroupQueue;

  // Evaluates every design of groups [begin, end) into `state`, in group order. Group g is
  // motion combination g % M of run g / M (M motion combinations); run r is wheel pair r % P of
  // kinematic combination r / P (P level wheel pairs).
  void evaluate_groups(std::uint64_t begin, std::uint64_t end, GroupQueue& queue,
                       WorkerState& state) const;

 private:
  struct AxisSlot {
    const ParameterAxis* axis;
    std::uint64_t stride;
    std::size_t varying;                                 // its index in the grid's varying axes
    const std::vector<const ParameterAxis*>* followers;  // a part axis's, or null
  };
  struct WheelPair {
    double front_in, rear_in;
    double front_radius_m;         // for the K_rear window
    double inverse_rear_radius_m;  // likewise
    std::uint64_t index_part;
  };
  // One group's design (outer parameters and wheels set), its K_front, the visited window of
  // rear_, and the first design in it that meets the wheel-speed match (last if none, or if the
  // motion is computed per design). A run's setup is one too, with the motion axes at their base
  // values.
  struct GroupSetup {
    Design design;
    std::uint64_t index_base = 0;
    double k_front = 0;
    std::size_t first = 0, last = 0, first_match = 0;
    bool motion_needs_rear = false;
  };

  struct RearCombo {
    double ratio_part;  // the rear-belt axes' share of T_motor / T_pulley
    double pulley_teeth, motor_pulley_teeth;
    std::uint64_t index_part;
    friend bool operator<(const RearCombo& a, const RearCombo& b) noexcept {
      return a.ratio_part < b.ratio_part ||
             (a.ratio_part == b.ratio_part && a.index_part < b.index_part);
    }
  };

  // The kinematic axes of the runs of one kinematic combination (motion axes at their base
  // values), links applied, and the per-combination factors of their K_rear windows, which need
  // K_front and to_ratio only to a few ulps (kLookupWindowSlack widens them).
  struct OuterDesign {
    Design design;
    std::uint64_t index_part = 0;
    double inverse_front_reduction = 0;   // 1 / (G R_f)
    double ratio_per_inverse_radius = 0;  // to_ratio = this / r_b
  };

  PrunedPlan(const Study& study, const Grid& grid, const Evaluator& evaluator)
      : study_(&study), grid_(&grid), evaluator_(&evaluator) {}
  void build_wheel_pairs(const std::vector<AxisSlot>& wheels);
  void build_rear_combos(const std::vector<AxisSlot>& rear);
  void set_outer_design(std::uint64_t kinematic_index, OuterDesign& outer) const noexcept;
  void set_rear(const RearCombo& combo, Design& d) const noexcept;
  [[nodiscard]] double k_rear(const Design& d) const noexcept;
  [[nodiscard]] bool meets_match(const Design& d, double k_front) const noexcept;
  // Builds the run's design on the outer one, its exact K_front and its first match; its
  // window is set.
  void start_run(const OuterDesign& outer, const WheelPair& pair, GroupSetup& run) const noexcept;
  // Groups [motion, motion + groups) of the run of `outer` and `pair`: counted when the window is
  // empty, queued otherwise; under kParts (parts_) the motion axes' followers and, under a weight
  // budget, each group's mass set.
  template <bool kParts>
  void evaluate_run(const OuterDesign& outer, const WheelPair& pair, std::uint64_t motion,
                    std::uint64_t groups, GroupQueue& queue, WorkerState& state) const;
  // Computes the queued groups' shared metrics in one batch and finishes the groups in order.
  void finish_queued(GroupQueue& queue, WorkerState& state) const;
  // The queued groups finished, in a study with a belts constraint (kBelts) or without (under
  // kBelts each group's front belt is fitted once), with a weight budget (kWeight: then kBelts
  // too, its belts fitting when it has none) or without, and with designs whose standing is
  // counted (kTargets: a feasible baseline, designs given their nominal rank) or without.
  template <bool kBelts, bool kWeight, bool kTargets>
  void finish_queued_groups(GroupQueue& queue, WorkerState& state) const;
  // Counts and ranks the group's designs; `shared` is the metrics of its first match (null when
  // there is none or the motion is computed per design), with the front belt's metrics under
  // kBelts. Under kWeight, a group over the budget rejects under `weight` the designs that meet
  // the belts.
  template <bool kBelts, bool kWeight, bool kTargets>
  void finish_group(GroupSetup& group, const Metrics* shared, const BeltFit& front_belt,
                    WorkerState& state) const;
  // Hands the group's designs that meet the wheel-speed match, the belts (under kBelts) and the
  // weight budget to the worker's judge one by one (no metrics are shared): for a judge that
  // does not judge by the nominal metrics, such as one across an uncertain study's scenarios.
  template <bool kBelts>
  void finish_group_by_judge(GroupSetup& group, WorkerState& state) const;
  // Sets group.first and group.last, the visited range of rear_ (all of it without a
  // wheel-speed constraint), from K_front and to_ratio (ratio_part = K_rear * to_ratio), both
  // good to a few ulps.
  void set_rear_window(GroupSetup& group, double k_front, double to_ratio) const noexcept;

  const Study* study_;
  const Grid* grid_;
  const Evaluator* evaluator_;
  std::vector<AxisSlot> kinematic_, motion_;  // the outer axes, in grid order
  std::uint64_t kinematic_count_ = 1, motion_count_ = 1;
  std::vector<WheelPair> pairs_;     // those that meet the ride height
  std::vector<RearCombo> rear_;      // sorted by ratio_part
  std::vector<double> rear_ratios_;  // their ratio_part, packed for the binary search
  std::uint64_t ride_rejected_ = 0;
  bool parts_ = false;       // an outer axis leads a part axis, or the study has a weight budget
  bool fits_belts_ = false;  // the study has belts or a weight budget: the kBelts loop
  bool pulley_in_rear_ = false;  // rear_pulley_teeth comes from the rear-belt axes
  bool motor_in_rear_ = false;   // rear_motor_pulley_teeth likewise
};

// Groups are set up in order and queued. Those with a match (a fifth of them, say) put their
// shared metrics into one batch, computed when its lanes are full or the queue is; then the
// queued groups are finished in order. A batch per eight groups would run mostly empty lanes.
struct PrunedPlan::GroupQueue {
  static constexpr std::size_t kSize = 64;
  std::array<GroupSetup, kSize> groups;
  std::array<std::size_t, kSize> lane_of;  // the lane of a group's shared metrics
  // The first match of each group with one: its queued design, with that match's rear set.
  std::array<const Design*, kBatchLanes> shared_designs;
  std::array<Metrics, kBatchLanes> shared_metrics;
  std::size_t queued = 0;
  std::size_t lanes = 0;
};

}  // namespace drivesweep
