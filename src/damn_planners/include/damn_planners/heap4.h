#pragma once
// Sift-up and sift-down of a 4-ary min-heap kept in a std::vector, shared by IndexedHeap
// (D* Lite) and AStar's lazy-deletion heap. Four children per node: half the depth of a
// binary heap, and a node's children are adjacent in memory. `less(a, b)` orders entries;
// `place(i, e)` stores entry e at index i (a heap that tracks positions updates them there).
#include <cstddef>
#include <vector>

namespace damn_planners {
namespace heap4 {

// Moves e (to be stored at i) up towards the root.
template <class E, class Less, class Place>
inline void siftUp(std::vector<E>& h, std::size_t i, const E& e, Less less, Place place) {
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!less(e, h[parent])) break;
    place(i, h[parent]);
    i = parent;
  }
  place(i, e);
}

// Moves e (to be stored at i) down towards the leaves.
template <class E, class Less, class Place>
inline void siftDown(std::vector<E>& h, std::size_t i, const E& e, Less less, Place place) {
  const std::size_t n = h.size();
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t c = first;
    const std::size_t last = first + 4 < n ? first + 4 : n;
    for (std::size_t k = first + 1; k < last; ++k)
      if (less(h[k], h[c])) c = k;
    if (!less(h[c], e)) break;
    place(i, h[c]);
    i = c;
  }
  place(i, e);
}

}  // namespace heap4
}  // namespace damn_planners
