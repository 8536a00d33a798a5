#include "support/paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace drivesweep::test {

std::filesystem::path reference_path(const std::string& name) {
  return std::filesystem::path(DRIVESWEEP_REFERENCE_DIR) / name;
}

std::filesystem::path test_data_path(const std::string& name) {
  return std::filesystem::path(DRIVESWEEP_TEST_DATA_DIR) / name;
}

std::filesystem::path studies_dir() { return DRIVESWEEP_STUDIES_DIR; }

std::filesystem::path study_path(const std::string& name) { return studies_dir() / name; }

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

nlohmann::json reference_json(const std::string& name) {
  std::ifstream in(reference_path(name));
  EXPECT_TRUE(in.good()) << "cannot open the reference " << name;
  return nlohmann::json::parse(in);
}

}  // namespace drivesweep::test
