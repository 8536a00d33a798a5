#pragma once
// A run's stop request: an optional flag that Ctrl-C or SIGTERM sets (cli/interrupt.hpp) and
// the sweep, the search and the plotting poll.

#include <atomic>

namespace drivesweep {

// Whether `stop` (may be null: no stop can be requested) is set.
[[nodiscard]] inline bool stop_requested(const std::atomic<bool>* stop) noexcept {
  return stop != nullptr && stop->load(std::memory_order_relaxed);
}

}  // namespace drivesweep
