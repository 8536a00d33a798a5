// Tests of TopK: it keeps the K smallest entries by (key, index), and merging the TopKs of any
// split of the offers gives what one pass over all of them gives; with a payload (the search's
// design and metrics) each kept entry carries the payload it was offered with. Expected results
// come from sorting every offer here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {
namespace {

struct Offer {
  double key;
  std::uint64_t index;
};

// The k best offers by (key, then index), computed by sorting all of them.
std::vector<Offer> expected_best(std::vector<Offer> offers, std::size_t k) {
  std::sort(offers.begin(), offers.end(), [](const Offer& a, const Offer& b) {
    if (a.key != b.key) return a.key < b.key;
    return a.index < b.index;
  });
  if (offers.size() > k) offers.resize(k);
  return offers;
}

::testing::AssertionResult same_entries(const std::vector<RankedIndex>& got,
                                        const std::vector<Offer>& want) {
  if (got.size() != want.size()) {
    return ::testing::AssertionFailure() << "size " << got.size() << ", want " << want.size();
  }
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (got[i].key != want[i].key || got[i].index != want[i].index) {
      return ::testing::AssertionFailure()
             << "entry " << i << ": got (" << got[i].key.objective << "/" << got[i].key.secondary
             << ", " << got[i].index << "), want (" << want[i].key << ", " << want[i].index << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// Offers with grid indices 0..n-1 in a shuffled order and keys drawn from few values, so that
// most keys are tied and only the index decides.
std::vector<Offer> tied_offers(std::size_t n, unsigned distinct_keys, std::mt19937_64& rng) {
  std::vector<Offer> offers;
  std::uniform_int_distribution<unsigned> key(0, distinct_keys - 1);
  for (std::size_t i = 0; i < n; ++i) {
    offers.push_back({0.25 * static_cast<double>(key(rng)) - 1.0, static_cast<std::uint64_t>(i)});
  }
  std::shuffle(offers.begin(), offers.end(), rng);
  return offers;
}

TEST(TopK, KeepsTheKSmallestKeysBestFirst) {
  TopK top(3);
  const std::vector<Offer> offers{{5.0, 0}, {1.5, 1}, {9.0, 2}, {-2.0, 3}, {1.0, 4}, {7.0, 5}};
  for (const Offer& o : offers) top.offer(o.key, o.index);
  EXPECT_EQ(top.size(), 3u);
  EXPECT_TRUE(same_entries(top.sorted(), {{-2.0, 3}, {1.0, 4}, {1.5, 1}}));
}

TEST(TopK, TiesAreBrokenByTheSmallerIndexWhateverTheOfferOrder) {
  TopK top(3);
  for (std::uint64_t index : {9u, 4u, 7u, 2u, 8u, 5u}) top.offer(1.0, index);
  EXPECT_TRUE(same_entries(top.sorted(), {{1.0, 2}, {1.0, 4}, {1.0, 5}}));
}

TEST(TopK, KeepsTheKSmallestByKeyThenIndexForRandomOffers) {
  std::mt19937_64 rng(20240611);
  for (std::size_t k : {1u, 2u, 7u, 50u}) {
    const std::vector<Offer> offers = tied_offers(500, 6, rng);
    TopK top(k);
    for (const Offer& o : offers) top.offer(o.key, o.index);
    EXPECT_TRUE(same_entries(top.sorted(), expected_best(offers, k))) << "k = " << k;
  }
}

TEST(TopK, MergeOfAnySplitEqualsOneSinglePass) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 300)(rng);
    const std::size_t k = std::uniform_int_distribution<std::size_t>(1, 40)(rng);
    const std::size_t parts = std::uniform_int_distribution<std::size_t>(1, 9)(rng);
    const std::vector<Offer> offers = tied_offers(n, 5, rng);

    TopK single(k);
    for (const Offer& o : offers) single.offer(o.key, o.index);

    // Each offer goes to a random part; the parts are merged in a random order.
    std::vector<TopK<>> split(parts, TopK<>(k));
    std::uniform_int_distribution<std::size_t> which(0, parts - 1);
    for (const Offer& o : offers) split[which(rng)].offer(o.key, o.index);
    std::vector<std::size_t> order(parts);
    for (std::size_t i = 0; i < parts; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    TopK merged(k);
    for (std::size_t i : order) merged.merge(split[i]);

    const std::vector<Offer> want = expected_best(offers, k);
    EXPECT_TRUE(same_entries(single.sorted(), want)) << "trial " << trial;
    EXPECT_TRUE(same_entries(merged.sorted(), want)) << "trial " << trial;
  }
}

TEST(TopK, MergeIntoANonEmptyTopKKeepsTheBestOfBoth) {
  TopK a(3);
  TopK b(3);
  for (const Offer& o : std::vector<Offer>{{2.0, 10}, {4.0, 11}, {6.0, 12}})
    a.offer(o.key, o.index);
  for (const Offer& o : std::vector<Offer>{{1.0, 20}, {4.0, 3}, {8.0, 21}}) b.offer(o.key, o.index);
  a.merge(b);
  EXPECT_TRUE(same_entries(a.sorted(), {{1.0, 20}, {2.0, 10}, {4.0, 3}}));
  EXPECT_TRUE(same_entries(b.sorted(), {{1.0, 20}, {4.0, 3}, {8.0, 21}}));  // unchanged
}

TEST(TopK, KLargerThanTheNumberOfferedKeepsEveryOfferSorted) {
  TopK top(100);
  const std::vector<Offer> offers{{3.0, 4}, {-1.0, 9}, {3.0, 1}, {0.5, 2}};
  for (const Offer& o : offers) top.offer(o.key, o.index);
  EXPECT_EQ(top.size(), 4u);
  EXPECT_TRUE(same_entries(top.sorted(), {{-1.0, 9}, {0.5, 2}, {3.0, 1}, {3.0, 4}}));
}

TEST(TopK, NothingOfferedGivesAnEmptyResult) {
  const TopK top(5);
  EXPECT_EQ(top.size(), 0u);
  EXPECT_TRUE(top.sorted().empty());
}

TEST(TopK, KOfOneKeepsTheMinimumWithTheSmallestIndex) {
  TopK top(1);
  top.offer(2.0, 0);
  top.offer(1.0, 6);
  top.offer(1.0, 9);
  top.offer(3.0, 1);
  top.offer(1.0, 4);
  EXPECT_EQ(top.size(), 1u);
  EXPECT_TRUE(same_entries(top.sorted(), {{1.0, 4}}));
}

TEST(TopK, KOfOneMergesToTheOverallMinimum) {
  TopK a(1);
  TopK b(1);
  a.offer(1.0, 8);
  b.offer(1.0, 3);
  b.offer(5.0, 0);
  TopK merged(1);
  merged.merge(a);
  merged.merge(b);
  EXPECT_TRUE(same_entries(merged.sorted(), {{1.0, 3}}));
}

TEST(TopK, RankedIndexOrdersByKeyThenIndex) {
  EXPECT_TRUE((RankedIndex{1.0, 9} < RankedIndex{2.0, 0}));
  EXPECT_TRUE((RankedIndex{1.0, 2} < RankedIndex{1.0, 3}));
  EXPECT_FALSE((RankedIndex{1.0, 3} < RankedIndex{1.0, 3}));
  EXPECT_FALSE((RankedIndex{2.0, 0} < RankedIndex{1.0, 9}));
}

// A payload as the search's: built from the offer's arguments, kept with its entry.
struct Label {
  std::string text;
  std::uint64_t offered_index = 0;
};

std::string label_of(std::uint64_t index) { return "design " + std::to_string(index); }

TEST(TopK, APayloadTravelsWithItsEntryAndRanksAsWithoutOne) {
  std::mt19937_64 rng(11);
  for (std::size_t k : {1u, 3u, 20u}) {
    const std::vector<Offer> offers = tied_offers(200, 4, rng);
    TopK<> plain(k);
    TopK<Label> labelled(k);
    for (const Offer& o : offers) {
      plain.offer(o.key, o.index);
      labelled.offer(o.key, o.index, label_of(o.index), o.index);
    }
    const std::vector<Offer> want = expected_best(offers, k);
    EXPECT_TRUE(same_entries(plain.sorted(), want)) << "k = " << k;
    const auto got = labelled.sorted();
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].key, want[i].key) << i;
      EXPECT_EQ(got[i].index, want[i].index) << i;
      EXPECT_EQ(got[i].payload.text, label_of(want[i].index)) << i;
      EXPECT_EQ(got[i].payload.offered_index, want[i].index) << i;
    }
  }
}

