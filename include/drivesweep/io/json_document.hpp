#pragma once
// Strict JSON reading: every file-level problem (missing, unreadable, empty, bad UTF-8, syntax,
// nesting too deep, number overflow, a whole number a double cannot hold, duplicate keys,
// non-object top level) becomes one InputError line that starts with the user's path, so later
// stages only ever see a well-formed object of bounded depth whose numbers read exactly.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace drivesweep {

// Arrays and objects nested deeper than this are refused (a study needs a handful of levels), so
// that nothing that walks a document can exhaust the stack.
inline constexpr std::size_t kMaxJsonNesting = 64;

struct JsonDocument {
  std::string path;     // as given by the user, used as-is in every message
  nlohmann::json root;  // always an object
};

// Reads and parses a JSON file strictly (parse_json_text on its bytes). Throws InputError with
// one "<path>: ..." line per problem: cannot open / is a directory / cannot read, then whatever
// parse_json_text reports.
[[nodiscard]] JsonDocument read_json_file(const std::filesystem::path& path);

// Parses `text` strictly. Throws InputError for empty text, invalid UTF-8, nesting deeper than
// kMaxJsonNesting and syntax errors ("<path>:LINE:COL: ...", 1-based, COL counts characters;
// reported alone), and otherwise for every duplicate key ("<path>: /a/0/b: duplicate key ..."),
// every whole number that a double cannot hold exactly ("<path>: /a = 9007199254740993; ...")
// and a non-object top level. A leading UTF-8 byte order mark is accepted.
[[nodiscard]] JsonDocument parse_json_text(std::string_view text,
                                           const std::string& path_for_messages);

// Compact one-line rendering for messages: strings quoted, numbers in shortest round-trip form,
// non-finite numbers as nan/inf/-inf; anything longer than 60 characters ends in "...".
[[nodiscard]] std::string describe_json_value(const nlohmann::json& v);

// RFC 6901 escaping of one reference token: "~" -> "~0", "/" -> "~1".
[[nodiscard]] std::string escape_pointer_token(std::string_view token);

}  // namespace drivesweep
