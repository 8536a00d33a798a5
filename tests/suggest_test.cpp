#include "drivesweep/io/suggest.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string_view>

namespace drivesweep {
namespace {

using namespace std::string_view_literals;

constexpr std::array kKeys{"wheel_speed_match"sv, "ride_height"sv, "limits"sv};

TEST(Suggest, FindsTypo) {
  EXPECT_EQ(closest_match("ride_hieght", kKeys), "ride_height");
  EXPECT_EQ(closest_match("wheel_sped_match", kKeys), "wheel_speed_match");
}

TEST(Suggest, NothingCloseGivesNullopt) {
  EXPECT_EQ(closest_match("objective", kKeys), std::nullopt);
  EXPECT_EQ(closest_match("anything", std::span<const std::string_view>{}), std::nullopt);
}

TEST(Suggest, IsCaseInsensitive) {
  EXPECT_EQ(closest_match("RIDE_HEIGHT", kKeys), "ride_height");
  EXPECT_EQ(closest_match("Limtis", kKeys), "limits");
}

TEST(Suggest, TranspositionCountsAsOne) {
  // Two swaps: OSA distance 2 (qualifies), plain Levenshtein 4 (would not).
  constexpr std::array one{"abdc"sv};
  EXPECT_EQ(closest_match("bacd", one), "abdc");
  // Levenshtein would tie these at 2 and pick the first; OSA makes the swap the closer one.
  constexpr std::array two{"gear_rates"sv, "gear_ratio"sv};
  EXPECT_EQ(closest_match("gear_ratoi", two), "gear_ratio");
}

TEST(Suggest, TiesGoToFirstCandidate) {
  constexpr std::array bat_first{"bat"sv, "cut"sv};
  constexpr std::array cut_first{"cut"sv, "bat"sv};
  EXPECT_EQ(closest_match("cat", bat_first), "bat");
  EXPECT_EQ(closest_match("cat", cut_first), "cut");
}

TEST(Suggest, ThresholdGrowsWithWordLength) {
  // 12 characters: up to 4 edits allowed.
  constexpr std::array four{"abcdefghWXYZ"sv};
  constexpr std::array five{"abcdefgVWXYZ"sv};
  EXPECT_EQ(closest_match("abcdefghijkl", four), "abcdefghWXYZ");
  EXPECT_EQ(closest_match("abcdefghijkl", five), std::nullopt);
  // Short words still allow 2 edits, not 3.
  constexpr std::array short_candidates{"xyz"sv};
  EXPECT_EQ(closest_match("xya", short_candidates), "xyz");
  EXPECT_EQ(closest_match("abc", short_candidates), std::nullopt);
}

TEST(Suggest, DidYouMeanFormatsSuffix) {
  EXPECT_EQ(did_you_mean("ride_hieght", kKeys), "; did you mean \"ride_height\"?");
  EXPECT_EQ(did_you_mean("objective", kKeys), "");
}

}  // namespace
}  // namespace drivesweep
