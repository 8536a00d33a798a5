#pragma once
// Which part of a part axis (docs/parts-and-belts.md) the grid design at an index takes: the axis's
// digit of the grid index, or its only part when it does not vary.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "drivesweep/study/study.hpp"

namespace drivesweep {

struct PartChoice {
  const ParameterAxis* axis = nullptr;  // the part axis's leader (part_kind set)
  std::optional<std::size_t> varying;   // its index among the grid's varying axes, if it varies
  std::uint64_t stride = 1;

  // The index, into axis->part_names, of the part the design at grid index `index` takes.
  [[nodiscard]] std::size_t at(std::uint64_t index) const noexcept {
    const std::uint64_t n = axis->part_names.size();
    return varying ? static_cast<std::size_t>(index / stride % n) : 0;
  }
};

// One per part axis of the study, in its order; `varying` and `strides` are the grid's.
[[nodiscard]] std::vector<PartChoice> part_choices(const Study& study,
                                                   const std::vector<const ParameterAxis*>& varying,
                                                   const std::vector<std::uint64_t>& strides);

}  // namespace drivesweep
