#pragma once
// The robot's mass under a weight budget, per grid design: the base plus, for each part axis,
// its chosen part's mass times how many of it the robot carries (parts_per_robot).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/part_choice.hpp"

namespace drivesweep {

class PartsMass {
 public:
  PartsMass() = default;
  // `choices` are the grid's part choices; keep the study alive.
  PartsMass(const Study& study, std::vector<PartChoice> choices);

  // Whether the study has a weight budget: then set_total sets total_weight_lb.
  [[nodiscard]] bool active() const noexcept { return budget_.has_value(); }
  // Sets d.total_weight_lb for the design at grid index `index` (d's other parameters set).
  void set_total(Design& d, std::uint64_t index) const noexcept;
  // The grid's varying axes (their indices) whose parts have a mass: what decides the total.
  [[nodiscard]] std::vector<std::size_t> varying_axes_with_mass() const;

 private:
  std::optional<WeightBudget> budget_;
  std::vector<PartChoice> terms_;
};

}  // namespace drivesweep
