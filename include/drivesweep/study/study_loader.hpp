#pragma once
// Strict loading of study files (docs/study-format.md): unknown keys are errors with a did-you-mean
// hint, every error names the file and JSON pointer, and all problems are reported at once.

#include <filesystem>
#include <string>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// Throws InputError with every problem found.
[[nodiscard]] Study load_study(const JsonDocument& doc);
[[nodiscard]] Study load_study_file(const std::filesystem::path& path);

// The study's name when it has none: the file name without its extension.
[[nodiscard]] std::string default_study_name(const std::string& path);

}  // namespace drivesweep
