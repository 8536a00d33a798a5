#pragma once
// The K best (smallest RankKey) entries offered, ties broken by the smaller grid index, so that
// any split of the offers among threads merges to the same result. Each entry carries a payload:
// none for the sweep (a design is rebuilt from its grid index), the design and its metrics for
// the search (no model evaluation is repeated to list them). Memory: O(K).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "drivesweep/sweep/rank_key.hpp"

namespace drivesweep {

// The ranking order of entries (anything with a key and a grid index): the smaller key first, a
// tie to the smaller index. (By reference: b.index is read only on a tie.)
template <class A, class B>
[[nodiscard]] constexpr bool ranks_before(const A& a, const B& b) noexcept {
  return a.key < b.key || (a.key == b.key && a.index < b.index);
}

struct NoPayload {};

template <class Payload = NoPayload>
struct RankedEntry {
  RankKey key;
  std::uint64_t index = 0;
  [[no_unique_address]] Payload payload{};

  friend bool operator<(const RankedEntry& a, const RankedEntry& b) noexcept {
    return ranks_before(a, b);
  }
};
using RankedIndex = RankedEntry<>;

template <class Payload = NoPayload>
class TopK {
 public:
  using Entry = RankedEntry<Payload>;

  // The heap of payload-free entries (24 bytes each) is reserved at once; entries with a payload
  // take memory only as they are kept, so that a large K costs nothing unless it is filled.
  explicit TopK(std::size_t k) : k_(k) {
    if constexpr (std::is_empty_v<Payload>) heap_.reserve(k);
  }

  // The payload is built from `payload` only when the entry is kept.
  template <class... PayloadArgs>
  void offer(const RankKey& key, std::uint64_t index, PayloadArgs&&... payload) {
    // Most offers in a large sweep lose to the worst kept entry: decide those here, inline.
    if (loses(key, index)) return;
    insert(Entry{key, index, Payload{std::forward<PayloadArgs>(payload)...}});
  }
  void merge(const TopK& other) {
    for (const Entry& e : other.heap_) {
      if (!loses(e.key, e.index)) insert(e);
    }
  }
  // Best first.
  [[nodiscard]] std::vector<Entry> sorted() const {
    std::vector<Entry> out = heap_;
    std::sort(out.begin(), out.end());
    return out;
  }
  [[nodiscard]] std::size_t size() const noexcept { return heap_.size(); }
  // Whether any entry of objective key `objective` loses, whatever its secondary key and index:
  // K entries are kept and the worst of them has a smaller objective key.
  [[nodiscard]] bool excludes_objective(double objective) const noexcept {
    return heap_.size() == k_ && (k_ == 0 || heap_.front().key.objective < objective);
  }

 private:
  // Whether an entry (key, index) does not belong among the K best kept so far.
  [[nodiscard]] bool loses(const RankKey& key, std::uint64_t index) const noexcept {
    return heap_.size() == k_ && (k_ == 0 || !ranks_before(RankedIndex{key, index}, heap_.front()));
  }
  void insert(const Entry& entry);  // when it belongs among the K best

  std::size_t k_;
  std::vector<Entry> heap_;  // max-heap: the worst kept entry on top
};

template <class Payload>
void TopK<Payload>::insert(const Entry& entry) {
  if (heap_.size() < k_) {
    heap_.push_back(entry);
    std::push_heap(heap_.begin(), heap_.end());
  } else {
    std::pop_heap(heap_.begin(), heap_.end());
    heap_.back() = entry;
    std::push_heap(heap_.begin(), heap_.end());
  }
}

// The sweep's instance is compiled once, in top_k.cpp: its offer() stays inline in the workers'
// loops and the rare insert() a call, as when it was not a template.
extern template class TopK<NoPayload>;

}  // namespace drivesweep
