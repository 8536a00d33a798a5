#include "drivesweep/report/progress_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace drivesweep {
namespace {

std::string two_digits(std::uint64_t n) { return (n < 10 ? "0" : "") + std::to_string(n); }

std::string percent(std::uint64_t done, std::uint64_t total) {
  const double p =
      total == 0 ? 100.0 : 100.0 * static_cast<double>(done) / static_cast<double>(total);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f %%", std::min(p, 100.0));
  return buf;
}

std::string bar(std::uint64_t done, std::uint64_t total, std::size_t width) {
  const double fraction =
      total == 0 ? 1.0 : std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
  const auto filled = static_cast<std::size_t>(fraction * static_cast<double>(width));
  return "[" + std::string(filled, '=') + std::string(width - filled, ' ') + "]";
}

}  // namespace

std::string group_digits(std::uint64_t n) {
  std::string digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string human_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds >= 1e9) return "more than 30 years";
  const auto s = static_cast<std::uint64_t>(std::llround(seconds));
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + two_digits(s % 60) + " s";
  if (s < 86400) return std::to_string(s / 3600) + " h " + two_digits(s / 60 % 60) + " min";
  return std::to_string(s / 86400) + " d " + two_digits(s / 3600 % 24) + " h";
}

std::string progress_line(std::uint64_t done, std::uint64_t total, double elapsed_s,
                          std::size_t width) {
  return progress_line(ProgressCount{done, total, "designs", {}}, elapsed_s, width);
}

std::string progress_line(const ProgressCount& count, double elapsed_s, std::size_t width) {
  const std::uint64_t done = count.done, total = count.total;
  const bool known = total > 0;  // else the count and the rate only
  const std::string counts = known ? percent(done, total) + "  " + group_digits(done) + " of " +
                                         group_digits(total) + " " + std::string(count.unit)
                                   : group_digits(done) + " " + std::string(count.unit);
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  std::vector<std::string> extras;  // dropped from the end when the line does not fit
  if (!count.note.empty()) extras.push_back("  " + count.note);
  if (rate > 0) {
    extras.push_back("  " + group_digits(static_cast<std::uint64_t>(rate)) + "/s");
    if (known && done < total) {
      extras.push_back("  ETA " + human_duration(static_cast<double>(total - done) / rate));
    }
  }
  auto assemble = [&](std::size_t bar_width, std::size_t n_extras) {
    std::string line = known && bar_width > 0 ? bar(done, total, bar_width) + " " : std::string();
    line += counts;
    for (std::size_t i = 0; i < n_extras; ++i) line += extras[i];
    return line;
  };
  for (std::size_t bar_width : {std::size_t{20}, std::size_t{10}, std::size_t{0}}) {
    for (std::size_t n = extras.size() + 1; n-- > 0;) {
      std::string line = assemble(bar_width, n);
      if (line.size() <= width) return line;
    }
  }
  std::string line = assemble(0, 0);
  line.resize(std::min(line.size(), width));
  return line;
}

}  // namespace drivesweep
