#pragma once
// A progress line on stderr for runs at a terminal: redrawn in place, never wider than the
// terminal (report/progress_line.hpp gives its text).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace drivesweep::cli {

class ProgressBar {
 public:
  // Shows nothing unless `enabled` (stderr is a terminal and --quiet is off). `unit` is what
  // is counted: "designs", "evaluations", "(design, scenario) pairs".
  ProgressBar(std::uint64_t total, bool enabled, std::string_view unit = "designs");
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar() { finish(); }  // no line is left behind when the run ends by an exception
  // Redraws, once the run has lasted long enough to need a bar (half a second), at most ten
  // times a second; `note` follows the counts (progress_line.hpp).
  void update(std::uint64_t done, const std::string& note = {});
  // A new total (an estimate that improves as the run goes; 0: not known yet, the line shows
  // the count and the rate only).
  void set_total(std::uint64_t total) noexcept { total_ = total; }
  // Whether update() would draw now: a caller can skip building its note otherwise.
  [[nodiscard]] bool due() const;
  // Clears the line if anything was drawn.
  void finish();

 private:
  std::uint64_t total_;
  bool enabled_;
  std::string_view unit_;
  std::size_t drawn_ = 0;  // the length of the line on screen
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_drawn_;
};

}  // namespace drivesweep::cli
