#include "drivesweep/report/part_columns.hpp"

#include <algorithm>

#include "drivesweep/sweep/grid.hpp"

namespace drivesweep {

PartColumns::PartColumns(const Study& study) {
  // Only a grid study varies a part axis (the NLopt search refuses one), so only then is a grid
  // needed for the digits.
  const bool varies = std::ranges::any_of(
      study.axes, [](const ParameterAxis& a) { return a.is_part_axis() && a.varies(); });
  choices_ = varies ? Grid(study).part_choices() : part_choices(study, {}, {});
  for (const PartChoice& c : choices_) {
    std::vector<const ParameterAxis*> followers;
    for (const ParameterAxis& a : study.axes) {
      if (a.zipped_with == c.axis->parameter) followers.push_back(&a);
    }
    followers_.push_back(std::move(followers));
  }
}

std::vector<std::size_t> PartColumns::kinds(bool varying_only) const {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < choices_.size(); ++k) {
    if (!varying_only || choices_[k].varying) out.push_back(k);
  }
  return out;
}

std::optional<std::size_t> PartColumns::part_of(std::size_t kind, const Design& d) const {
  const ParameterAxis& leader = *choices_[kind].axis;
  for (std::size_t i = 0; i < leader.values.size(); ++i) {
    auto matches = [&](const ParameterAxis* a) { return a->values[i] == d.*a->parameter->member; };
    if (matches(&leader) && std::ranges::all_of(followers_[kind], matches)) return i;
  }
  return std::nullopt;
}

std::vector<std::string> PartColumns::names_at(const std::vector<std::size_t>& kinds,
                                               std::uint64_t index) const {
  std::vector<std::string> out;
  for (const std::size_t k : kinds) out.push_back(axis(k).part_names[part_at(k, index)]);
  return out;
}

std::vector<std::string> PartColumns::names_of(const std::vector<std::size_t>& kinds,
                                               const Design& d) const {
  std::vector<std::string> out;
  for (const std::size_t k : kinds) {
    const std::optional<std::size_t> part = part_of(k, d);
    out.push_back(part ? axis(k).part_names[*part] : "-");
  }
  return out;
}

}  // namespace drivesweep
