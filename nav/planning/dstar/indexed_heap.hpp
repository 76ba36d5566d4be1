// Binary min-heap of grid vertices with two-part lexicographic keys [k1; k2] (D* Lite's priority
// queue U), with O(log n) insert, update (either direction) and removal of any vertex, and O(1)
// membership. Vertices are row-major cell indices in [0, capacity).
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace bipednav::planning {

struct DStarKey {
  double k1 = std::numeric_limits<double>::infinity();
  double k2 = std::numeric_limits<double>::infinity();
  bool operator<(const DStarKey& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
};

class IndexedHeap {
 public:
  void Reset(std::size_t capacity) {
    entries_.clear();
    pos_.assign(capacity, kAbsent);
  }
  bool Empty() const { return entries_.empty(); }
  std::size_t Size() const { return entries_.size(); }
  bool Contains(std::uint32_t v) const { return pos_[v] != kAbsent; }
  /// Smallest key; [inf; inf] when empty.
  DStarKey TopKey() const { return entries_.empty() ? DStarKey{} : entries_.front().key; }
  std::uint32_t Top() const { return entries_.front().v; }
  /// Calls f(vertex, key) for every queued vertex, in heap order.
  template <typename F>
  void ForEach(F&& f) const {
    for (const Entry& e : entries_) f(e.v, e.key);
  }

  void Insert(std::uint32_t v, const DStarKey& key) {
    pos_[v] = static_cast<std::uint32_t>(entries_.size());
    entries_.push_back(Entry{key, v});
    SiftUp(entries_.size() - 1);
  }
  void Update(std::uint32_t v, const DStarKey& key) {
    const std::size_t p = pos_[v];
    const bool up = key < entries_[p].key;
    entries_[p].key = key;
    if (up) {
      SiftUp(p);
    } else {
      SiftDown(p);
    }
  }
  void Remove(std::uint32_t v) {
    const std::size_t p = pos_[v];
    pos_[v] = kAbsent;
    const std::size_t last = entries_.size() - 1;
    if (p != last) {
      const bool up = entries_[last].key < entries_[p].key;
      entries_[p] = entries_[last];
      pos_[entries_[p].v] = static_cast<std::uint32_t>(p);
      entries_.pop_back();
      if (up) {
        SiftUp(p);
      } else {
        SiftDown(p);
      }
    } else {
      entries_.pop_back();
    }
  }

 private:
  static constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();
  struct Entry {
    DStarKey key;
    std::uint32_t v;
  };

  void Place(std::size_t p, const Entry& e) {
    entries_[p] = e;
    pos_[e.v] = static_cast<std::uint32_t>(p);
  }
  void SiftUp(std::size_t p) {
    const Entry e = entries_[p];
    while (p > 0) {
      const std::size_t parent = (p - 1) / 2;
      if (!(e.key < entries_[parent].key)) break;
      Place(p, entries_[parent]);
      p = parent;
    }
    Place(p, e);
  }
  void SiftDown(std::size_t p) {
    const Entry e = entries_[p];
    const std::size_t n = entries_.size();
    while (true) {
      std::size_t child = 2 * p + 1;
      if (child >= n) break;
      if (child + 1 < n && entries_[child + 1].key < entries_[child].key) ++child;
      if (!(entries_[child].key < e.key)) break;
      Place(p, entries_[child]);
      p = child;
    }
    Place(p, e);
  }

  std::vector<Entry> entries_;
  std::vector<std::uint32_t> pos_;
};

}  // namespace bipednav::planning
