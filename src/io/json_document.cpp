#include "drivesweep/io/json_document.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/system_reason.hpp"
#include "io/utf8.hpp"

namespace drivesweep {
namespace {

using nlohmann::json;

constexpr std::string_view kBom = "\xEF\xBB\xBF";
constexpr std::size_t kDescribeMaxChars = 60;

bool is_json_space(char c) noexcept { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

using text::is_continuation;

// "<path>:LINE:COL" for a byte offset into valid UTF-8 text; COL counts code points.
std::string location(const std::string& path, std::string_view text, std::size_t offset) {
  const text::TextPosition p =
      text::position_of(text, offset, text.starts_with(kBom) ? kBom.size() : 0);
  return path + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error
// while parsing object - unexpected end of input; expected '}'" -> "unexpected end of input;
// expected '}'" (the "last read" echo is dropped: it may hold raw control characters).
std::string short_reason(std::string what) {
  if (const auto syntax = what.find("syntax error "); syntax != std::string::npos) {
    if (const auto dash = what.find("- ", syntax); dash != std::string::npos) {
      what.erase(0, dash + 2);
    }
  } else if (const auto bracket = what.find("] "); bracket != std::string::npos) {
    what.erase(0, bracket + 2);
  }
  constexpr std::string_view kLastRead = "; last read: '";
  if (const auto start = what.find(kLastRead); start != std::string::npos) {
    const auto expected = what.rfind("'; expected ");
    if (expected != std::string::npos && expected >= start + kLastRead.size()) {
      what.erase(start, expected + 1 - start);
    } else {
      what.erase(start);
    }
  }
  return what;
}

// Offset of the bracket that opens the (kMaxJsonNesting + 1)-th level of arrays and objects, or
// npos. Brackets inside strings do not count; the text is valid UTF-8 and may be malformed JSON
// (the parser reports that).
std::size_t first_too_deep(std::string_view text) noexcept {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character, whatever it is
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonNesting) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

// The exact decimal value of a whole double ("18446744073709551616").
std::string exact_decimal(double whole) {
  char buffer[400];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, whole, std::chars_format::fixed, 0);
  return std::string(buffer, result.ptr);
}

// Whether a number token is written as a whole number: digits, with an optional leading '-'.
bool is_whole_number_literal(std::string_view raw) noexcept {
  if (raw.starts_with('-')) raw.remove_prefix(1);
  return !raw.empty() && raw.find_first_not_of("0123456789") == std::string_view::npos;
}

// The rule a whole number that a double cannot hold breaks, and what it would read as.
std::string inexact_whole_number_rule(double read_as) {
  return "; not exactly representable: beyond 2^53 = 9007199254740992 a double holds only some "
         "whole numbers, and this one would read as " +
         exact_decimal(read_as);
}

// Builds the DOM and records duplicate keys with their exact JSON pointer.
class StrictSax final : public nlohmann::json_sax<json> {
 public:
  explicit StrictSax(std::string path) : path_(std::move(path)) {}

  bool null() override { return add(json(nullptr)); }
  bool boolean(bool v) override { return add(json(v)); }
  bool number_integer(number_integer_t v) override {
    const auto d = static_cast<double>(v);  // -2^63 <= d <= 2^63: exact or rounded
    if (d >= 0x1p63 || static_cast<number_integer_t>(d) != v) inexact(std::to_string(v), d);
    return add(json(v));
  }
  bool number_unsigned(number_unsigned_t v) override {
    const auto d = static_cast<double>(v);  // 0 <= d <= 2^64
    if (d >= 0x1p64 || static_cast<number_unsigned_t>(d) != v) inexact(std::to_string(v), d);
    return add(json(v));
  }
  bool number_float(number_float_t v, const string_t& raw) override {
    // A whole number beyond 64 bits reaches here as a double; compare its digits with the text.
    if (is_whole_number_literal(raw) && std::isfinite(v)) {
      std::string_view digits(raw);
      if (digits.starts_with('-')) digits.remove_prefix(1);
      if (exact_decimal(std::fabs(v)) != digits) inexact(raw, v);
    }
    return add(json(v));
  }
  bool string(string_t& v) override { return add(json(std::move(v))); }
  bool binary(binary_t& v) override { return add(json::binary(v)); }  // not used by JSON text

  bool start_object(std::size_t /*elements*/) override {
    json* value = place(json::object());
    frames_.push_back(Frame{value, {}, {}, 0});
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) {
      problems_.push_back(path_ + ": " + pointer() + ": duplicate key " + quote(k) +
                          "; each key may appear once");
    }
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*elements*/) override {
    json* value = place(json::array());
    frames_.push_back(Frame{value, {}, {}, 0});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::json::exception& ex) override {
    error_position_ = position;
    error_token_ = last_token;
    error_id_ = ex.id;
    error_what_ = ex.what();
    failed_ = true;
    return false;
  }

  [[nodiscard]] bool failed() const noexcept { return failed_; }
  [[nodiscard]] std::size_t error_position() const noexcept { return error_position_; }
  [[nodiscard]] const std::string& error_token() const noexcept { return error_token_; }
  [[nodiscard]] int error_id() const noexcept { return error_id_; }
  [[nodiscard]] const std::string& error_what() const noexcept { return error_what_; }
  // Duplicate keys and inexact whole numbers, in document order.
  [[nodiscard]] std::vector<std::string>& problems() noexcept { return problems_; }
  [[nodiscard]] json& root() noexcept { return root_; }

 private:
  struct Frame {
    json* value;                 // the object or array being filled
    std::set<std::string> keys;  // objects: keys seen so far
    std::string key;             // objects: key of the member being read
    std::size_t elements;        // arrays: elements begun so far
  };

  static std::string quote(const std::string& s) {
    return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
  }

  // Pointer of the member or element currently being read, through every open frame; with
  // `next`, of the value about to be placed (in an array: its next element).
  [[nodiscard]] std::string pointer(bool next = false) const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool placing = next && i + 1 == frames_.size();
      p += '/';
      p += f.value->is_object() ? escape_pointer_token(f.key)
                                : std::to_string(placing ? f.elements : f.elements - 1);
    }
    return p;
  }

