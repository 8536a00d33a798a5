#pragma once
// A progress line on stderr (done/total, designs per second, ETA) for long runs at a terminal.

#include <chrono>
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
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace drivesweep::cli
