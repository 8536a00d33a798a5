#include "drivesweep/study/study.hpp"

namespace drivesweep {

const ParameterAxis* Study::axis(const ParameterInfo* p) const noexcept {
  for (const auto& a : axes) {
    if (a.parameter == p) return &a;
  }
  return nullptr;
}

const ParameterInfo* Study::link_root(const ParameterAxis& a) const noexcept {
  const ParameterInfo* at = a.same_as;
  while (const ParameterAxis* next = axis(at)) {
    if (next->same_as == nullptr) break;
    at = next->same_as;
  }
  return at;
}

}  // namespace drivesweep
