#pragma once
// Which parameters and metrics a study's result files list, and how a value is written.

#include <optional>
#include <string>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// Every parameter the study's model uses, except optional ones (inertias, p, q, a battery
// current limit, a heat capacity) the study leaves out.
[[nodiscard]] std::vector<const ParameterInfo*> result_parameters(const Study& study);
// Every metric the study's model computes, except the normal loads when p and q are not given,
// the temperature rise without a heat capacity, and the match model's unless the study computes
// them and gives their inputs (lists_match_model_metric).
[[nodiscard]] std::vector<Metric> result_metrics(const Study& study);
// The parameters whose value differs between candidates: the grid's varying axes and links.
[[nodiscard]] std::vector<const ParameterInfo*> varying_parameters(const Study& study);

// A metric value as written to files: nullopt where it cannot be computed (NaN) or was not
// reached (infinite time), so that no NaN or infinity reaches an output file.
[[nodiscard]] std::optional<double> finite_or_none(double x) noexcept;

}  // namespace drivesweep

namespace drivesweep {

// The metrics worth a column in the ranked tables: the objective first, then the usual
// trade-offs (time, top speed, pushing force, traction ratio, acceleration), in the physical
// model the pack's peak current, lowest voltage and charge per sprint, over a match the peak
// winding temperature and the charge, the stock belts a belts constraint chooses, and the
// limited metrics, each once.
[[nodiscard]] std::vector<Metric> key_metrics(const Study& study);

// A value for a table cell: 4-6 significant digits, "-" where unknown, "yes"/"no" for booleans.
[[nodiscard]] std::string table_cell(Metric m, double value);

}  // namespace drivesweep
