#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a run: set a flag the engine polls, so the run stops
// within a second and still writes what it found, marked as interrupted.

#include <atomic>

namespace drivesweep::cli {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& install_interrupt_flag();

}  // namespace drivesweep::cli
