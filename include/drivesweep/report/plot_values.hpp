#pragma once
// What the data of every plot shares: its numbers, its rank labels and the study's baseline,
// drawn beside the ranked designs.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// Plot data needs no more than 6 significant digits; null where unknown or unreached.
[[nodiscard]] nlohmann::ordered_json plot_number(double x);

// Ranks as a label: "#1-#3", "#1, #4", "#2" (`ranks` ascending).
[[nodiscard]] std::string rank_list(const std::vector<std::size_t>& ranks);

// The baseline's design and metrics, when the study names one and its metrics were computed
// (a baseline that fails a geometric constraint has none).
struct BaselineView {
  const Design* design = nullptr;
  const Metrics* metrics = nullptr;
};
[[nodiscard]] std::optional<BaselineView> baseline_view(const Study& study,
                                                        const SweepResult& result);

// The baseline's label: "baseline (rank 12)", "baseline", "baseline (infeasible: VERDICT)".
[[nodiscard]] std::string baseline_name(const SweepResult& result);

}  // namespace drivesweep
