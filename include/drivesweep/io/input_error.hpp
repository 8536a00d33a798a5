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

// Collects problems while a file is read, so that all of them are reported at once, and
// warnings: values that are allowed but unlikely (an implausible wheel size), shown to the user
// when the input has no problem.
class Diagnostics {
 public:
  void add(std::string problem) { problems_.push_back(std::move(problem)); }
  void warn(std::string warning) { warnings_.push_back(std::move(warning)); }
  [[nodiscard]] bool empty() const noexcept { return problems_.empty(); }
  [[nodiscard]] const std::vector<std::string>& problems() const noexcept { return problems_; }
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  // Throws InputError with every problem collected, if any was.
  void throw_if_any() const;

 private:
  std::vector<std::string> problems_;
  std::vector<std::string> warnings_;
};

}  // namespace drivesweep
