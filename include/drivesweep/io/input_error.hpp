#pragma once
// Bad input: every problem found, each one line naming the file, the JSON pointer or line, the
// value and the rule. main() prints them and exits with code 2 (an output that cannot be
// written is an OutputError, output_error.hpp).

#include <stdexcept>
#include <string>
#include <vector>

namespace drivesweep {

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> problems);
  explicit InputError(std::string problem)
      : InputError(std::vector<std::string>{std::move(problem)}) {}
  [[nodiscard]] const std::vector<std::string>& problems() const noexcept { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Collects problems while a file is read, so that all of them are reported at once.
class Diagnostics {
 public:
  void add(std::string problem) { problems_.push_back(std::move(problem)); }
  [[nodiscard]] bool empty() const noexcept { return problems_.empty(); }
  [[nodiscard]] const std::vector<std::string>& problems() const noexcept { return problems_; }
  // Throws InputError with everything collected, if anything was.
  void throw_if_any() const;

 private:
  std::vector<std::string> problems_;
};

}  // namespace drivesweep
