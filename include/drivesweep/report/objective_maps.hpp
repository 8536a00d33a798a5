#pragma once
// The data of the heat map: streamed over the feasible designs, the best objective at
// each value of each swept parameter and at each pair of values of two swept parameters, ties
// broken by grid index as in the ranking, so the maps do not depend on the split among threads.
//
// Which two axes the heat map shows (heat_map()): the pair of swept parameters along which the
// best objective changes most. For each swept parameter its spread is the range (max - min) of
// the best objective found at each of its values; the parameter moves the objective when its
// spread is above 1e-9 of the objective's magnitude (a parameter whose every value reaches the
// same best, as the motor count when the best designs all sit at the traction bound, does not).
// A pair is untied when its parameters are not tied to each other by a constraint: at least half
// of the cells between the rows and columns that hold a feasible design are filled (front and
// rear wheel under the ride-height rule fill only a diagonal). Among the pairs of two parameters
// that move the objective: the untied pair with the largest sum of spreads, else the best-filled
// one. Only when no two parameters move it, the same over every pair. Ties in parameter_table
// order.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// At most this many pair cells per map set (~24 bytes each, per worker thread); pairs that do
// not fit, and axes with more values than this, are not candidates for the heat map.
inline constexpr std::size_t kMaxObjectiveMapCells = std::size_t{1} << 16;

// The best design seen for one cell: the smallest rank key, then the smallest grid index.
struct BestCell {
  double key = std::numeric_limits<double>::infinity();
  std::uint64_t index = std::numeric_limits<std::uint64_t>::max();
  double objective = std::numeric_limits<double>::quiet_NaN();
  [[nodiscard]] bool filled() const noexcept {
    return index != std::numeric_limits<std::uint64_t>::max();
  }
  void offer(const BestCell& c) noexcept;
};

struct HeatMap {
  const ParameterInfo* x = nullptr;  // columns
  const ParameterInfo* y = nullptr;  // rows
  std::vector<double> x_values;      // ascending
  std::vector<double> y_values;      // ascending
  std::vector<double> best;          // best[iy * x_values.size() + ix]; NaN: none feasible
  double x_spread = 0;               // range of the best objective over x's values
  double y_spread = 0;
  double fill = 0;  // filled cells / (rows with a design x columns with a design)
  std::string why;  // how the pair was chosen, one sentence for report.md
};

class ObjectiveMaps {
 public:
  // The study's swept parameters (those with values of their own; not same_as targets).
  explicit ObjectiveMaps(const Study& study);

  // `objective` is the design's objective value, `key` its objective's rank key
  // (Evaluator::objective_key).
  void observe(std::uint64_t grid_index, const Design& d, double objective, double key);
  // Precondition: other was made from the same study.
  void merge(const ObjectiveMaps& other);

  // The chosen pair (see above); nullopt with fewer than two swept parameters or nothing seen.
  [[nodiscard]] std::optional<HeatMap> heat_map() const;

 private:
  struct Axis {
    const ParameterInfo* parameter;
    std::vector<double> sorted;  // the axis's values, ascending
    std::vector<BestCell> best;  // per sorted value
  };
  struct Pair {
    std::size_t a, b;             // indices into axes_, a < b
    std::vector<BestCell> cells;  // [ib * axes_[a].sorted.size() + ia]
  };
  [[nodiscard]] double spread(const Axis& axis) const;
  [[nodiscard]] bool matters(const Axis& axis) const;  // moves the best objective
  // Of `pairs`, the untied one with the largest sum of spreads; nullptr if none is untied.
  [[nodiscard]] const Pair* widest_spread(const std::vector<const Pair*>& pairs) const;
  // Of `pairs`, the one with the largest share of its cells filled; nullptr if none has any.
  [[nodiscard]] const Pair* fullest(const std::vector<const Pair*>& pairs) const;
  [[nodiscard]] double fill(const Pair& pair) const;
  [[nodiscard]] HeatMap make_map(const Pair& pair, const std::string& why) const;

  std::vector<Axis> axes_;
  std::vector<Pair> pairs_;
};

}  // namespace drivesweep
