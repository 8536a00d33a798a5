#include "drivesweep/report/pareto_archive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace drivesweep {
namespace {

bool keys_less(const ParetoKeys& a, const ParetoKeys& b) noexcept {
  return std::lexicographical_compare(a.values.begin(), a.values.begin() + a.size, b.values.begin(),
                                      b.values.begin() + b.size);
}

}  // namespace

// The ranking's tie rule (Evaluator::objective_key): 40 bits of mantissa, about 12 digits.
double tie_rounded(double x) noexcept {
  if (std::isnan(x)) return std::numeric_limits<double>::infinity();
  if (!std::isfinite(x) || x == 0.0) return x + 0.0;  // +-infinity as is; -0 as +0
  int exponent = 0;
  const double mantissa = std::frexp(x, &exponent);
  constexpr int kBits = 40;
  return std::ldexp(std::nearbyint(std::ldexp(mantissa, kBits)), exponent - kBits);
}

bool operator==(const ParetoKeys& a, const ParetoKeys& b) noexcept {
  return a.size == b.size &&
         std::equal(a.values.begin(), a.values.begin() + a.size, b.values.begin());
}

ParetoKeys pareto_keys(const std::vector<ParetoMetric>& metrics, const Metrics& m) noexcept {
  ParetoKeys k;
  k.size = std::min(metrics.size(), k.values.size());
  for (std::size_t i = 0; i < k.size; ++i) {
    const double v = m[metrics[i].metric];
    // NaN is worst in either direction; a maximised value is negated after the NaN check.
    k.values[i] = std::isnan(v) ? std::numeric_limits<double>::infinity()
                                : tie_rounded(metrics[i].maximize ? -v : v);
  }
  return k;
}

bool dominates(const ParetoKeys& a, const ParetoKeys& b) noexcept {
  bool better = false;
  for (std::size_t i = 0; i < a.size; ++i) {
    if (a.values[i] > b.values[i]) return false;
    better = better || a.values[i] < b.values[i];
  }
  return better;
}

ParetoArchive::ParetoArchive(std::vector<ParetoMetric> metrics, std::size_t cap)
    : metrics_(std::move(metrics)), cap_(std::max<std::size_t>(1, cap)) {}

void ParetoArchive::observe(std::uint64_t grid_index, const Design& d, const Metrics& m) {
  insert(ParetoGroup{pareto_keys(metrics_, m), grid_index, 1, d, m});
}

// One pass: a group that equals or dominates g absorbs or rejects it (and then g dominates no
// group, the archive being mutually non-dominated); otherwise the groups g dominates go.
void ParetoArchive::insert(const ParetoGroup& g) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    ParetoGroup& e = groups_[i];
    if (e.keys == g.keys) {
      e.count += g.count;
      if (g.grid_index < e.grid_index) {
        e.grid_index = g.grid_index;
        e.design = g.design;
        e.metrics = g.metrics;
      }
      return;
    }
    if (dominates(e.keys, g.keys)) return;
    if (!dominates(g.keys, e.keys)) {
      if (kept != i) groups_[kept] = std::move(e);
      ++kept;
    }
  }
  groups_.resize(kept);
  groups_.push_back(g);
  if (groups_.size() > cap_) drop_highest_index();
}

void ParetoArchive::drop_highest_index() {
  auto worst = std::max_element(
      groups_.begin(), groups_.end(),
      [](const ParetoGroup& a, const ParetoGroup& b) { return a.grid_index < b.grid_index; });
  groups_.erase(worst);
  ++dropped_;
}

void ParetoArchive::merge(FeasibleObserver& other) {
  auto& o = dynamic_cast<ParetoArchive&>(other);
  for (const ParetoGroup& g : o.groups_) insert(g);
  dropped_ += o.dropped_;
}

std::vector<ParetoGroup> ParetoArchive::sorted() const {
  std::vector<ParetoGroup> out = groups_;
  std::sort(out.begin(), out.end(), [](const ParetoGroup& a, const ParetoGroup& b) {
    return keys_less(a.keys, b.keys) || (a.keys == b.keys && a.grid_index < b.grid_index);
  });
  return out;
}

}  // namespace drivesweep
