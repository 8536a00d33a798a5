#pragma once
// The robot's mass under a weight budget, per grid design: the base plus, for each part axis,
// its chosen part's mass times how many of it the robot carries (parts_per_robot).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

class PartsMass {
 public:
  PartsMass() = default;
  // `varying` and `strides` are the grid's; keep the study alive.
  PartsMass(const Study& study, const std::vector<const ParameterAxis*>& varying,
            const std::vector<std::uint64_t>& strides);

  // Whether the study has a weight budget: then set_total sets total_weight_lb.
  [[nodiscard]] bool active() const noexcept { return budget_.has_value(); }
  // Sets d.total_weight_lb for the design at grid index `index` (d's other parameters set).
  void set_total(Design& d, std::uint64_t index) const noexcept;
  // The grid's varying axes (their indices) whose parts have a mass: what decides the total.
  [[nodiscard]] std::vector<std::size_t> varying_axes_with_mass() const;

 private:
  struct Term {
    const ParameterAxis* axis;
    std::optional<std::size_t> varying;  // the grid's varying axis, or none for a single part
    std::uint64_t stride = 1;
  };
  std::optional<WeightBudget> budget_;
  std::vector<Term> terms_;
};

}  // namespace drivesweep
