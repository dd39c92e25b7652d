#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include <omp.h>

namespace cellmap::filters {

// Stable LSD radix sort of keys (with a payload moved alongside) over their low `bits` bits, 11 bits a pass.
// Chosen over std::sort because a voxel or cell key uses few bits: two or three linear passes beat n log n,
// and the passes split evenly over threads.
template <class Key, class Val>
void radix_sort(std::vector<Key>& keys, std::vector<Val>& vals, int bits, int threads) {
  constexpr int kDigit = 11;
  constexpr std::size_t kBuckets = std::size_t(1) << kDigit;
  const std::size_t n = keys.size();
  if (n < 2 || bits <= 0) return;
  threads = std::max(1, std::min<int>(threads, static_cast<int>(n / 65536) + 1));
  std::vector<Key> k2(n);
  std::vector<Val> v2(n);
  std::vector<std::size_t> hist(kBuckets * threads);
  for (int shift = 0; shift < bits; shift += kDigit) {
    std::fill(hist.begin(), hist.end(), 0);
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      const std::size_t lo = n * t / threads, hi = n * (t + 1) / threads;
      std::size_t* h = &hist[kBuckets * t];
      for (std::size_t i = lo; i < hi; ++i) ++h[(keys[i] >> shift) & (kBuckets - 1)];
#pragma omp barrier
#pragma omp single
      {
        std::size_t sum = 0;
        for (std::size_t b = 0; b < kBuckets; ++b)
          for (int u = 0; u < threads; ++u) {
            const std::size_t c = hist[kBuckets * u + b];
            hist[kBuckets * u + b] = sum;
            sum += c;
          }
      }
      for (std::size_t i = lo; i < hi; ++i) {
        const std::size_t pos = h[(keys[i] >> shift) & (kBuckets - 1)]++;
        k2[pos] = keys[i];
        v2[pos] = vals[i];
      }
    }
    keys.swap(k2);
    vals.swap(v2);
  }
}

inline int bits_for(unsigned __int128 count) {
  int b = 0;
  while (b < 128 && (static_cast<unsigned __int128>(1) << b) < count) ++b;
  return b;
}

}  // namespace cellmap::filters
