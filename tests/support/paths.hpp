#pragma once
// Where the tests find their files: the independent reference values (tests/data/reference),
// the test data (tests/data) and the shipped studies (studies/).

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace drivesweep::test {

[[nodiscard]] std::filesystem::path reference_path(const std::string& name);
[[nodiscard]] std::filesystem::path test_data_path(const std::string& name);
[[nodiscard]] std::filesystem::path studies_dir();
[[nodiscard]] std::filesystem::path study_path(const std::string& name);

// The whole file as bytes; empty when it cannot be read.
[[nodiscard]] std::string file_text(const std::filesystem::path& path);
// A reference JSON file (default-design.json, ...); a test failure when it cannot be opened.
[[nodiscard]] nlohmann::json reference_json(const std::string& name);

}  // namespace drivesweep::test
