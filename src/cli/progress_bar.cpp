#include "cli/progress_bar.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "drivesweep/report/progress_line.hpp"

namespace drivesweep::cli {
namespace {

// stderr's width in columns; 80 when the terminal does not say.
std::size_t terminal_width() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

}  // namespace

ProgressBar::ProgressBar(std::uint64_t total, bool enabled, std::string_view unit)
    : total_(total), enabled_(enabled), unit_(unit), start_(std::chrono::steady_clock::now()) {}

bool ProgressBar::due() const {
  if (!enabled_) return false;
  const auto now = std::chrono::steady_clock::now();
  using std::chrono::milliseconds;
  return now - start_ >= milliseconds(500) && now - last_drawn_ >= milliseconds(100);
}

void ProgressBar::update(std::uint64_t done, const std::string& note) {
  if (!due()) return;
  last_drawn_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_drawn_ - start_).count();
  // One column short of the width: a line that fills it would wrap on some terminals.
  const std::size_t width = terminal_width();
  const std::string line =
      progress_line(ProgressCount{done, total_, unit_, note}, elapsed, width > 1 ? width - 1 : 1);
  // Spaces over what a longer previous line left, then back to the line's end.
  const std::size_t pad = drawn_ > line.size() ? drawn_ - line.size() : 0;
  std::fprintf(stderr, "\r%s%s", line.c_str(), std::string(pad, ' ').c_str());
  if (pad > 0) std::fprintf(stderr, "\r%s", line.c_str());
  std::fflush(stderr);
  drawn_ = line.size();
}

void ProgressBar::finish() {
  if (drawn_ == 0) return;
  std::fprintf(stderr, "\r%s\r", std::string(drawn_, ' ').c_str());
  std::fflush(stderr);
  drawn_ = 0;
}

}  // namespace drivesweep::cli
