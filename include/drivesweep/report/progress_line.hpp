#pragma once
// The text of the progress display: one line that fits the terminal, with a percentage,
// digit-grouped counts and durations a person reads ("2 min 05 s").

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace drivesweep {

// 1234567 -> "1,234,567".
[[nodiscard]] std::string group_digits(std::uint64_t n);
// Whole seconds, rounded: "45 s", "2 min 05 s", "1 h 02 min", "3 d 04 h".
[[nodiscard]] std::string human_duration(double seconds);
// What one progress line counts and what it adds after the counts.
struct ProgressCount {
  std::uint64_t done = 0, total = 0;  // total 0: not known yet ("1,234 designs  500/s")
  std::string_view unit = "designs";  // "evaluations" for an NLopt search
  std::string note;                   // after the counts: "best time_to_distance_s 1.0143647"
};
// "[=====     ] 42.0 %  1,234,567 of 2,939,040 designs  1,023,456/s  ETA 2 min 05 s", cut to
// at most `width` characters: the ETA goes first, then the rate, then the note, then the bar
// shrinks and goes.
[[nodiscard]] std::string progress_line(const ProgressCount& count, double elapsed_s,
                                        std::size_t width);
[[nodiscard]] std::string progress_line(std::uint64_t done, std::uint64_t total, double elapsed_s,
                                        std::size_t width);

}  // namespace drivesweep
