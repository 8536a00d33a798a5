#include "drivesweep/report/match_csv.hpp"

#include <cmath>
#include <string>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {
namespace {

// Empty where a value is not finite, as the other CSV files write it.
std::string field(double x) { return std::isfinite(x) ? format_value(x) : std::string(); }

}  // namespace

std::string_view to_string(MatchSegment::Kind kind) noexcept {
  switch (kind) {
    case MatchSegment::Kind::sprint:
      return "sprint";
    case MatchSegment::Kind::push:
      return "push";
    case MatchSegment::Kind::turn:
      return "turn";
    case MatchSegment::Kind::rest:
      return "rest";
  }
  return "";
}

void write_match_csv(std::ostream& out, std::span<const MatchSample> samples) {
  out << kMatchCsvHeader << "\n";
  for (const MatchSample& s : samples) {
    out << s.segment << "," << to_string(s.kind) << "," << field(s.t_s) << "," << field(s.winding_c)
        << "," << field(s.case_c) << "," << field(s.pack_current_a) << "," << field(s.charge_mah)
        << "\n";
  }
}

}  // namespace drivesweep
