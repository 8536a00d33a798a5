#pragma once
// results.csv (docs/design-review.md): the ranked designs, one row each.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/report/part_columns.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// The table of results.csv for any list of designs (pareto.csv writes the Pareto front's):
// rank, the part of each part kind (a column named after the kind), every parameter, every
// metric, then any extra columns; unknown values empty, booleans true/false.
class ResultsCsvWriter {
 public:
  // Writes the header line; keep the study alive.
  explicit ResultsCsvWriter(const Study& study, const std::vector<std::string>& extra = {});
  // The design at grid index `grid_index`; `extra`: its values of the extra columns, already
  // written as text.
  void add_row(std::size_t rank, std::uint64_t grid_index, const Design& d, const Metrics& m,
               const std::vector<std::string>& extra = {});
  [[nodiscard]] std::string text() const { return out_.str(); }

 private:
  PartColumns parts_;
  std::vector<std::size_t> kinds_;
  std::vector<const ParameterInfo*> parameters_;
  std::vector<Metric> metrics_;
  std::ostringstream out_;
};

// The run's ranked candidates, best first.
[[nodiscard]] std::string results_csv(const Study& study, const SweepResult& result);

}  // namespace drivesweep
