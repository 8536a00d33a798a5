#pragma once
// A progress line on stderr for runs at a terminal: redrawn in place, never wider than the
// terminal (report/progress_line.hpp gives its text).

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace drivesweep::cli {

class ProgressBar {
 public:
  // Shows nothing unless `enabled` (stderr is a terminal and --quiet is off).
  ProgressBar(std::uint64_t total, bool enabled);
  // Redraws, once the run has lasted long enough to need a bar (half a second).
  void update(std::uint64_t done);
  // Clears the line if anything was drawn.
  void finish();

 private:
  std::uint64_t total_;
  bool enabled_;
  std::size_t drawn_ = 0;  // the length of the line on screen
  std::chrono::steady_clock::time_point start_;
};

}  // namespace drivesweep::cli
