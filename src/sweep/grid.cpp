#include "drivesweep/sweep/grid.hpp"

#include <cassert>

namespace drivesweep {
namespace {

// Follows a same_as chain to the parameter that has values of its own (the loader rejected
// cycles, so this ends).
const ParameterInfo* link_root(const Study& study, const ParameterAxis& axis) {
  const ParameterInfo* at = axis.same_as;
  while (const ParameterAxis* next = study.axis(at)) {
    if (next->same_as == nullptr) break;
    at = next->same_as;
  }
  return at;
}

}  // namespace

Grid::Grid(const Study& study) : base_(study.base) {
  for (const ParameterAxis& axis : study.axes) {
    assert(!axis.continuous);
    if (axis.same_as != nullptr) {
      links_.push_back({axis.parameter, link_root(study, axis)});
    } else if (axis.varies()) {
      varying_.push_back(&axis);
      size_ *= axis.values.size();
    }
  }
  strides_.assign(varying_.size(), 1);
  for (std::size_t k = varying_.size(); k-- > 1;) {
    strides_[k - 1] = strides_[k] * varying_[k]->values.size();
  }
  apply_links(base_);
}

void Grid::apply_links(Design& d) const noexcept {
  for (const Link& link : links_) d.*link.target->member = d.*link.root->member;
}

void Grid::design_at(std::uint64_t index, Design& out) const noexcept {
  out = base_;
  for (auto it = varying_.rbegin(); it != varying_.rend(); ++it) {
    const auto n = static_cast<std::uint64_t>((*it)->values.size());
    out.*(*it)->parameter->member = (*it)->values[static_cast<std::size_t>(index % n)];
    index /= n;
  }
  apply_links(out);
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
