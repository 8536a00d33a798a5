#pragma once
// The raw grid of a study: the Cartesian product of the parameters that vary, addressed by a
// grid index without ever being materialised. The last varying parameter (in parameter_table
// order) changes fastest, as the innermost of nested loops would.

#include <cstdint>
#include <optional>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/part_choice.hpp"
#include "drivesweep/sweep/parts_mass.hpp"

namespace drivesweep {

class Grid {
 public:
  // Precondition: the study has no continuous axis (a grid needs discrete values).
  explicit Grid(const Study& study);
  explicit Grid(Study&&) = delete;  // the grid refers to the study's axes: keep it alive

  [[nodiscard]] std::uint64_t size() const noexcept { return size_; }
  [[nodiscard]] const std::vector<const ParameterAxis*>& varying() const noexcept {
    return varying_;
  }
  // Grid-index weight of varying()[k]: the product of the sizes of the axes after it.
  [[nodiscard]] std::uint64_t stride(std::size_t k) const noexcept { return strides_[k]; }
  // Sets digit `digit` of varying()[k] in d: its parameter, and those of a part axis's followers.
  void set_digit(std::size_t k, std::size_t digit, Design& d) const noexcept {
    const ParameterAxis& a = *varying_[k];
    d.*a.parameter->member = a.values[digit];
    for (const ParameterAxis* f : followers_[k]) d.*f->parameter->member = f->values[digit];
  }
  // The followers of varying()[k] (none unless it leads a part axis).
  [[nodiscard]] const std::vector<const ParameterAxis*>& followers(std::size_t k) const noexcept {
    return followers_[k];
  }
  // Which part each of the study's part axes takes at a grid index.
  [[nodiscard]] const std::vector<PartChoice>& part_choices() const noexcept {
    return part_choices_;
  }
  // The robot's mass under the study's weight budget (inactive without one).
  [[nodiscard]] const PartsMass& parts_mass() const noexcept { return parts_mass_; }

  // A same_as link: `target` takes the value of `root`, the end of its same_as chain.
  struct Link {
    const ParameterInfo* target;
    const ParameterInfo* root;
  };
  [[nodiscard]] const std::vector<Link>& links() const noexcept { return links_; }
  [[nodiscard]] const Design& base() const noexcept { return base_; }
  // The design at grid index `index` < size(): base values, the varying ones set from their
  // digits, then every same_as link copied from its (resolved) source.
  void design_at(std::uint64_t index, Design& out) const noexcept;
  [[nodiscard]] Design design_at(std::uint64_t index) const noexcept;
  // The grid index of the design equal to d in every parameter (values compared exactly);
  // nullopt when d is not a design of the grid.
  [[nodiscard]] std::optional<std::uint64_t> index_of(const Design& d) const noexcept;
  // Copies same_as sources into their targets; design_at does this already.
  void apply_links(Design& d) const noexcept;
  // apply_links, then the weight budget's total_weight_lb for the design at `index`.
  void finish_design(Design& d, std::uint64_t index) const noexcept {
    apply_links(d);
    if (parts_mass_.active()) parts_mass_.set_total(d, index);
  }

 private:
  Design base_;
  std::vector<const ParameterAxis*> varying_;
  std::vector<std::uint64_t> strides_;
  std::vector<std::vector<const ParameterAxis*>> followers_;  // per varying axis
  std::vector<Link> links_;
  std::vector<PartChoice> part_choices_;
  PartsMass parts_mass_;
  std::uint64_t size_ = 1;
};

// The raw grid size as a double, for a size check before any work (it may exceed 2^64).
[[nodiscard]] double raw_grid_size(const Study& study) noexcept;

}  // namespace drivesweep
