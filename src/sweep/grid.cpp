#include "drivesweep/sweep/grid.hpp"

#include <algorithm>
#include <cassert>

#include "drivesweep/model/parameters.hpp"

namespace drivesweep {
Grid::Grid(const Study& study) : base_(study.base) {
  for (const ParameterAxis& axis : study.axes) {
    assert(!axis.continuous);
    if (axis.same_as != nullptr) {
      links_.push_back({axis.parameter, study.link_root(axis)});
    } else if (axis.varies()) {
      varying_.push_back(&axis);
      size_ *= axis.values.size();
    }
  }
  strides_.assign(varying_.size(), 1);
  for (std::size_t k = varying_.size(); k-- > 1;) {
    strides_[k - 1] = strides_[k] * varying_[k]->values.size();
  }
  followers_.resize(varying_.size());
  for (const ParameterAxis& axis : study.axes) {
    if (axis.zipped_with == nullptr || !axis.takes_several_values()) continue;
    for (std::size_t k = 0; k < varying_.size(); ++k) {
      if (varying_[k]->parameter == axis.zipped_with) followers_[k].push_back(&axis);
    }
  }
  part_choices_ = drivesweep::part_choices(study, varying_, strides_);
  parts_mass_ = PartsMass(study, part_choices_);
  finish_design(base_, 0);
}

void Grid::apply_links(Design& d) const noexcept {
  for (const Link& link : links_) d.*link.target->member = d.*link.root->member;
}

void Grid::design_at(std::uint64_t index, Design& out) const noexcept {
  out = base_;
  std::uint64_t rest = index;
  for (std::size_t k = varying_.size(); k-- > 0;) {
    const auto n = static_cast<std::uint64_t>(varying_[k]->values.size());
    set_digit(k, static_cast<std::size_t>(rest % n), out);
    rest /= n;
  }
  finish_design(out, index);
}

std::optional<std::uint64_t> Grid::index_of(const Design& d) const noexcept {
  std::uint64_t index = 0;
  for (std::size_t k = 0; k < varying_.size(); ++k) {
    const std::vector<double>& values = varying_[k]->values;
    // The first value equal to d's, its followers' too (two parts may share a value).
    std::size_t digit = 0;
    auto matches = [&](const ParameterAxis& a) {
      return a.values[digit] == d.*a.parameter->member;
    };
    while (digit < values.size() &&
           !(matches(*varying_[k]) &&
             std::ranges::all_of(followers_[k], [&](const auto* f) { return matches(*f); }))) {
      ++digit;
    }
    if (digit == values.size()) return std::nullopt;
    index += static_cast<std::uint64_t>(digit) * strides_[k];
  }
  const Design grid_design = design_at(index);
  for (const ParameterInfo& p : parameter_table()) {
    if (!(grid_design.*p.member == d.*p.member)) return std::nullopt;
  }
  return index;
}

Design Grid::design_at(std::uint64_t index) const noexcept {
  Design d;
  design_at(index, d);
  return d;
}

double raw_grid_size(const Study& study) noexcept {
  double size = 1.0;
  for (const ParameterAxis& axis : study.axes) {
    if (axis.varies()) size *= static_cast<double>(axis.values.size());
  }
  return size;
}

}  // namespace drivesweep
