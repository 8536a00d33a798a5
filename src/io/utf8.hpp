#pragma once
// Checks on the raw bytes of a text input (a study, a design, a template), shared by the JSON
// and template readers so that both reject binary data and non-UTF-8 text alike.

#include <cstddef>
#include <string_view>

namespace drivesweep::text {

[[nodiscard]] inline bool is_continuation(unsigned char c) noexcept { return (c & 0xC0U) == 0x80U; }

// Offset of the first byte that does not start a well-formed UTF-8 sequence (Unicode Table
// 3-7), or npos.
[[nodiscard]] inline std::size_t first_invalid_utf8(std::string_view s) noexcept {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80U) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80U, hi = 0xBFU;  // allowed range of the second byte
    if (b0 >= 0xC2U && b0 <= 0xDFU) {
      len = 2;
    } else if (b0 >= 0xE0U && b0 <= 0xEFU) {
      len = 3;
      if (b0 == 0xE0U) lo = 0xA0U;  // no overlongs
      if (b0 == 0xEDU) hi = 0x9FU;  // no surrogates
    } else if (b0 >= 0xF0U && b0 <= 0xF4U) {
      len = 4;
      if (b0 == 0xF0U) lo = 0x90U;  // no overlongs
      if (b0 == 0xF4U) hi = 0x8FU;  // nothing above U+10FFFF
    } else {
      return i;
    }
    for (std::size_t k = 1; k < len; ++k) {
      if (i + k >= s.size()) return i;
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (b < lo || b > hi) : !is_continuation(b)) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

// Text saved as UTF-16 (some Windows editors do): it starts with a UTF-16 byte order mark.
[[nodiscard]] inline bool starts_with_utf16_bom(std::string_view s) noexcept {
  return s.starts_with("\xFF\xFE") || s.starts_with("\xFE\xFF");
}

// 1-based line and column (in code points, for valid UTF-8 before it) of a byte offset.
struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

[[nodiscard]] inline TextPosition position_of(std::string_view text, std::size_t offset,
                                              std::size_t first_line_start = 0) noexcept {
  if (offset > text.size()) offset = text.size();
  TextPosition p;
  std::size_t line_start = first_line_start;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      line_start = i + 1;
    }
  }
  for (std::size_t i = line_start < offset ? line_start : offset; i < offset; ++i) {
    if (!is_continuation(static_cast<unsigned char>(text[i]))) ++p.column;
  }
  return p;
}

}  // namespace drivesweep::text
