#pragma once
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

#include <sys/mman.h>

namespace cellmap::filters {

// From this size on, memory is advised onto transparent huge pages. The first touch of a fresh 4 KB page is a
// page fault, and on the 2-core VM these figures come from one costs about 17 us: first-touching 64 MB took
// 280 ms on 4 KB pages and 10 ms on 2 MB pages, against 4 ms to write it once it is mapped. A filter's scratch
// arrays are fresh memory in a one-shot run, so their faults, not the arithmetic, set the time.
constexpr std::size_t kHugePage = std::size_t(2) << 20;

// Asks the kernel to back the 2 MB-aligned pages inside [p, p + bytes) with huge pages (a hint: without THP
// nothing changes).
inline void advise_huge(void* p, std::size_t bytes) {
  if (bytes < kHugePage) return;
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t lo = (a + kHugePage - 1) & ~(kHugePage - 1), hi = (a + bytes) & ~(kHugePage - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
}

// std::vector::resize for a vector about to be filled: huge pages before its first touch.
template <class V>
void resize_huge(V& v, std::size_t n) {
  v.reserve(n);
  advise_huge(v.data(), n * sizeof(typename V::value_type));
  v.resize(n);
}

// An uninitialised array of T (plain data: integers, or fixed-size Eigen vectors, whose default constructor does
// nothing), for scratch space every element of which is written before it is read (std::vector would zero it
// first, one more pass over fresh memory).
template <class T>
class Scratch {
  static_assert(std::is_trivially_destructible_v<T>);

 public:
  Scratch() = default;
  explicit Scratch(std::size_t n) : n_(n) {
    const std::size_t bytes = std::max<std::size_t>(n * sizeof(T), 1);
    void* p = nullptr;
    // From 1 MB the rounding up to whole huge pages costs at most as much again in address space, and a page
    // never touched is never backed.
    if (bytes >= kHugePage / 2) {
      p = std::aligned_alloc(kHugePage, (bytes + kHugePage - 1) & ~(kHugePage - 1));
      if (p) advise_huge(p, (bytes + kHugePage - 1) & ~(kHugePage - 1));
    } else {
      p = std::malloc(bytes);
    }
    if (!p) throw std::bad_alloc();
    p_.reset(static_cast<T*>(p));
  }
  T* data() { return p_.get(); }
  const T* data() const { return p_.get(); }
  T& operator[](std::size_t i) { return p_[i]; }
  const T& operator[](std::size_t i) const { return p_[i]; }
  std::size_t size() const { return n_; }
  const T* begin() const { return p_.get(); }
  const T* end() const { return p_.get() + n_; }
  void swap(Scratch& o) noexcept {
    p_.swap(o.p_);
    std::swap(n_, o.n_);
  }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T[], Free> p_;
  std::size_t n_ = 0;
};

}  // namespace cellmap::filters
