#pragma once
// The values a parameter takes over a study's designs, for the rules that the smallest or the
// largest of them decides: read after every parameter, before the designs are built.

#include <optional>
#include <vector>

#include "drivesweep/study/study.hpp"
#include "study/study_givens.hpp"

namespace drivesweep {

class DesignValues {
 public:
  // Refers to both: keep them alive.
  DesignValues(const Study& study, const StudyGivens& givens) : study_(study), givens_(givens) {}

  // The values a parameter's designs take: its own (a continuous interval's ends), or those of
  // the end of its same_as chain (the Table 5 value when the study leaves that out). None after
  // a cycle, a value that failed to read, or a p or q not given: each is reported elsewhere.
  [[nodiscard]] std::optional<std::vector<double>> of(const ParameterAxis& axis) const;

  // The smallest or the largest value the parameter `name` takes over the study's designs: of
  // its values (a link takes its chain's), or the base design's when the study does not give
  // it; none after a problem reported elsewhere.
  [[nodiscard]] std::optional<double> smallest(const char* name) const {
    return extreme(name, false);
  }
  [[nodiscard]] std::optional<double> largest(const char* name) const {
    return extreme(name, true);
  }

 private:
  [[nodiscard]] std::optional<double> extreme(const char* name, bool largest) const;

  const Study& study_;
  const StudyGivens& givens_;
};

}  // namespace drivesweep
