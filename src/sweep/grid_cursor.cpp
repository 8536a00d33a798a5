#include "drivesweep/sweep/grid_cursor.hpp"

#include <cassert>

namespace drivesweep {

GridCursor::GridCursor(const Grid& grid, std::uint64_t index) noexcept
    : grid_(&grid), index_(index) {
  assert(grid.varying().size() <= kMaxAxes);
  grid.design_at(index, design_);
  for (std::size_t k = 0; k < grid.varying().size(); ++k) {
    const std::uint64_t n = grid.varying()[k]->values.size();
    digits_[k] = static_cast<std::size_t>(index / grid.stride(k) % n);
  }
}

void GridCursor::set(std::size_t axis) noexcept { grid_->set_digit(axis, digits_[axis], design_); }

void GridCursor::advance() noexcept {
  const auto& varying = grid_->varying();
  for (std::size_t k = varying.size(); k-- > 0;) {
    if (++digits_[k] < varying[k]->values.size()) {
      set(k);
      break;
    }
    digits_[k] = 0;  // carry into the next axis out
    set(k);
  }
  grid_->finish_design(design_, ++index_);
}

}  // namespace drivesweep