  // Records a whole number, written as `text`, that reads as the different double `read_as`.
  void inexact(const std::string& text, double read_as) {
    std::string shown = text.size() > 40 ? text.substr(0, 37) + "..." : text;
    const std::string at = pointer(/*next=*/true);
    problems_.push_back(path_ + ": " + (at.empty() ? "/" : at) + " = " + shown +
                        inexact_whole_number_rule(read_as));
  }

  // Stores a new value where the parser is and returns its address.
  json* place(json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.value->is_array()) {
      ++f.elements;
      f.value->push_back(std::move(v));
      return &f.value->back();
    }
    json& slot = (*f.value)[f.key];  // a duplicate overwrites; it is reported anyway
    slot = std::move(v);
    return &slot;
  }
  bool add(json&& v) {
    place(std::move(v));
    return true;
  }

  std::string path_;
  json root_;
  std::vector<Frame> frames_;
  std::vector<std::string> problems_;
  bool failed_ = false;
  std::size_t error_position_ = 0;
  std::string error_token_;
  int error_id_ = 0;
  std::string error_what_;
};

const char* article_and_type(const json& v) {
  switch (v.type()) {
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::null:
      return "null";
    case json::value_t::binary:
      return "binary data";
    default:
      return "a number";
  }
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

}  // namespace

std::string escape_pointer_token(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string describe_json_value(const nlohmann::json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    const double d = v.get<double>();
    return std::isnan(d) ? "nan" : (d > 0 ? "inf" : "-inf");
  }
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() <= kDescribeMaxChars) return s;
  std::size_t cut = kDescribeMaxChars - 3;
  while (cut > 0 && is_continuation(static_cast<unsigned char>(s[cut]))) --cut;  // whole chars
  s.resize(cut);
  s += v.is_string() ? "...\"" : "...";
  return s;
}

