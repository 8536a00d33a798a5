#pragma once
// A whole text file read into memory, with the messages of a file that cannot be read.

#include <filesystem>
#include <string>

namespace drivesweep {

// The file's contents. Throws InputError "NAME: cannot open: no such file" (or the system's
// reason), "NAME: is a directory, not a file", "NAME: cannot read".
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path);

}  // namespace drivesweep
