#include "drivesweep/sweep/parts_mass.hpp"

#include <algorithm>

namespace drivesweep {

PartsMass::PartsMass(const Study& study, const std::vector<const ParameterAxis*>& varying,
                     const std::vector<std::uint64_t>& strides)
    : budget_(study.constraints.weight) {
  if (!budget_) return;
  for (const ParameterAxis& a : study.axes) {
    if (!a.is_part_axis()) continue;
    Term t{&a, std::nullopt, 1};
    const auto at = std::ranges::find(varying, &a);
    if (at != varying.end()) {
      t.varying = static_cast<std::size_t>(at - varying.begin());
      t.stride = strides[*t.varying];
    }
    terms_.push_back(t);
  }
}

void PartsMass::set_total(Design& d, std::uint64_t index) const noexcept {
  double total = budget_->base_lb;
  for (const Term& t : terms_) {
    const std::size_t n = t.axis->part_mass_g.size();
    const auto part = t.varying ? static_cast<std::size_t>(index / t.stride % n) : 0;
    total +=
        t.axis->part_mass_g[part] * kPoundsPerGram * parts_per_robot(t.axis->part_per_motor, d);
  }
  d.total_weight_lb = total;
}

std::vector<std::size_t> PartsMass::varying_axes_with_mass() const {
  std::vector<std::size_t> out;
  for (const Term& t : terms_) {
    const bool has_mass = std::ranges::any_of(t.axis->part_mass_g, [](double g) { return g > 0; });
    if (t.varying && has_mass) out.push_back(*t.varying);
  }
  return out;
}

}  // namespace drivesweep
