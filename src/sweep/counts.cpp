#include "drivesweep/sweep/counts.hpp"

namespace drivesweep {

void Counts::add(const Counts& other) noexcept {
  feasible += other.feasible;
  for (std::size_t v = 0; v < kVerdictCount; ++v) by_verdict[v] += other.by_verdict[v];
  for (std::size_t i = 0; i < by_limit.size() && i < other.by_limit.size(); ++i) {
    by_limit[i] += other.by_limit[i];
  }
}

std::uint64_t Counts::evaluated() const noexcept {
  std::uint64_t n = feasible;
  for (std::size_t v = 1; v < kVerdictCount; ++v) n += by_verdict[v];
  return n;
}

Rejection Counts::last_rejecting() const noexcept {
  for (auto it = kConstraintOrder.rbegin(); it != kConstraintOrder.rend(); ++it) {
    if (rejected(*it) == 0) continue;
    if (*it != Verdict::limits) return {*it, 0};
    for (std::size_t i = by_limit.size(); i-- > 0;) {
      if (by_limit[i] > 0) return {Verdict::limits, i};
    }
    return {Verdict::limits, 0};
  }
  return {};
}

std::string no_feasible_reason(const Study& study, const Counts& c) {
  const Rejection last = c.last_rejecting();
  if (last.verdict == Verdict::feasible) return "no design was evaluated";
  return rejection_name(study, last) + " removed the last designs standing: it rejected the " +
         std::to_string(c.rejected(last)) + " that met every constraint applied before it";
}

Counts counts_for(const Study& study) {
  Counts c;
  c.by_limit.assign(study.constraints.limits.size(), 0);
  return c;
}

}  // namespace drivesweep
