#include "drivesweep/sweep/part_choice.hpp"

#include <algorithm>

namespace drivesweep {

std::vector<PartChoice> part_choices(const Study& study,
                                     const std::vector<const ParameterAxis*>& varying,
                                     const std::vector<std::uint64_t>& strides) {
  std::vector<PartChoice> out;
  for (const ParameterAxis& a : study.axes) {
    if (!a.is_part_axis()) continue;
    PartChoice c{&a, std::nullopt, 1};
    const auto at = std::ranges::find(varying, &a);
    if (at != varying.end()) {
      c.varying = static_cast<std::size_t>(at - varying.begin());
      c.stride = strides[*c.varying];
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace drivesweep
