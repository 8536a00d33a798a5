#pragma once
// What a study's match does to its best designs and its baseline (docs/match-model.md): the
// "Over the match" section of report.md, and the runs it and the match plot are drawn from.

#include <cstddef>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/match.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// How many of the best designs the section lists.
inline constexpr std::size_t kMatchReportDesigns = 5;

// One design run through the study's match.
struct MatchRun {
  std::string label;     // "#1", "baseline"
  std::size_t rank = 0;  // a ranked design's rank (0: the baseline)
  bool chosen = false;
  bool baseline = false;
  const Design* design = nullptr;
  MatchOutcome outcome;
  std::vector<MatchSample> trace;  // filled when asked for
};

// The best `count` ranked designs and the baseline (when its metrics were computed), each run
// through study's match; with traces sampled `samples` times over the match (plus each
// segment's ends) when samples > 0. None without a match. Precondition: study.simulation.match
// is set or the result is empty.
[[nodiscard]] std::vector<MatchRun> run_study_match(const Study& study, const SweepResult& result,
                                                    std::size_t count, std::size_t samples = 0);

// "150 s of sprint 16 ft, push 3 s, turn 180 deg, rest 2 s, repeated".
[[nodiscard]] std::string describe_match(const Match& m);

// report.md's "## Over the match" ("" without a match or a design to show).
[[nodiscard]] std::string match_markdown(const Study& study, const SweepResult& result);

}  // namespace drivesweep
