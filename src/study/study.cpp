#include "drivesweep/study/study.hpp"

namespace drivesweep {

const ParameterAxis* Study::axis(const ParameterInfo* p) const noexcept {
  for (const auto& a : axes) {
    if (a.parameter == p) return &a;
  }
  return nullptr;
}

}  // namespace drivesweep
