#include "drivesweep/study/output_folder.hpp"

namespace drivesweep {
namespace {

bool is_kept(unsigned char c) noexcept {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-' || c >= 0x80;
}

}  // namespace

std::string safe_folder_name(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (is_kept(static_cast<unsigned char>(c))) {
      out += c;
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  if (out.size() > kMaxOutputFolderBytes) {
    std::size_t cut = kMaxOutputFolderBytes;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0U) == 0x80U) --cut;
    out.resize(cut);
  }
  const std::size_t first = out.find_first_not_of(".-");
  if (first == std::string::npos) return {};
  const std::size_t last = out.find_last_not_of(".-");
  return out.substr(first, last + 1 - first);
}

std::string output_folder_name(std::string_view name, std::string_view file_stem) {
  if (std::string folder = safe_folder_name(name); !folder.empty()) return folder;
  if (std::string folder = safe_folder_name(file_stem); !folder.empty()) return folder;
  return "drivesweep-results";
}

}  // namespace drivesweep
