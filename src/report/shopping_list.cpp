#include "drivesweep/report/shopping_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/part_columns.hpp"
#include "drivesweep/report/text_table.hpp"

namespace drivesweep {
namespace {

// An axle's belt, when the study fits one: its pitch and the stock length the design takes.
std::optional<ShoppingItem> belt_item(const std::optional<BeltDrive>& belt, std::string axle,
                                      double teeth) {
  if (!belt || !std::isfinite(teeth)) return std::nullopt;
  ShoppingItem item;
  item.kind = axle + " belt";
  item.name = format_significant(belt->pitch_mm, 6) + " mm pitch, " + format_significant(teeth, 6) +
              " teeth (" + format_significant(teeth * belt->pitch_mm, 6) + " mm)";
  item.count = 2;  // one a side
  item.source = "/constraints/belts/" + axle;
  return item;
}

std::string mass_cell(std::optional<double> g) { return g ? format_significant(*g, 6) : "-"; }

// Whether a part of the catalog says how many the robot carries.
bool says_per_robot(const PartCatalog& catalog) {
  return std::ranges::any_of(catalog.kinds, [](const PartKind& k) {
    return std::ranges::any_of(k.parts, [](const Part& p) { return p.per_robot.has_value(); });
  });
}

}  // namespace

ShoppingList shopping_list(const Study& study, const Candidate& c) {
  ShoppingList list;
  list.rank = c.rank;
  const PartColumns parts(study);
  for (const std::size_t k : parts.kinds(false)) {
    const ParameterAxis& axis = parts.axis(k);
    const std::size_t chosen = parts.part_at(k, c.grid_index);
    const std::string& name = axis.part_names[chosen];
    const PartKind* kind = study.parts.find(axis.part_kind);
    const Part* part = kind != nullptr ? kind->find(name) : nullptr;
    ShoppingItem item{axis.part_kind,
                      name,
                      parts_per_robot(axis.part_per_robot[chosen], axis.part_per_motor, c.design),
                      std::nullopt,
                      "",
                      ""};
    if (part != nullptr) {
      item.mass_each_g = part->mass_g;
      item.source = part->source;
      item.notes = part->notes;
    }
    if (item.mass_each_g) list.parts_mass_g += item.count * *item.mass_each_g;
    list.items.push_back(std::move(item));
  }
  if (study.constraints.belts) {
    const Belts& belts = *study.constraints.belts;
    for (auto item : {belt_item(belts.front, "front", c.metrics[Metric::front_belt_teeth]),
                      belt_item(belts.rear, "rear", c.metrics[Metric::rear_belt_teeth])}) {
      if (item) list.items.push_back(std::move(*item));
    }
  }
  list.total_weight_lb = c.design.total_weight_lb;
  return list;
}

std::string shopping_list_markdown(const Study& study, const SweepResult& result,
                                   std::size_t designs) {
  if (study.parts.kinds.empty() || result.candidates.empty()) return "";
  std::ostringstream out;
  const std::size_t n = std::min(designs, result.candidates.size());
  out << "\n## Shopping list\n\n"
      << "What to buy for "
      << (n == 1 ? "the best design" : "each of the best " + std::to_string(n))
      << ": every part it chooses and its count per robot ("
      << (says_per_robot(study.parts) ? "its entry's per_robot, else " : "")
      << "a part of a side twice, a motor twice per motor of a side), and the belts (one a "
      << "side). Sources and notes are from "
      << (study.parts.source.empty() ? "the study's parts" : study.parts.source) << ".\n";
  for (std::size_t i = 0; i < n; ++i) {
    const ShoppingList list = shopping_list(study, result.candidates[i]);
    TextTable t;
    t.all_left = true;
    t.headers = {"kind", "part", "count", "mass each g", "mass g", "source", "notes"};
    for (const ShoppingItem& item : list.items) {
      const std::optional<double> mass =
          item.mass_each_g ? std::optional(item.count * *item.mass_each_g) : std::nullopt;
      t.rows.push_back({item.kind, item.name, format_significant(item.count, 6),
                        mass_cell(item.mass_each_g), mass_cell(mass), item.source, item.notes});
    }
    out << "\n### Rank " << list.rank << "\n\n" << t.to_markdown() << "\n";
    out << "Parts: " << format_significant(list.parts_mass_g, 6) << " g";
    if (study.constraints.weight) {
      const WeightBudget& w = *study.constraints.weight;
      out << "; the robot: " << format_significant(list.total_weight_lb, 6) << " lb (the base "
          << format_significant(w.base_lb, 6) << " lb plus the parts), within the "
          << format_significant(w.max_lb, 6) << " lb budget";
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace drivesweep
