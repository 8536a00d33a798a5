#pragma once
// The folder `drivesweep run` writes a study's results to when --out does not name one: the
// study's name made a safe folder name inside the working folder. Never an absolute path, never
// "." or "..", never empty, never hidden, at most kMaxOutputFolderBytes long; only --out writes
// elsewhere.

#include <cstddef>
#include <string>
#include <string_view>

namespace drivesweep {

inline constexpr std::size_t kMaxOutputFolderBytes = 100;

// `text` made a folder name: letters, digits, '.', '_', '-' and any non-ASCII character (valid
// UTF-8) are kept; every other run of characters (a '/', a space, a tab) becomes one '-';
// leading and trailing '.' and '-' go; the rest is cut to kMaxOutputFolderBytes at a character
// boundary. Empty when nothing is left. "../escaped" -> "escaped", "/tmp/x" -> "tmp-x".
[[nodiscard]] std::string safe_folder_name(std::string_view text);

// safe_folder_name(name), else (when empty) of `file_stem` (the study file's name), else
// "drivesweep-results".
[[nodiscard]] std::string output_folder_name(std::string_view name, std::string_view file_stem);

}  // namespace drivesweep
