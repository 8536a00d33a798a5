#include "study/weight_section.hpp"

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

std::optional<WeightBudget> read_weight_section(const JsonField& v) {
  if (!v.check_keys({"base_lb", "max_lb"})) return std::nullopt;
  const auto base = v.member("base_lb");
  const auto max = v.member("max_lb");
  if (!base || !max) {
    v.problem(std::string("needs \"") + (base ? "max_lb" : "base_lb") +
              "\": the robot's mass without its chosen parts (base_lb) and the weight class "
              "(max_lb), in pounds");
    return std::nullopt;
  }
  const auto base_lb = base->positive();
  const auto max_lb = max->positive();
  if (!base_lb || !max_lb) return std::nullopt;
  if (*max_lb < *base_lb) {
    max->value_problem("must be >= base_lb = " + format_value(*base_lb) +
                       ": a budget below the base leaves no design");
    return std::nullopt;
  }
  return WeightBudget{*base_lb, *max_lb};
}

}  // namespace drivesweep
