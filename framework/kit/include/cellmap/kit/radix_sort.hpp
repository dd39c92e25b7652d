#pragma once
// Shared by the filters (voxel grid, cell grid) and the depth fuser's voxel reduction. Header-only.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "cellmap/kit/huge_pages.hpp"

namespace cellmap::kit {

// Item types for radix_sort_made: a key of at most 32 bits and a 32-bit point index packed in one word (the key
// above, so a pass moves 8 B per point with one write instead of two), or a wider key beside its index.
struct PackedItem {
  using Item = std::uint64_t;
  static std::uint64_t make(std::uint64_t key, std::uint32_t index) { return key << 32 | index; }
  static std::uint64_t key(std::uint64_t item) { return item >> 32; }
  static std::uint32_t index(std::uint64_t item) { return static_cast<std::uint32_t>(item); }
};
struct WideItem {
  using Item = WideItem;
  std::uint64_t k;
  std::uint32_t i;
  static WideItem make(std::uint64_t key, std::uint32_t index) { return {key, index}; }
  static std::uint64_t key(const WideItem& item) { return item.k; }
  static std::uint32_t index(const WideItem& item) { return item.i; }
};

// Stable LSD radix sort of the n items make(i), i = 0..n-1, by the low `bits` bits of Traits::key(item): equal keys
// keep index order. Chosen over std::sort because a voxel or cell key uses few bits: the digit width is chosen
// from them (26 bits, a 1 cm grid over a 5 x 4 x 2.6 m room, are two passes of 13 bits, not three of 11), and the
// passes split evenly over threads. Each thread counts the next pass's digits while it scatters, per chunk the
// item lands in, so a pass is one read and one write of the items and one barrier (on a loaded machine every
// barrier can wait for a descheduled thread). Returns the sorted items, in `a` or `b` (both are sized n here unless
// they already hold n: a caller sorting batch after batch keeps them, and fresh memory's page faults, across).
template <class Traits, class Item, class Make>
const Item* radix_sort_made(std::size_t n, int bits, int threads, const Make& make, kit::Scratch<Item>& a,
                            kit::Scratch<Item>& b) {
  constexpr int kMaxDigit = 13;
  if (a.size() < n) a = kit::Scratch<Item>(n);
  threads = std::max(1, std::min<int>(threads, static_cast<int>(n / 65536) + 1));
  const int passes = bits <= 0 || n < 2 ? 0 : (bits + kMaxDigit - 1) / kMaxDigit;
  if (passes == 0) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = make(i);
    return a.data();
  }
  if (b.size() < n) b = kit::Scratch<Item>(n);
  const int digit = (bits + passes - 1) / passes;
  const std::size_t buckets = std::size_t(1) << digit, mask = buckets - 1;
  const auto T = static_cast<std::size_t>(threads);
  // count[parity][s][u][k]: items thread s put into chunk u whose digit of the coming pass is k.
  std::vector<std::uint32_t> count(2 * T * T * buckets, 0);
  const auto cnt = [&](int parity, std::size_t s, std::size_t u) { return &count[((parity * T + s) * T + u) * buckets]; };
  std::vector<std::size_t> bound(T + 1);
  for (std::size_t u = 0; u <= T; ++u) bound[u] = n * u / T;
  const Item* result = nullptr;
  // The passes split the items by thread number and meet at barriers, so they need the whole team they asked
  // for; OpenMP may give fewer threads (OMP_THREAD_LIMIT, OMP_DYNAMIC, nesting), and then one thread sorts.
  bool whole_team = true;
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    whole_team = omp_get_num_threads() == threads;
    if (whole_team) {
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t lo = bound[t], hi = bound[t + 1];
      Item* src = a.data();
      Item* dst = b.data();
      {
        std::uint32_t* h = cnt(0, t, t);
        for (std::size_t i = lo; i < hi; ++i) {
          const Item it = make(i);
          src[i] = it;
          ++h[Traits::key(it) & mask];
        }
      }
      std::vector<std::uint32_t> off(buckets);
      for (int p = 0; p < passes; ++p) {
        const int shift = p * digit, par = p & 1;
        const bool more = p + 1 < passes;
#pragma omp barrier
        // This thread's first position per digit: all items of smaller digits, then those of its own digit in the
        // chunks before its own.
        std::uint32_t sum = 0;
        for (std::size_t k = 0; k < buckets; ++k)
          for (std::size_t u = 0; u < T; ++u) {
            if (u == t) off[k] = sum;
            for (std::size_t s2 = 0; s2 < T; ++s2) sum += cnt(par, s2, u)[k];
          }
        if (more) std::fill(cnt(par ^ 1, t, 0), cnt(par ^ 1, t, 0) + T * buckets, 0);
        std::uint32_t* next = cnt(par ^ 1, t, 0);
        for (std::size_t i = lo; i < hi; ++i) {
          const Item it = src[i];
          const std::size_t pos = off[(Traits::key(it) >> shift) & mask]++;
          dst[pos] = it;
          if (more) {
            std::size_t u = 0;
            while (u + 1 < T && pos >= bound[u + 1]) ++u;
            ++next[u * buckets + ((Traits::key(it) >> (shift + digit)) & mask)];
          }
        }
        std::swap(src, dst);
      }
#pragma omp barrier
      if (t == 0) result = src;
    }
  }
  if (!whole_team) return radix_sort_made<Traits>(n, bits, 1, make, a, b);
  return result;
}

inline int bits_for(unsigned __int128 count) {
  int b = 0;
  while (b < 128 && (static_cast<unsigned __int128>(1) << b) < count) ++b;
  return b;
}

}  // namespace cellmap::kit
