#pragma once
// The observer a run's sweep streams every feasible design to (SweepOptions::make_observer) for
// the design-review output: the Pareto archive when the study lists Pareto metrics, and when it
// asks for plots the objective maps of the heat map and the feasible sample of the Pareto
// scatter. One per worker thread, merged after. In an uncertain study it sees each design's
// statistics across the scenarios (SweepOptions::make_observer), and keeps no heat-map data.

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "drivesweep/report/feasible_sample.hpp"
#include "drivesweep/report/objective_maps.hpp"
#include "drivesweep/report/pareto_archive.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

class ReviewObserver final : public FeasibleObserver {
 public:
  // Precondition: the study has an objective; it must outlive the observer. pareto_cap: the
  // Pareto archive's cap in groups.
  explicit ReviewObserver(const Study& study, std::size_t pareto_cap = kParetoArchiveCap);

  void observe(std::uint64_t grid_index, const Design& d, const Metrics& m) override;
  // Precondition: other is a ReviewObserver of the same study.
  void merge(FeasibleObserver& other) override;
  // An uncertain study's Pareto groups, in the front's order, and their nominal metrics.
  [[nodiscard]] std::vector<Design> designs_shown_at_nominal() const override;
  void show_at_nominal(std::vector<Metrics> metrics) override { nominal_ = std::move(metrics); }

  [[nodiscard]] const ParetoArchive* pareto() const noexcept {
    return pareto_ ? &*pareto_ : nullptr;
  }
  [[nodiscard]] const ObjectiveMaps* maps() const noexcept { return maps_ ? &*maps_ : nullptr; }
  [[nodiscard]] const FeasibleSample* sample() const noexcept {
    return sample_ ? &*sample_ : nullptr;
  }
  // What show_at_nominal gave it (empty in a plain study).
  [[nodiscard]] const std::vector<Metrics>& nominal_metrics() const noexcept { return nominal_; }

 private:
  Metric objective_;
  bool maximize_ = false;
  bool uncertain_ = false;
  std::optional<ParetoArchive> pareto_;
  std::optional<ObjectiveMaps> maps_;
  std::optional<FeasibleSample> sample_;
  std::vector<Metrics> nominal_;
};

// For SweepOptions::make_observer: empty when the study asks for neither a Pareto front nor
// plots, or is uncertain and asks for no Pareto front (then the sweep streams nothing).
[[nodiscard]] std::function<std::unique_ptr<FeasibleObserver>()> review_observer_factory(
    const Study& study);

// The merged observer of a run made with review_observer_factory, or nullptr.
[[nodiscard]] const ReviewObserver* review_observer(const SweepResult& result) noexcept;

}  // namespace drivesweep
