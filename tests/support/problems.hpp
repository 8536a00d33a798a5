#pragma once
// The problems bad input is reported with: the lines of the InputError a read throws.

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "drivesweep/io/input_error.hpp"

namespace drivesweep::test {

// The problems of the InputError that read() throws; a test failure naming `what`, and no
// problems, when it throws none.
template <class Read>
[[nodiscard]] std::vector<std::string> problems_of(Read&& read, std::string_view what) {
  try {
    std::forward<Read>(read)();
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "no InputError for " << what;
  return {};
}

// The problems load_study reports for `text` read as the file `file`.
[[nodiscard]] std::vector<std::string> study_problems(std::string_view text,
                                                      const std::string& file = "s.json");

}  // namespace drivesweep::test
