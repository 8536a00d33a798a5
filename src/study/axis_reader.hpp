#pragma once
// The grammar of a parameter's values in a study file (docs/study-format.md):
//   19                                        one value
//   [18, 20, 22]                              a list, each value once, in the study's order
//   {"from": 1.5, "to": 4.5, "step": 0.25}    from + i * step, ending on "to" despite round-off
//   {"from": 0.7, "to": 0.9, "count": 5}      evenly spaced, both ends exact
//   {"from": 1.5, "to": 4.5}                  a real interval, searched as continuous
//   {"from": 12, "to": 40}                    a whole-number interval: every whole number in it
//   {"same_as": "front_pulley_teeth"}         the values of another parameter
// Every value meets its parameter's rule; no axis lists more than 1e7 values, and the axes read
// so far never list more designs than a 64-bit grid index holds (kMaxIndexableDesigns).

#include <optional>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// Reads the axes of one grid: the bound on the number of designs covers every axis it reads.
class AxisReader {
 public:
  // The axis `v` gives `info`, or nullopt after reporting its problems.
  [[nodiscard]] std::optional<ParameterAxis> read(const ParameterInfo& info, const JsonField& v);

 private:
  std::optional<ParameterAxis> read_list(const JsonField& v, ParameterAxis axis);
  std::optional<ParameterAxis> read_range(const JsonField& v, ParameterAxis axis);
  std::optional<ParameterAxis> stepped_range(const JsonField& step, ParameterAxis axis);
  // from, from + step, ... up to `to`, the problems reported at `at`.
  std::optional<ParameterAxis> values_by_step(double step, const JsonField& at, ParameterAxis axis);
  std::optional<ParameterAxis> linspace(const JsonField& count, ParameterAxis axis);
  static std::optional<ParameterAxis> read_same_as(const JsonField& v, const JsonField& target,
                                                   ParameterAxis axis);
  bool fits_the_grid_index(double n, const JsonField& at);

  double listed_designs_ = 1.0;  // product of the sizes of the axes listed so far
  bool grid_index_overflow_reported_ = false;
};

}  // namespace drivesweep
