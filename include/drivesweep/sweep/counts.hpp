#pragma once
// What a run's constraints rejected, counted per constraint in kConstraintOrder.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/verdict.hpp"

namespace drivesweep {

// Each design counted once, under the first constraint it fails (kConstraintOrder); a design
// rejected by the limits also under the first limit it fails.
struct Counts {
  std::uint64_t total = 0;  // the raw grid size
  std::uint64_t feasible = 0;
  std::array<std::uint64_t, kVerdictCount> by_verdict{};  // index Verdict; [feasible] unused
  // Per entry of study.constraints.limits; sums to rejected(Verdict::limits). counts_for sizes it.
  std::vector<std::uint64_t> by_limit;

  [[nodiscard]] std::uint64_t rejected(Verdict v) const noexcept {
    return by_verdict[static_cast<std::size_t>(v)];
  }
  // The designs counted under r: a limit's own count, else its verdict's.
  [[nodiscard]] std::uint64_t rejected(const Rejection& r) const noexcept {
    return r.verdict == Verdict::limits ? by_limit[r.limit] : rejected(r.verdict);
  }
  // n designs rejected by r (r.verdict is not feasible).
  void reject(const Rejection& r, std::uint64_t n = 1) noexcept {
    by_verdict[static_cast<std::size_t>(r.verdict)] += n;
    if (r.verdict == Verdict::limits) by_limit[r.limit] += n;
  }
  void add(const Counts& other) noexcept;  // other counts part of the same study's designs
  // The designs judged: feasible + every rejection; total once a run is complete.
  [[nodiscard]] std::uint64_t evaluated() const noexcept;
  // The constraint that removed the last designs standing: of those that rejected any design,
  // the last in the order they are applied (limits in their listed order). Nothing feasible,
  // this is the one that made the difference: every design that met the constraints before it
  // failed it. Verdict::feasible when nothing was rejected.
  [[nodiscard]] Rejection last_rejecting() const noexcept;
};

// Zero counts for `study`: by_limit holds one entry per limit.
[[nodiscard]] Counts counts_for(const Study& study);
// Why nothing is feasible, from the counts: "wheel_speed_match removed the last designs
// standing: it rejected the 12 that met every constraint applied before it".
[[nodiscard]] std::string no_feasible_reason(const Study& study, const Counts& c);

}  // namespace drivesweep
