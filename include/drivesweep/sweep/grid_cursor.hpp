#pragma once
// Walks a Grid in index order, one design after the next, as an odometer turns: only the digits
// that change are set, with no division (Grid::design_at decodes every digit of an index).

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivesweep/model/design.hpp"
#include "drivesweep/sweep/grid.hpp"

namespace drivesweep {

class GridCursor {
 public:
  // At grid index `index` < grid.size(); keep the grid alive.
  GridCursor(const Grid& grid, std::uint64_t index) noexcept;

  // Equal to grid.design_at(the current index).
  [[nodiscard]] const Design& design() const noexcept { return design_; }
  // Moves to the next index; precondition: not at the last one.
  void advance() noexcept;

  // More varying parameters than the design has: enough for any study.
  static constexpr std::size_t kMaxAxes = 32;

 private:
  void set(std::size_t axis) noexcept;

  const Grid* grid_;
  Design design_;
  std::uint64_t index_;
  std::array<std::size_t, kMaxAxes> digits_{};
};

}  // namespace drivesweep
