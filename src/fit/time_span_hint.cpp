#include "drivesweep/fit/time_span_hint.hpp"

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

std::optional<std::string> time_span_hint(const FitLog& log) {
  if (log.time_s.empty()) return std::nullopt;
  const double span = log.time_s.back() - log.time_s.front();
  const bool in_ms = log.time_column == "time_ms";
  const std::string spans = log.path + ": its " +
                            (log.time_column.empty() ? "time" : log.time_column) + " spans " +
                            format_significant(span, 4) + " s, ";
  if (span > kLongestSprintLogS) {
    const bool ms_would_fit =
        span * 1e-3 >= kShortestSprintLogS && span * 1e-3 <= kLongestSprintLogS;
    return spans + "long for a sprint (" + format_value(kShortestSprintLogS) + " to " +
           format_value(kLongestSprintLogS) + " s): " +
           (!in_ms && ms_would_fit ? "if its times are milliseconds, name the column time_ms"
                                   : "check the time column's unit");
  }
  if (span < kShortestSprintLogS) {
    const bool s_would_fit = span * 1e3 >= kShortestSprintLogS && span * 1e3 <= kLongestSprintLogS;
    return spans + "short for a sprint (" + format_value(kShortestSprintLogS) + " to " +
           format_value(kLongestSprintLogS) + " s): " +
           (in_ms && s_would_fit ? "if its times are seconds, name the column time_s"
                                 : "check the time column's unit");
  }
  return std::nullopt;
}

}  // namespace drivesweep
