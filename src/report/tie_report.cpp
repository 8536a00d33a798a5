#include "drivesweep/report/tie_report.hpp"

#include <algorithm>
#include <cstdint>

#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/sweep/secondary_objective.hpp"

namespace drivesweep {
namespace {

std::string secondary_name(const Study& study) {
  const SecondaryObjective s = secondary_objective(study);
  return std::string(s.maximize ? "the larger " : "the smaller ") +
         std::string(to_string(s.metric));
}

// How many tie with rank 1, and whether they were counted over every design.
std::string tied_count(const SweepResult& result) {
  const RankKey& best = result.candidates.front().key;
  if (result.tied_with_best) return std::to_string(*result.tied_with_best) + " designs tie";
  const auto ranked =
      std::count_if(result.candidates.begin(), result.candidates.end(),
                    [&](const Candidate& c) { return c.key.objective == best.objective; });
  return std::to_string(ranked) + " of the ranked designs tie";
}

}  // namespace

std::string tie_break_rule(const Study& study) {
  const bool named = study.objective && study.objective->then;
  return secondary_name(study) + (named ? " (the study's \"then\")" : "") + ", then grid order";
}

std::string tie_sentence(const Study& study, const SweepResult& result) {
  if (result.candidates.empty() || !study.objective) return "";
  const Candidate& first = result.candidates.front();
  const bool tied_in_table =
      result.candidates.size() > 1 && result.candidates[1].key.objective == first.key.objective;
  const std::uint64_t tied = result.tied_with_best.value_or(tied_in_table ? 2 : 1);
  if (tied < 2 && !tied_in_table) return "";
  const Metric objective = study.objective->metric;
  const std::string_view unit = info(objective).unit;
  std::string s = tied_count(result) + " with #1 on " + std::string(to_string(objective)) + " (" +
                  table_cell(objective, ranked_value(study, first)) +
                  (unit.empty() ? "" : " " + std::string(unit)) +
                  (first.robust ? ", its " + to_string(*study.objective->statistic) : "") + "); ";
  const std::string secondary = secondary_name(study);
  const bool named = study.objective->then.has_value();
  if (!tied_in_table) {
    s += "the tie goes to " + tie_break_rule(study);
  } else if (result.candidates[1].key.secondary == first.key.secondary) {
    s += "#1 and #2 tie on " + std::string(to_string(secondary_objective(study).metric)) +
         (named ? " (the study's \"then\")"
                : " (the default tie-break: the study names no \"then\")") +
         " too, so grid order put #1 first";
  } else {
    s += secondary +
         (named ? " (the study's \"then\")"
                : " (the default tie-break: the study names no \"then\")") +
         " put #1 first";
  }
  return s;
}

}  // namespace drivesweep
