#include "drivesweep/sweep/parts_mass.hpp"

#include <algorithm>

namespace drivesweep {

PartsMass::PartsMass(const Study& study, std::vector<PartChoice> choices)
    : budget_(study.constraints.weight) {
  if (budget_) terms_ = std::move(choices);
}

void PartsMass::set_total(Design& d, std::uint64_t index) const noexcept {
  double total = budget_->base_lb;
  for (const PartChoice& t : terms_) {
    const std::size_t i = t.at(index);
    total += part_weight_lb(t.axis->part_mass_g[i], t.axis->part_per_robot[i],
                            t.axis->part_per_motor, d);
  }
  d.total_weight_lb = total;
}

std::vector<std::size_t> PartsMass::varying_axes_with_mass() const {
  std::vector<std::size_t> out;
  for (const PartChoice& t : terms_) {
    const bool has_mass = std::ranges::any_of(t.axis->part_mass_g, [](double g) { return g > 0; });
    if (t.varying && has_mass) out.push_back(*t.varying);
  }
  return out;
}

}  // namespace drivesweep
