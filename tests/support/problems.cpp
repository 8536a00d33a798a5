#include "support/problems.hpp"

#include "support/study_text.hpp"

namespace drivesweep::test {

std::vector<std::string> study_problems(std::string_view text, const std::string& file) {
  return problems_of([&] { (void)study_from(text, file); }, text);
}

}  // namespace drivesweep::test
