#pragma once
// "Did you mean" suggestions for misspelt keys and names.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace drivesweep {

// The candidate closest to `word` by optimal-string-alignment distance (Damerau-Levenshtein
// with adjacent transpositions counting 1; ASCII case-insensitive), if that distance is
// <= max(2, word.size() / 3). Ties go to the earliest candidate; nullopt if none qualifies.
// The returned view points into `candidates`' strings.
[[nodiscard]] std::optional<std::string_view> closest_match(
    std::string_view word, std::span<const std::string_view> candidates);

// "; did you mean \"X\"?" for the closest_match X, or "" when there is none.
[[nodiscard]] std::string did_you_mean(std::string_view word,
                                       std::span<const std::string_view> candidates);

}  // namespace drivesweep
