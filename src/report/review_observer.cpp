#include "drivesweep/report/review_observer.hpp"

namespace drivesweep {

ReviewObserver::ReviewObserver(const Study& study, std::size_t pareto_cap)
    : objective_(study.objective ? study.objective->metric : Metric::time_to_distance_s),
      maximize_(study.objective && study.objective->maximize),
      uncertain_(study.uncertainty.has_value()) {
  if (!study.report.pareto.empty()) pareto_.emplace(study.report.pareto, pareto_cap);
  // An uncertain study's plots draw no heat map (it would show the nominal values alone);
  // report.html draws what the plots draw.
  const bool charts = study.report.plots || study.report.html;
  if (charts && !study.uncertainty) maps_.emplace(study);
  if (charts && pareto_) sample_.emplace();
}

void ReviewObserver::observe(std::uint64_t grid_index, const Design& d, const Metrics& m) {
  if (pareto_) pareto_->observe(grid_index, d, m);
  if (maps_) maps_->observe(grid_index, d, m[objective_], objective_key(m[objective_], maximize_));
  if (sample_) sample_->observe(grid_index, m);
}

void ReviewObserver::merge(FeasibleObserver& other) {
  auto& o = dynamic_cast<ReviewObserver&>(other);
  if (pareto_ && o.pareto_) pareto_->merge(*o.pareto_);
  if (maps_ && o.maps_) maps_->merge(*o.maps_);
  if (sample_ && o.sample_) sample_->merge(*o.sample_);
}

std::vector<Design> ReviewObserver::designs_shown_at_nominal() const {
  std::vector<Design> designs;
  if (!uncertain_ || !pareto_) return designs;
  for (const ParetoGroup& g : pareto_->sorted()) designs.push_back(g.design);
  return designs;
}

std::function<std::unique_ptr<FeasibleObserver>()> review_observer_factory(const Study& study) {
  const bool charts = study.report.plots || study.report.html;
  if (study.report.pareto.empty() && (!charts || study.uncertainty)) return {};
  return [&study]() -> std::unique_ptr<FeasibleObserver> {
    return std::make_unique<ReviewObserver>(study);
  };
}

const ReviewObserver* review_observer(const SweepResult& result) noexcept {
  return dynamic_cast<const ReviewObserver*>(result.observer.get());
}

}  // namespace drivesweep
