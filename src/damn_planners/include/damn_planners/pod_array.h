#pragma once
// PodArray: a growable array of trivially copyable values in its own anonymous memory
// mapping, for per-tile pools that grow a tile at a time while a search runs (DStarLite,
// IndexedHeap). Growing never copies the values: the kernel moves the pages (mremap), and
// reserved capacity is address space only until written. A std::vector copied its whole
// pool at every doubling: a first plan on an unknown map took 2x as long.
// Linux (mremap). Plain C++, no ROS types.
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <new>
#include <type_traits>

namespace damn_planners {

template <class T>
class PodArray {
  static_assert(std::is_trivially_copyable<T>::value, "PodArray holds trivially copyable values");

 public:
  PodArray() = default;
  PodArray(const PodArray& o) { *this = o; }
  PodArray& operator=(const PodArray& o) {
    if (this != &o) {
      n_ = 0;
      reserve(o.n_);
      if (o.n_ > 0) std::memcpy(p_, o.p_, o.n_ * sizeof(T));
      n_ = o.n_;
    }
    return *this;
  }
  ~PodArray() {
    if (p_) munmap(p_, mapped_);
  }

  std::size_t size() const { return n_; }
  T* data() { return p_; }
  const T* data() const { return p_; }
  T& operator[](std::size_t i) { return p_[i]; }
  const T& operator[](std::size_t i) const { return p_[i]; }
  // n copies of v.
  void assign(std::size_t n, const T& v) {
    n_ = 0;
    resize(n, v);
  }
  // To n values, new ones set to v.
  void resize(std::size_t n, const T& v) {
    if (n > cap_) reserve(std::max(n, 2 * cap_));
    std::fill(p_ + n_, p_ + std::max(n, n_), v);
    n_ = n;
  }
  // Bytes of memory in use (the values, whole pages; reserved capacity is not memory).
  std::size_t bytes() const { return pageRound(n_ * sizeof(T)); }

 private:
  static std::size_t pageRound(std::size_t b) {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    return (b + page - 1) / page * page;
  }
  void reserve(std::size_t n) {
    if (n <= cap_) return;
    const std::size_t bytes = pageRound(n * sizeof(T));
    void* p = p_ ? mremap(p_, mapped_, bytes, MREMAP_MAYMOVE)
                 : mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    p_ = static_cast<T*>(p);
    mapped_ = bytes;
    cap_ = bytes / sizeof(T);
  }
  T* p_ = nullptr;
  std::size_t n_ = 0, cap_ = 0, mapped_ = 0;  // values, room for values, the mapping's bytes
};

}  // namespace damn_planners
