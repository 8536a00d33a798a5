#pragma once
// The design space an NLopt search moves in: every parameter the study varies, either as a
// discrete set of buildable values (lists, stepped ranges, linspaces, and tooth-count intervals,
// whose buildable values are the whole numbers in them) or as a continuous interval (a bare
// {"from","to"} of a real-valued parameter); the same_as links; and a grid index over the
// discrete axes in the grid's own order (last axis fastest), so that ties rank as in a grid run.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

struct SpaceAxis {
  const ParameterInfo* parameter = nullptr;
  bool continuous = false;
  std::vector<double> values;  // discrete: the buildable values, in the study's order
  double lo = 0, hi = 0;       // continuous: the interval; discrete: the least and largest value
  std::uint64_t stride = 0;    // discrete: the grid-index weight of one step along this axis
  std::string written;         // as the study wrote it, for messages
};

class SearchSpace {
 public:
  explicit SearchSpace(const Study& study);

  // Table 5 defaults, the study's scalars and every link applied.
  [[nodiscard]] const Design& base() const noexcept { return base_; }
  [[nodiscard]] const std::vector<SpaceAxis>& axes() const noexcept { return axes_; }
  // The axis whose values `p` takes: its own, or that of the end of its same_as chain; null
  // when that parameter does not vary.
  [[nodiscard]] std::optional<std::size_t> axis_of(const ParameterInfo* p) const noexcept;
  // The end of p's same_as chain (p itself when it is not linked).
  [[nodiscard]] const ParameterInfo* root(const ParameterInfo* p) const noexcept;
  void apply_links(Design& d) const noexcept;

  [[nodiscard]] bool has_continuous() const noexcept;
  [[nodiscard]] bool has_discrete() const noexcept;
  // The number of discrete combinations (the raw grid when nothing is continuous).
  [[nodiscard]] double discrete_size() const noexcept;
  // The same, exactly; precondition: discrete_size() < 2^64 (check_ready_to_run).
  [[nodiscard]] std::uint64_t discrete_count() const noexcept;

 private:
  struct Link {
    const ParameterInfo* target;
    const ParameterInfo* root;
  };
  Design base_;
  std::vector<SpaceAxis> axes_;
  std::vector<Link> links_;
};

}  // namespace drivesweep
