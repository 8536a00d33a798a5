#pragma once
// The part columns of a study's results (docs/parts-and-belts.md): one per part kind it chooses
// from, headed by the kind's name ("motor"), naming the part each design takes.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/part_choice.hpp"

namespace drivesweep {

class PartColumns {
 public:
  // Keep the study alive.
  explicit PartColumns(const Study& study);

  // Every part kind (in parameter_table order of the parameter it leads with), or only those
  // whose part varies.
  [[nodiscard]] std::vector<std::size_t> kinds(bool varying_only) const;
  [[nodiscard]] const ParameterAxis& axis(std::size_t kind) const noexcept {
    return *choices_[kind].axis;
  }
  // The part of `kind` (an index into its axis's part_names) that the design at grid index
  // `index` takes.
  [[nodiscard]] std::size_t part_at(std::size_t kind, std::uint64_t index) const noexcept {
    return choices_[kind].at(index);
  }
  // The first part of `kind` whose values are d's (a design given by its parameters), if any.
  [[nodiscard]] std::optional<std::size_t> part_of(std::size_t kind, const Design& d) const;

  // The chosen parts' names in the columns of `kinds`: by grid index, or by d's values ("-"
  // where no part has them).
  [[nodiscard]] std::vector<std::string> names_at(const std::vector<std::size_t>& kinds,
                                                  std::uint64_t index) const;
  [[nodiscard]] std::vector<std::string> names_of(const std::vector<std::size_t>& kinds,
                                                  const Design& d) const;

 private:
  std::vector<PartChoice> choices_;
  std::vector<std::vector<const ParameterAxis*>> followers_;  // per kind
};

}  // namespace drivesweep
