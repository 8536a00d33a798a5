#pragma once
// An output that cannot be written: the output folder or a result file (permission, a full
// disk, a file where the folder should be). One line naming the path and the reason; main()
// prints it and exits with code 3. Files are replaced whole or not at all, so an earlier run's
// stay as they were.

#include <stdexcept>

namespace drivesweep {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace drivesweep
