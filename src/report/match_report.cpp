#include "drivesweep/report/match_report.hpp"

#include <cmath>
#include <sstream>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/report/text_table.hpp"

namespace drivesweep {
namespace {

std::string segment_text(const MatchSegment& s) {
  switch (s.kind) {
    case MatchSegment::Kind::sprint:
      return "sprint " + format_significant(s.amount / units::kMetresPerFoot, 6) + " ft";
    case MatchSegment::Kind::push:
      return "push " + format_significant(s.amount, 6) + " s";
    case MatchSegment::Kind::turn:
      return "turn " + format_significant(s.amount * 180.0 / units::kPi, 6) + " deg";
    case MatchSegment::Kind::rest:
      return "rest " + format_significant(s.amount, 6) + " s";
  }
  return "";
}

MatchRun run_one(const Study& study, std::string label, const Design& d, std::size_t samples) {
  MatchRun run;
  run.label = std::move(label);
  run.design = &d;
  SimulationSettings s = study.simulation;
  // The trace's step only; the Euler method's step is its motion's, kept.
  if (samples > 0 && s.method == Method::exact) {
    s.time_step_s = study.simulation.match->duration_s / static_cast<double>(samples);
  }
  run.outcome = run_match(d, s, *study.simulation.match, samples > 0 ? &run.trace : nullptr);
  return run;
}

// "12.3 %": the share of the pack a match takes, "-" without the pack's capacity.
std::string share_cell(double fraction) {
  return std::isfinite(fraction) ? format_significant(100.0 * fraction, 3) + " %" : "-";
}

// "+4.2 %": how much slower the last sprint is than the first.
std::string slowdown_cell(const MatchOutcome& o) {
  if (!(o.first_sprint_time_s > 0.0) || !std::isfinite(o.last_sprint_time_s)) return "-";
  const double percent = 100.0 * (o.last_sprint_time_s / o.first_sprint_time_s - 1.0);
  return (percent >= 0 ? "+" : "") + format_significant(percent, 3) + " %";
}

std::string limit_time_cell(const Design& d, const MatchOutcome& o) {
  if (!d.has_winding_limit()) return "-";
  return std::isfinite(o.winding_limit_time_s) ? format_significant(o.winding_limit_time_s, 4)
                                               : "never";
}

std::vector<std::string> row_of(const MatchRun& r) {
  const MatchOutcome& o = r.outcome;
  if (!o.reachable) {
    return {r.label, "unreachable", "-", "-", "-", "-", "-", "-", "-", "-", "-"};
  }
  return {r.label,
          format_significant(o.peak_winding_c, 4),
          format_significant(o.end_winding_c, 4),
          format_significant(o.end_case_c, 4),
          limit_time_cell(*r.design, o),
          format_significant(o.charge_mah, 4),
          share_cell(o.battery_used_fraction),
          std::to_string(o.sprints),
          format_cell(o.first_sprint_time_s, 4),
          format_cell(o.last_sprint_time_s, 4),
          slowdown_cell(o)};
}

}  // namespace

std::vector<MatchRun> run_study_match(const Study& study, const SweepResult& result,
                                      std::size_t count, std::size_t samples) {
  std::vector<MatchRun> runs;
  if (!study.simulation.match) return runs;
  for (std::size_t i = 0; i < result.candidates.size() && i < count; ++i) {
    const Candidate& c = result.candidates[i];
    runs.push_back(run_one(study, "#" + std::to_string(c.rank), c.design, samples));
    runs.back().rank = c.rank;
    runs.back().chosen = c.rank == 1;
  }
  if (study.baseline && result.baseline &&
      !fails_before_metrics(result.baseline->evaluation.verdict)) {
    runs.push_back(run_one(study, "baseline", study.baseline->design, samples));
    runs.back().baseline = true;
  }
  return runs;
}

std::string describe_match(const Match& m) {
  std::string s = format_significant(m.duration_s, 6) + " s of ";
  for (std::size_t i = 0; i < m.cycle.size(); ++i) {
    s += (i == 0 ? "" : ", ") + segment_text(m.cycle[i]);
  }
  return s + ", repeated";
}

std::string match_markdown(const Study& study, const SweepResult& result) {
  const std::vector<MatchRun> runs = run_study_match(study, result, kMatchReportDesigns);
  if (runs.empty()) return "";
  const Design& base = study.base;
  std::ostringstream out;
  out << "\n## Over the match\n\n"
      << "Each design below runs the match: " << describe_match(*study.simulation.match)
      << ", every segment from rest, both motors of a side alike, from "
      << format_value(base.ambient_temperature_c)
      << " C. Temperatures are one motor's winding and case; the winding resistance follows its "
         "temperature, frozen over each segment at its start.";
  if (base.has_winding_limit()) {
    out << " The windings' limit is " << format_value(base.motor_max_winding_temperature_c)
        << " C.";
  }
  out << "\n\n";
  TextTable t{
      {"design", "peak winding C", "end winding C", "end case C", "winding limit at s",
       "charge mAh", "pack used", "sprints", "first sprint s", "last sprint s", "last vs first"},
      {}};
  for (const MatchRun& r : runs) t.rows.push_back(row_of(r));
  out << t.to_markdown();
  bool unreachable = false;
  for (const MatchRun& r : runs) unreachable = unreachable || !r.outcome.reachable;
  if (unreachable) {
    out << "\nAn unreachable match has a sprint or turn not finished within the "
        << format_value(study.simulation.total_time_s)
        << " s simulated (total_time_s), or a robot that cannot pivot.\n";
  }
  return out.str();
}

}  // namespace drivesweep
