#include "drivesweep/io/text_file.hpp"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/system_reason.hpp"

namespace drivesweep {

std::string read_text_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw InputError(name + ": cannot open: no such file");
  }
  if (ec) throw InputError(name + ": cannot open: " + system_reason(ec));
  if (std::filesystem::is_directory(status)) {
    throw InputError(name + ": is a directory, not a file");
  }

  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(name + ": cannot open: " + system_reason(errno != 0 ? errno : EIO));
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw InputError(name + ": cannot read");
  return contents.str();
}

}  // namespace drivesweep
