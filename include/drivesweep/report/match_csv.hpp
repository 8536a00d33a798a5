#pragma once
// `simulate --match-csv`: a match's time series as plain CSV, one header row and one row per
// sample (docs/match-model.md): the segment's number and kind, the match time, one motor's
// winding and case temperatures, the pack current and the charge drawn so far.

#include <ostream>
#include <span>
#include <string_view>

#include "drivesweep/model/match.hpp"

namespace drivesweep {

inline constexpr std::string_view kMatchCsvHeader =
    "segment,kind,time_s,winding_temperature_c,case_temperature_c,pack_current_a,charge_mah";

// "sprint", "push", "turn" or "rest".
[[nodiscard]] std::string_view to_string(MatchSegment::Kind kind) noexcept;

void write_match_csv(std::ostream& out, std::span<const MatchSample> samples);

}  // namespace drivesweep
