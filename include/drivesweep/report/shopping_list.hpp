#pragma once
// The shopping list of report.md for a study with parts: for each of the top designs, every
// chosen part by name with its count per robot, mass, source and notes, the belts by pitch and
// length, and the mass total.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

struct ShoppingItem {
  std::string kind, name;             // "motor", "Repeat 3536 1400kv"; a belt: "front belt"
  double count = 0;                   // per robot
  std::optional<double> mass_each_g;  // none for a belt or a part without mass_g
  std::string source, notes;
};

struct ShoppingList {
  std::size_t rank = 0;
  std::vector<ShoppingItem> items;  // the parts in the results' column order, then the belts
  double parts_mass_g = 0;          // the items' count times mass each, summed
  double total_weight_lb = 0;       // the design's: under a weight budget, base plus the parts
};

// The list of candidate c of a study that chooses parts (a part kind per part axis).
[[nodiscard]] ShoppingList shopping_list(const Study& study, const Candidate& c);
// The "Shopping list" section for the best `designs` candidates; "" when the study has no parts.
[[nodiscard]] std::string shopping_list_markdown(const Study& study, const SweepResult& result,
                                                 std::size_t designs);

}  // namespace drivesweep
