#include "drivesweep/search/search_space.hpp"

#include <algorithm>

namespace drivesweep {
namespace {

// The end of a same_as chain (the loader rejected cycles).
const ParameterInfo* chain_root(const Study& study, const ParameterInfo* p) {
  const ParameterInfo* at = p;
  for (const ParameterAxis* a = study.axis(at); a != nullptr && a->same_as != nullptr;
       a = study.axis(at)) {
    at = a->same_as;
  }
  return at;
}

SpaceAxis make_axis(const ParameterAxis& a) {
  SpaceAxis s;
  s.parameter = a.parameter;
  s.written = a.written;
  if (a.continuous) {  // a real interval (a whole-number one is its whole numbers, listed)
    s.continuous = true;
    s.lo = a.from;
    s.hi = a.to;
    return s;
  }
  s.values = a.values;
  s.lo = s.hi = s.values.empty() ? 0.0 : s.values.front();
  for (double v : s.values) {
    s.lo = std::min(s.lo, v);
    s.hi = std::max(s.hi, v);
  }
  return s;
}

}  // namespace

SearchSpace::SearchSpace(const Study& study) : base_(study.base) {
  for (const ParameterAxis& a : study.axes) {
    if (a.same_as != nullptr) {
      links_.push_back({a.parameter, chain_root(study, a.parameter)});
      continue;
    }
    SpaceAxis s = make_axis(a);
    const bool varies = s.continuous ? s.hi > s.lo : s.values.size() > 1;
    if (varies) {
      axes_.push_back(std::move(s));
    } else if (!s.values.empty() || s.continuous) {
      base_.*a.parameter->member = s.continuous ? s.lo : s.values.front();  // a single value
    }
  }
  std::uint64_t stride = 1;
  for (auto it = axes_.rbegin(); it != axes_.rend(); ++it) {
    if (it->continuous) continue;
    it->stride = stride;
    stride *= it->values.size();
  }
  apply_links(base_);
}

std::optional<std::size_t> SearchSpace::axis_of(const ParameterInfo* p) const noexcept {
  const ParameterInfo* r = root(p);
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    if (axes_[i].parameter == r) return i;
  }
  return std::nullopt;
}

const ParameterInfo* SearchSpace::root(const ParameterInfo* p) const noexcept {
  for (const Link& l : links_) {
    if (l.target == p) return l.root;
  }
  return p;
}

void SearchSpace::apply_links(Design& d) const noexcept {
  for (const Link& l : links_) d.*l.target->member = d.*l.root->member;
}

bool SearchSpace::has_continuous() const noexcept {
  for (const SpaceAxis& a : axes_) {
    if (a.continuous) return true;
  }
  return false;
}

bool SearchSpace::has_discrete() const noexcept {
  for (const SpaceAxis& a : axes_) {
    if (!a.continuous) return true;
  }
  return false;
}

double SearchSpace::discrete_size() const noexcept {
  double n = 1;
  for (const SpaceAxis& a : axes_) {
    if (!a.continuous) n *= static_cast<double>(a.values.size());
  }
  return n;
}

std::uint64_t SearchSpace::discrete_count() const noexcept {
  std::uint64_t n = 1;
  for (const SpaceAxis& a : axes_) {
    if (!a.continuous) n *= a.values.size();
  }
  return n;
}

}  // namespace drivesweep
