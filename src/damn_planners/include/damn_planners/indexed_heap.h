#pragma once
// A 4-ary min-heap of grid cells with decrease/increase-key and removal, indexed by a
// flat per-cell position array (no hash maps): push, update, remove and pop are O(log n),
// contains and top O(1). Keys are (k1, k2) pairs compared lexicographically (D* Lite).
// Four children per node (heap4.h).
// It is split in two heaps at a key the user sets (setSplit): keys below it (D* Lite's
// working set: what a replan expands) in a "hot" heap, the rest (the frontier of earlier
// searches, beyond the start: most of the queue) in a "cold" one; the top is the smaller
// of their tops. The working set's sifts then only go as deep as the small hot heap.
// It remembers every cell it has held since the last forget(): a planner whose per-cell
// state leaves its default only in cells it queues resets that state in O(cells queued),
// not O(grid) (DStarLite::reset()).
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "damn_planners/heap4.h"
#include "damn_planners/pod_array.h"

namespace damn_planners {

struct Key {
  double k1, k2;
  bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  bool operator<=(const Key& o) const { return !(o < *this); }
};

class IndexedHeap {
 public:
  void resize(int cells) {
    pos_.assign(static_cast<std::size_t>(cells), kFresh);
    hot_.clear();
    cold_.clear();
    used_.clear();
  }
  // Room for `cells` more cells (ids resize-size .. +cells - 1), not queued: a planner whose
  // cell ids are tile addresses grows it by a tile when it allocates one.
  void grow(int cells) { pos_.resize(pos_.size() + static_cast<std::size_t>(cells), kFresh); }
  // Empties the heap and calls f(cell) once for every cell it held since the last forget().
  template <class F>
  void forget(F&& f) {
    for (const int c : used_) {
      pos_[static_cast<std::size_t>(c)] = kFresh;
      f(c);
    }
    used_.clear();
    hot_.clear();
    cold_.clear();
  }
  bool empty() const { return hot_.empty() && cold_.empty(); }
  std::size_t size() const { return hot_.size() + cold_.size(); }
  // Cells held since the last forget().
  std::size_t used() const { return used_.size(); }
  bool contains(int cell) const { return queued(pos_[static_cast<std::size_t>(cell)]); }
  int top() const { return minHeap().front().cell; }
  Key topKey() const { return minHeap().front().key; }
  // Keys below `split` go to the hot heap from now on (any split is correct).
  void setSplit(const Key& split) { split_ = split; }
  // Inserts the cell or changes its key (an unchanged key: nothing to do).
  void push(int cell, const Key& key) {
    const std::int32_t p = pos_[static_cast<std::size_t>(cell)];
    if (!queued(p)) {
      if (p == kFresh) used_.push_back(cell);
      insert(cell, key);
    } else if ((p >= 0) != (key < split_)) {  // crosses the split
      move(cell, p, key);
    } else if (p >= 0) {
      update<false>(static_cast<std::size_t>(p), key);
    } else {
      update<true>(coldIndex(p), key);
    }
  }
  void remove(int cell) {
    const std::int32_t p = pos_[static_cast<std::size_t>(cell)];
    if (queued(p)) removeAt(p);
  }
  void pop() { remove(top()); }
  std::size_t bytes() const {
    return pos_.bytes() + used_.capacity() * sizeof(std::int32_t) +
           (hot_.capacity() + cold_.capacity()) * sizeof(Entry);
  }

 private:
  struct Entry {
    Key key;
    int cell;
  };
  // pos_: i >= 0 at hot_[i], -2 - i at cold_[i], kNone (-1) not queued, kFresh not queued
  // since the last forget() (not in used_).
  static constexpr std::int32_t kNone = -1, kFresh = std::numeric_limits<std::int32_t>::min();
  static bool queued(std::int32_t p) { return p != kNone && p != kFresh; }
  static std::size_t coldIndex(std::int32_t p) { return static_cast<std::size_t>(-2 - p); }
  const std::vector<Entry>& minHeap() const {
    if (hot_.empty()) return cold_;
    if (cold_.empty()) return hot_;
    return cold_.front().key < hot_.front().key ? cold_ : hot_;
  }
  template <bool Cold>
  std::vector<Entry>& heap() {
    return Cold ? cold_ : hot_;
  }
  template <bool Cold>
  void place(std::size_t i, const Entry& e) {
    heap<Cold>()[i] = e;
    pos_[static_cast<std::size_t>(e.cell)] = Cold ? -2 - static_cast<std::int32_t>(i) : static_cast<std::int32_t>(i);
  }
  template <bool Cold>
  void up(std::size_t i, Entry e) {  // e by value: it may be an element that the sift moves
    heap4::siftUp(heap<Cold>(), i, e, keyLess, [this](std::size_t j, const Entry& x) { place<Cold>(j, x); });
  }
  template <bool Cold>
  void down(std::size_t i, Entry e) {
    heap4::siftDown(heap<Cold>(), i, e, keyLess, [this](std::size_t j, const Entry& x) { place<Cold>(j, x); });
  }
  // To the other heap: rare, kept out of line so that push() stays small.
  __attribute__((noinline)) void move(int cell, std::int32_t p, const Key& key) {
    removeAt(p);
    insert(cell, key);
  }
  void insert(int cell, const Key& key) {
    if (key < split_)
      insertInto<false>(cell, key);
    else
      insertInto<true>(cell, key);
  }
  template <bool Cold>
  void insertInto(int cell, const Key& key) {
    std::vector<Entry>& h = heap<Cold>();
    h.push_back({key, cell});
    up<Cold>(h.size() - 1, h.back());
  }
  template <bool Cold>
  void update(std::size_t i, const Key& key) {
    Entry& e = heap<Cold>()[i];
    if (key < e.key) {
      e.key = key;
      up<Cold>(i, e);
    } else if (e.key < key) {
      e.key = key;
      down<Cold>(i, e);
    }
  }
  // Fills slot i, whose entry has left, with e.
  template <bool Cold>
  void refill(std::size_t i, const Entry& e) {
    const Key old = heap<Cold>()[i].key;
    if (e.key < old)
      up<Cold>(i, e);
    else
      down<Cold>(i, e);
  }
  void removeAt(std::int32_t p) {
    if (p >= 0)
      removeAt<false>(static_cast<std::size_t>(p));
    else
      removeAt<true>(coldIndex(p));
  }
  template <bool Cold>
  void removeAt(std::size_t i) {
    std::vector<Entry>& h = heap<Cold>();
    pos_[static_cast<std::size_t>(h[i].cell)] = kNone;
    const Entry last = h.back();
    h.pop_back();
    if (i < h.size()) refill<Cold>(i, last);
  }
  static bool keyLess(const Entry& a, const Entry& b) { return a.key < b.key; }
  std::vector<Entry> hot_, cold_;
  PodArray<std::int32_t> pos_;
  std::vector<int> used_;
  Key split_{0.0, 0.0};
};

}  // namespace damn_planners
