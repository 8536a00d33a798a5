#pragma once
// The design-review sections of report.md: the unmeasured assumptions, the Pareto table, the
// sensitivity table and the plots, in the order report_markdown places them.

#include <string>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/plot_outcome.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// At most this many Pareto groups in report.md; pareto.csv and results.json hold them all.
inline constexpr std::size_t kMaxParetoRowsInReport = 50;

// True for the inputs a study of `model` rests on that were never measured: the spec model's
// three of Section 11.2 (drivetrain_efficiency, speed_factor, friction_coefficient); the physical
// model's drivetrain_efficiency, friction_coefficient, motor_resistance_ohm and
// battery_resistance_ohm.
[[nodiscard]] bool never_measured(const ParameterInfo& p, DriveModel model) noexcept;

// "## Assumptions never measured": their values here and whether the sensitivity covers them.
[[nodiscard]] std::string assumptions_markdown(const Study& study);

// "## Pareto front", "## Sensitivity to the assumptions" and "## Plots", each when asked for
// (the plots section says how to ask when they were not); "" for a study with no "report".
[[nodiscard]] std::string review_markdown(const Study& study, const SweepResult& result,
                                          const DesignReview& review, const PlotOutcome& plots);

}  // namespace drivesweep
