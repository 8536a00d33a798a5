#include "drivesweep/report/objective_maps.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A pair qualifies for the heat map when at least this share of its cells is filled.
constexpr double kMinFill = 0.5;
// A parameter moves the best objective when its spread exceeds this share of the objective's
// magnitude (below it, the round-off of ties such as 1.1e-16 s).
constexpr double kNegligibleSpread = 1e-9;

// The index of `value` among the ascending `sorted` values; kNone if absent (never, for a
// design of the study's grid).
std::size_t index_of(const std::vector<double>& sorted, double value) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), value);
  if (it == sorted.end() || *it != value) return kNone;
  return static_cast<std::size_t>(it - sorted.begin());
}

}  // namespace

void BestCell::offer(const BestCell& c) noexcept {
  if (c.key < key || (c.key == key && c.index < index)) *this = c;
}

ObjectiveMaps::ObjectiveMaps(const Study& study) {
  for (const ParameterAxis& a : study.axes) {
    // An axis longer than the cell budget would not fit in any pair: not a candidate.
    if (!a.varies() || a.values.size() > kMaxObjectiveMapCells) continue;
    std::vector<double> sorted = a.values;
    std::sort(sorted.begin(), sorted.end());
    axes_.push_back(Axis{a.parameter, sorted, std::vector<BestCell>(sorted.size())});
  }
  std::size_t cells = 0;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    for (std::size_t b = a + 1; b < axes_.size(); ++b) {
      const std::size_t n = axes_[a].sorted.size() * axes_[b].sorted.size();
      if (n > kMaxObjectiveMapCells - cells) continue;
      cells += n;
      pairs_.push_back(Pair{a, b, std::vector<BestCell>(n)});
    }
  }
}

void ObjectiveMaps::observe(std::uint64_t grid_index, const Design& d, double objective,
                            double key) {
  const BestCell c{key, grid_index, objective};
  std::array<std::size_t, 32> at{};  // parameter_table has fewer entries
  for (std::size_t i = 0; i < axes_.size() && i < at.size(); ++i) {
    at[i] = index_of(axes_[i].sorted, d.*axes_[i].parameter->member);
    if (at[i] != kNone) axes_[i].best[at[i]].offer(c);
  }
  for (Pair& p : pairs_) {
    if (at[p.a] == kNone || at[p.b] == kNone) continue;
    p.cells[at[p.b] * axes_[p.a].sorted.size() + at[p.a]].offer(c);
  }
}

void ObjectiveMaps::merge(const ObjectiveMaps& other) {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    for (std::size_t v = 0; v < axes_[i].best.size(); ++v) {
      axes_[i].best[v].offer(other.axes_[i].best[v]);
    }
  }
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    for (std::size_t c = 0; c < pairs_[p].cells.size(); ++c) {
      pairs_[p].cells[c].offer(other.pairs_[p].cells[c]);
    }
  }
}

double ObjectiveMaps::spread(const Axis& axis) const {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const BestCell& c : axis.best) {
    if (!c.filled() || !std::isfinite(c.objective)) continue;
    lo = std::min(lo, c.objective);
    hi = std::max(hi, c.objective);
  }
  return hi >= lo ? hi - lo : 0.0;
}

double ObjectiveMaps::fill(const Pair& pair) const {
  const std::size_t nx = axes_[pair.a].sorted.size();
  const std::size_t ny = axes_[pair.b].sorted.size();
  std::vector<bool> column(nx), row(ny);
  std::size_t filled = 0;
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      if (!pair.cells[iy * nx + ix].filled()) continue;
      ++filled;
      column[ix] = true;
      row[iy] = true;
    }
  }
  const auto cols = static_cast<double>(std::count(column.begin(), column.end(), true));
  const auto rows = static_cast<double>(std::count(row.begin(), row.end(), true));
  return filled == 0 ? 0.0 : static_cast<double>(filled) / (cols * rows);
}

HeatMap ObjectiveMaps::make_map(const Pair& pair, const std::string& why) const {
  const Axis& x = axes_[pair.a];
  const Axis& y = axes_[pair.b];
  HeatMap m;
  m.x = x.parameter;
  m.y = y.parameter;
  m.x_values = x.sorted;
  m.y_values = y.sorted;
  m.best.reserve(pair.cells.size());
  for (const BestCell& c : pair.cells) m.best.push_back(c.filled() ? c.objective : kNaN);
  m.x_spread = spread(x);
  m.y_spread = spread(y);
  m.fill = fill(pair);
  m.why = why;
  return m;
}

bool ObjectiveMaps::matters(const Axis& axis) const {
  double scale = 0;
  for (const BestCell& c : axis.best) {
    if (c.filled() && std::isfinite(c.objective)) scale = std::max(scale, std::fabs(c.objective));
  }
  return spread(axis) > kNegligibleSpread * scale;
}

const ObjectiveMaps::Pair* ObjectiveMaps::widest_spread(
    const std::vector<const Pair*>& pairs) const {
  const Pair* chosen = nullptr;
  double best_score = -1;
  for (const Pair* p : pairs) {
    const double score = spread(axes_[p->a]) + spread(axes_[p->b]);
    if (fill(*p) >= kMinFill && score > best_score) {
      best_score = score;
      chosen = p;
    }
  }
  return chosen;
}

const ObjectiveMaps::Pair* ObjectiveMaps::fullest(const std::vector<const Pair*>& pairs) const {
  const Pair* chosen = nullptr;
  double best_fill = 0;
  for (const Pair* p : pairs) {
    if (const double f = fill(*p); f > best_fill) {
      best_fill = f;
      chosen = p;
    }
  }
  return chosen;
}

std::optional<HeatMap> ObjectiveMaps::heat_map() const {
  std::vector<const Pair*> both_matter, all;
  for (const Pair& p : pairs_) {
    all.push_back(&p);
    if (matters(axes_[p.a]) && matters(axes_[p.b])) both_matter.push_back(&p);
  }
  if (const Pair* p = widest_spread(both_matter)) {
    return make_map(*p,
                    "the two swept parameters along which the best objective changes most "
                    "(largest sum of spreads) among pairs not tied together by a constraint");
  }
  if (const Pair* p = fullest(both_matter)) {
    return make_map(*p,
                    "the pair with the most feasible cells among the swept parameters that move "
                    "the best objective (every pair of them is tied together by a constraint)");
  }
  if (const Pair* p = widest_spread(all)) {
    return make_map(*p,
                    "the pair along which the best objective changes most (largest sum of "
                    "spreads) among pairs not tied together by a constraint (no two swept "
                    "parameters both move it)");
  }
  if (const Pair* p = fullest(all)) {
    return make_map(*p,
                    "every pair of swept parameters is tied together by a constraint; this is "
                    "the pair with the most feasible cells");
  }
  return std::nullopt;
}

}  // namespace drivesweep
