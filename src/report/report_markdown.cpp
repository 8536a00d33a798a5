#include "drivesweep/report/report_markdown.hpp"

#include <cmath>
#include <sstream>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/report/baseline_report.hpp"
#include "drivesweep/report/match_report.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/review_markdown.hpp"
#include "drivesweep/report/robust_report.hpp"
#include "drivesweep/report/shopping_list.hpp"
#include "drivesweep/report/tie_report.hpp"
#include "drivesweep/study/study_description.hpp"
#include "drivesweep/sweep/grid.hpp"

namespace drivesweep {
namespace {

// Under a weight budget total_weight_lb is no fixed value but each design's own: the base plus
// its chosen parts.
void write_parameters(std::ostringstream& out, const Study& study) {
  const auto varying = varying_parameters(study);
  const ParameterInfo* weight = find_parameter("total_weight_lb");
  auto is_varying = [&](const ParameterInfo* p) {
    for (const ParameterInfo* v : varying) {
      if (v == p) return true;
    }
    return false;
  };
  TextTable fixed{{"parameter", "value", "note"}, {}};
  TextTable swept{{"parameter", "values", "count"}, {}};
  for (const ParameterInfo* p : result_parameters(study)) {
    const ParameterAxis* axis = study.axis(p);
    if (is_varying(p)) {
      const bool linked = axis->same_as != nullptr;
      swept.rows.push_back({std::string(p->name), axis->written,
                            linked             ? std::string("linked")
                            : axis->continuous ? std::string("continuous")
                                               : std::to_string(axis->values.size())});
      continue;
    }
    if (p == weight && study.constraints.weight) continue;
    std::string note = axis != nullptr ? "set by the study"
                       : p->only_in_model == DriveModel::physical
                           ? "default (docs/physical-model.md)"
                           : "spec default (Table 5)";
    if (never_measured(*p, study.simulation.model)) {
      note += study.simulation.model == DriveModel::spec
                  ? "; an assumption, never measured (spec 11.2)"
                  : "; an estimate until measured";
    }
    fixed.rows.push_back({std::string(p->name), format_value(study.base.*p->member), note});
  }
  out << "## Parameters\n\n";
  if (!swept.rows.empty()) out << "Swept:\n\n" << swept.to_markdown() << "\n";
  out << "Fixed:\n\n" << fixed.to_markdown() << "\n";
  if (study.constraints.weight) {
    out << "`total_weight_lb` is each design's own under the weight budget: the "
        << format_value(study.constraints.weight->base_lb)
        << " lb base plus its chosen parts (the ranked table's `weight lb`).\n\n";
  }
}

void write_counts(std::ostringstream& out, const Study& study, const SweepResult& result) {
  const Counts& c = result.counts;
  out << "## Counts\n\n";
  if (result.interrupted) {
    out << "**The run was interrupted**: only " << c.evaluated() << " of " << c.total
        << " designs were evaluated; the counts and the ranking cover those.\n\n";
  }
  TextTable t{{"designs", "count"}, {}};
  t.rows.push_back({"raw grid", std::to_string(c.total)});
  t.rows.push_back({"rejected: ride height", std::to_string(c.rejected(Verdict::ride_height))});
  t.rows.push_back(
      {"rejected: wheel-speed match", std::to_string(c.rejected(Verdict::wheel_speed_match))});
  if (study.constraints.belts) {
    t.rows.push_back({"rejected: belts", std::to_string(c.rejected(Verdict::belt))});
  }
  if (study.constraints.weight) {
    t.rows.push_back({"rejected: weight", std::to_string(c.rejected(Verdict::weight))});
  }
  t.rows.push_back({"rejected: metric limits", std::to_string(c.rejected(Verdict::limits))});
  for (std::size_t i = 0; i < c.by_limit.size(); ++i) {
    t.rows.push_back(
        {"- of those, first failing `" + rejection_name(study, {Verdict::limits, i}) + "`",
         std::to_string(c.by_limit[i])});
  }
  t.rows.push_back({study.simulation.match
                        ? "rejected: distance or match not reached in the simulated time"
                        : "rejected: distance not reached in the simulated time",
                    std::to_string(c.rejected(Verdict::unreachable))});
  t.rows.push_back({"**feasible**", "**" + std::to_string(c.feasible) + "**"});
  out << "Each design is counted once, under the first constraint it fails.\n\n"
      << t.to_markdown() << "\n";
}

// Nothing feasible: which constraint removed the last designs standing (every design it
// rejected met each constraint applied before it), and how many.
void write_nothing_feasible(std::ostringstream& out, const Study& study, const Counts& c) {
  out << "No design meets every constraint: " << no_feasible_reason(study, c) << ".\n";
}

// Says which ranked values could not be computed and why: they are "-" in the table, null in
// results.json and empty in results.csv, never NaN or infinity. A time to the distance is
// "not reached" when the rest of the design's motion is finite.
void write_missing_values(std::ostringstream& out, const Study& study, const SweepResult& result) {
  const std::string of = " of " + std::to_string(result.candidates.size()) + " designs): ";
  const std::string extreme =
      "cannot be computed for the design's inputs (an overflow or 0/0 at the extremes of their "
      "ranges)";
  std::vector<std::string> lines;
  for (Metric m : result_metrics(study)) {
    if (info(m).is_boolean) continue;
    std::size_t too_slow = 0, standing = 0, uncomputable = 0;
    for (const Candidate& c : result.candidates) {
      if (std::isfinite(c.metrics[m])) continue;
      const double end_speed = c.metrics[Metric::speed_at_end_mph];
      const bool motion_finite = std::isfinite(c.metrics[Metric::top_speed_mph]) &&
                                 std::isfinite(c.metrics[Metric::max_accel_g]) &&
                                 std::isfinite(end_speed);
      if (m != Metric::time_to_distance_s || !study.distance_m || !motion_finite) {
        ++uncomputable;
      } else if (end_speed > 0.0) {
        ++too_slow;
      } else {
        ++standing;
      }
    }
    const std::string name = "- `" + std::string(to_string(m)) + "` (";
    if (too_slow + standing > 0) {
      const std::string distance =
          format_significant(*study.distance_m / units::kMetresPerFoot, 6) + " ft (" +
          format_significant(*study.distance_m, 6) + " m)";
      if (too_slow > 0) {
        lines.push_back(name + std::to_string(too_slow) + of + "the design does not cover " +
                        distance + " within the " + format_value(study.simulation.total_time_s) +
                        " s simulated; a longer `total_time_s` would give its time");
      }
      if (standing > 0) {
        lines.push_back(name + std::to_string(standing) + of +
                        "the design does not move (no drive force, e.g. a current limit of 0 A), "
                        "so it never covers " +
                        distance);
      }
    }
    if (uncomputable > 0) lines.push_back(name + std::to_string(uncomputable) + of + extreme);
  }
  if (lines.empty()) return;
  out << "\n**Values that cannot be computed** are `-` above, `null` in results.json and empty "
         "in results.csv:\n\n";
  for (const std::string& l : lines) out << l << "\n";
}

// How many of the best designs get a shopping list.
constexpr std::size_t kShoppingListDesigns = 3;

}  // namespace

std::string report_markdown(const Study& study, const SweepResult& result,
                            const DesignReview& review, const PlotOutcome& plots) {
  std::ostringstream out;
  out << "# " << study.name << "\n\n";
  if (!study.description.empty()) out << study.description << "\n\n";
  out << "## Question\n\n"
      << "- Objective: " << describe_objective(study) << "\n"
      << "- Motion: " << describe_simulation(study)
      << (study.simulation.model == DriveModel::spec
              ? "; per side, one motor, the spec's linear motor line capped at the traction limit"
              : "; per side, motors_per_side motors on ESCs with phase and battery current "
                "limits, winding and pack resistance, capped at the traction limit")
      << "\n"
      << "- Raw grid: " << result.counts.total << " designs\n\n";
  out << "## Constraints\n\n";
  const auto constraints = describe_constraints(study);
  if (constraints.empty()) out << "None.\n";
  for (const std::string& c : constraints) out << "- " << c << "\n";
  out << "\n";
  write_parameters(out, study);
  out << assumptions_markdown(study);
  write_counts(out, study, result);
  out << "## Ranked designs\n\n";
  if (result.candidates.empty()) {
    write_nothing_feasible(out, study, result.counts);
  } else {
    out << "The best " << result.candidates.size() << "; a tie on the objective goes to "
        << tie_break_rule(study) << ". Every "
        << "parameter and metric of each is in results.csv and results.json.\n\n"
        << ranked_table(study, result, result.candidates.size()).to_markdown();
    if (const std::string tie = tie_sentence(study, result); !tie.empty()) {
      out << "\n**Ties**: " << tie << ".\n";
    }
    write_missing_values(out, study, result);
    out << robust_markdown(study, result, plots);
    out << shopping_list_markdown(study, result, kShoppingListDesigns);
  }
  if (result.baseline) out << "\n" << baseline_markdown(study, result);
  out << match_markdown(study, result);                  // "Over the match": a study with a match
  out << review_markdown(study, result, review, plots);  // Pareto, sensitivity, plots: if asked
  return out.str();
}

}  // namespace drivesweep