TEST(TopK, MergingKeepsEachPayloadWithItsEntry) {
  TopK<Label> a(2);
  TopK<Label> b(2);
  a.offer(2.0, 10, "a10", 10u);
  a.offer(4.0, 11, "a11", 11u);
  b.offer(1.0, 20, "b20", 20u);
  b.offer(4.0, 3, "b3", 3u);
  a.merge(b);
  const auto got = a.sorted();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].payload.text, "b20");
  EXPECT_EQ(got[1].payload.text, "a10");
}

// Counts the payloads built: an offer that loses to the worst kept entry builds none.
struct Counted {
  explicit Counted(int& built) { ++built; }
};

TEST(TopK, AnOfferThatIsNotKeptBuildsNoPayload) {
  int built = 0;
  TopK<Counted> top(2);
  for (std::uint64_t i = 0; i < 100; ++i) top.offer(static_cast<double>(i), i, built);
  EXPECT_EQ(built, 2);  // keys 0 and 1; every later offer is worse
  top.offer(0.5, 200, built);
  EXPECT_EQ(built, 3);
  TopK<Counted> none(0);
  none.offer(0.0, 0, built);
  EXPECT_EQ(built, 3);
}

TEST(TopK, AnEntryWithoutAPayloadTakesNoMoreRoomThanItsKeyAndIndex) {
  EXPECT_EQ(sizeof(RankedIndex), sizeof(RankKey) + sizeof(std::uint64_t));
  EXPECT_EQ(sizeof(RankKey), 2 * sizeof(double));
}

}  // namespace
}  // namespace drivesweep