JsonDocument parse_json_text(std::string_view text, const std::string& path_for_messages) {
  const std::string& path = path_for_messages;
  std::string_view body = text;
  if (body.starts_with(kBom)) body.remove_prefix(kBom.size());
  if (std::all_of(body.begin(), body.end(), is_json_space)) {
    throw InputError(path + ": file is empty; expected a JSON object");
  }
  if (text::starts_with_utf16_bom(text)) {
    throw InputError(path +
                     ": UTF-16 text (it starts with a UTF-16 byte order mark); save it as "
                     "UTF-8");
  }
  // A NUL byte is binary data: nlohmann would read it as the end of the input.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(location(path, text, nul) +
                     ": a NUL byte: binary data, not JSON text; expected a JSON object");
  }
  if (const std::size_t bad = text::first_invalid_utf8(text); bad != std::string_view::npos) {
    throw InputError(location(path, text, bad) + ": not valid UTF-8");
  }
  if (const std::size_t deep = first_too_deep(text); deep != std::string_view::npos) {
    throw InputError(location(path, text, deep) + ": arrays and objects nested more than " +
                     std::to_string(kMaxJsonNesting) +
                     " deep; a study or design needs only a few levels");
  }

  StrictSax sax(path);
  json::sax_parse(text.begin(), text.end(), &sax, json::input_format_t::json, /*strict=*/true);
  if (sax.failed()) {
    // nlohmann's position is 1-based and points at the last character read.
    const std::size_t pos = sax.error_position();
    const std::size_t token_size = sax.error_token().size();
    const std::size_t token_start = pos >= token_size ? pos - token_size : 0;
    if (sax.error_id() == 406) {  // a float that overflows a double; nlohmann would give inf
      std::string number = sax.error_token();
      if (number.size() > 40) number = number.substr(0, 37) + "...";
      throw InputError(location(path, text, token_start) + ": number out of range: " + number +
                       " does not fit in a double");
    }
    // pos - 1 is the last character read: where a lexer error was found, or the last character
    // of an unexpected token. A string, number or literal token is reported at its start; its
    // token string is exactly its text (nlohmann resets it there, not for punctuation).
    std::size_t offset = pos > 0 ? pos - 1 : 0;
    const bool lexer_error = sax.error_what().find("; last read: '") != std::string::npos;
    const bool punctuation_or_end =
        offset >= text.size() ||
        std::string_view("[]{}:,").find(text[offset]) != std::string_view::npos;
    if (!lexer_error && !punctuation_or_end && token_size > 0) offset = token_start;
    throw InputError(location(path, text, offset) +
                     ": invalid JSON: " + short_reason(sax.error_what()));
  }

  std::vector<std::string> problems;
  if (!sax.root().is_object()) {
    problems.push_back(path + ": top level is " + article_and_type(sax.root()) +
                       "; expected a JSON object");
  }
  for (std::string& p : sax.problems()) problems.push_back(std::move(p));
  if (!problems.empty()) throw InputError(std::move(problems));
  return JsonDocument{path, std::move(sax.root())};
}

JsonDocument read_json_file(const std::filesystem::path& path) {
  const std::string shown = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw InputError(shown + ": cannot open: no such file");
  }
  if (status.type() == std::filesystem::file_type::directory) {
    throw InputError(shown + ": is a directory, not a file");
  }

  errno = 0;
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    throw InputError(shown + ": cannot open: " + system_reason(errno != 0 ? errno : EIO));
  }
  std::string text;
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, n);
  if (std::ferror(file.get())) {
    throw InputError(shown + ": cannot read: " + system_reason(errno != 0 ? errno : EIO));
  }
  return parse_json_text(text, shown);
}

}  // namespace drivesweep
