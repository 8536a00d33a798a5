#include "drivesweep/io/input_error.hpp"

namespace drivesweep {

InputError::InputError(std::vector<std::string> problems)
    : std::runtime_error(problems.empty() ? std::string("bad input") : problems.front()),
      problems_(std::move(problems)) {}

void Diagnostics::throw_if_any() const {
  if (!problems_.empty()) throw InputError(problems_);
}

}  // namespace drivesweep
