#pragma once
// A 4-ary min-heap of grid cells with decrease/increase-key and removal, indexed by a
// flat per-cell position array (no hash maps): push, update, remove and pop are O(log n),
// contains and top O(1). Keys are (k1, k2) pairs compared lexicographically (D* Lite).
// Four children per node (heap4.h).
#include <cstdint>
#include <utility>
#include <vector>

#include "damn_planners/heap4.h"

namespace damn_planners {

struct Key {
  double k1, k2;
  bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  bool operator<=(const Key& o) const { return !(o < *this); }
};

class IndexedHeap {
 public:
  void resize(int cells) {
    pos_.assign(static_cast<std::size_t>(cells), -1);
    heap_.clear();
  }
  void clear() {
    for (const Entry& e : heap_) pos_[static_cast<std::size_t>(e.cell)] = -1;
    heap_.clear();
  }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  bool contains(int cell) const { return pos_[static_cast<std::size_t>(cell)] >= 0; }
  int top() const { return heap_.front().cell; }
  Key topKey() const { return heap_.front().key; }
  // Inserts the cell or changes its key.
  void push(int cell, const Key& key) {
    std::int32_t& p = pos_[static_cast<std::size_t>(cell)];
    if (p >= 0) {
      const Key old = heap_[static_cast<std::size_t>(p)].key;
      heap_[static_cast<std::size_t>(p)].key = key;
      if (key < old) up(static_cast<std::size_t>(p));
      else down(static_cast<std::size_t>(p));
      return;
    }
    p = static_cast<std::int32_t>(heap_.size());
    heap_.push_back({key, cell});
    up(heap_.size() - 1);
  }
  void remove(int cell) {
    std::int32_t& p = pos_[static_cast<std::size_t>(cell)];
    if (p < 0) return;
    const std::size_t i = static_cast<std::size_t>(p);
    p = -1;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    const Key old = heap_[i].key;
    place(i, last);
    if (last.key < old) up(i);
    else down(i);
  }
  void pop() { remove(top()); }
  std::size_t bytes() const { return pos_.capacity() * sizeof(std::int32_t) + heap_.capacity() * sizeof(Entry); }

 private:
  struct Entry {
    Key key;
    int cell;
  };
  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    pos_[static_cast<std::size_t>(e.cell)] = static_cast<std::int32_t>(i);
  }
  void up(std::size_t i) {
    const Entry e = heap_[i];
    heap4::siftUp(heap_, i, e, keyLess, [this](std::size_t j, const Entry& x) { place(j, x); });
  }
  void down(std::size_t i) {
    const Entry e = heap_[i];
    heap4::siftDown(heap_, i, e, keyLess, [this](std::size_t j, const Entry& x) { place(j, x); });
  }
  static bool keyLess(const Entry& a, const Entry& b) { return a.key < b.key; }
  std::vector<Entry> heap_;
  std::vector<std::int32_t> pos_;
};

}  // namespace damn_planners
