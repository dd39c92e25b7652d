#pragma once
// Large buffers on transparent huge pages, and scratch arrays that are not zeroed first. On the 2-core VM the
// first touch of a fresh 4 KB page is a page fault of about 10-17 us: first-touching 64 MB took 280 ms on 4 KB
// pages and 10 ms on 2 MB pages, against 4 ms to write it once mapped. A one-shot node's outputs and scratch
// are fresh memory, so their faults, not the arithmetic, set its time (the sampler, the fuser, the voxel grid,
// MLS). Header-only: the kit library itself links nothing for it.
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace cellmap::kit {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

// Asks the kernel to back the 2 MB-aligned pages inside [p, p + bytes) with huge pages (a hint: without THP
// nothing changes).
inline void advise_huge(void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  if (bytes < kHugePage) return;
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t lo = (a + kHugePage - 1) & ~(kHugePage - 1), hi = (a + bytes) & ~(kHugePage - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// std::vector::resize for a vector about to be filled: huge pages before its first touch.
template <class V>
void resize_huge(V& v, std::size_t n) {
  v.reserve(n);
  advise_huge(v.data(), n * sizeof(typename V::value_type));
  v.resize(n);
}

// std::vector::reserve for a vector that is growing: the new block is advised before its elements are copied
// in, since reserve() would copy first and fault the block in on 4 KB pages.
template <class V>
void reserve_huge(V& v, std::size_t n) {
  if (n <= v.capacity()) return;
  V grown;
  grown.reserve(n);
  advise_huge(grown.data(), n * sizeof(typename V::value_type));
  grown.assign(v.begin(), v.end());
  v.swap(grown);
}

// A std::vector allocator: from 2 MB, blocks are 2 MB-aligned and advised for huge pages; resize() leaves new
// elements default-initialised (unwritten), so the threads that fill an array are the ones that fault its pages
// in, instead of one thread zeroing it first.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) {
      if (void* p = std::malloc(bytes ? bytes : 1)) return static_cast<T*>(p);
      throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
    advise_huge(p, rounded);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) { ::new (static_cast<void*>(p)) U; }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) { ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const { return false; }
};

template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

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

}  // namespace cellmap::kit
