#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "cellmap/kit/huge_pages.hpp"
#include "cellmap/phases.hpp"
#include "cellmap/sdk.hpp"

namespace cellmap::filters {

// The voxel grid's common case, centroids of points alone with every voxel kept, without sorting the points.
// One counting pass and one stable scatter put the points into buckets of equal high key bits (a slab of
// voxel rows); each bucket is then reduced in cache: its points are summed into a dense table indexed by the
// low key bits, and a bitmap of the table's used entries, read in order, emits the centroids in key order.
// Against the full radix sort this moves the points' indices once instead of three times and needs one
// scratch array, not two, whose first touch on this VM costs about as much as the sort itself.
// The sums run over each voxel's points in input order, as the sorted path's do, so both give the same bits.
constexpr int kVoxelLowBits = 13;   // table of 8192 entries of 32 B: 256 KB, inside a 1 MB L2
constexpr int kVoxelHighBits = 16;  // at most 65536 buckets (256 KB of counts per thread)

inline bool voxel_buckets_apply(int bits) { return bits <= kVoxelLowBits + kVoxelHighBits; }

// key(i): point i's linear voxel key, below 2^bits. Returns the centroids in key order; `voxels` their count.
template <class KeyOf>
PointCloud voxel_centroids_by_buckets(const PointCloud& in, int threads, int bits, const KeyOf& key,
                                      std::size_t& voxels, Phases* phases) {
  const std::size_t n = in.size();
  const int low = std::min(bits, kVoxelLowBits);
  const std::size_t buckets = std::size_t(1) << (bits - low), entries = std::size_t(1) << low;
  const std::uint64_t low_mask = entries - 1;
  const auto T = static_cast<std::size_t>(threads);
  std::vector<std::size_t> slice(T + 1);
  for (std::size_t t = 0; t <= T; ++t) slice[t] = n * t / T;
  // count[t * buckets + h]: the points of slice t in bucket h; then where the first of them goes.
  std::vector<std::uint32_t> count(T * buckets, 0);
  kit::Scratch<std::uint64_t> items(n);
  std::vector<std::size_t> first(buckets + 1, 0), cut(T + 1, 0), kept(T + 1, 0);
  // Each step is a loop over the T slices, not a region that assumes a team of T threads: OpenMP may give fewer
  // (OMP_THREAD_LIMIT, OMP_DYNAMIC, nesting), and then a slice would be left out while the later steps read it.
  const auto slices = static_cast<long>(T);
  begin_phase(phases, "keys");
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (long t = 0; t < slices; ++t) {
    std::uint32_t* c = &count[t * buckets];
    for (std::size_t i = slice[t]; i < slice[t + 1]; ++i) ++c[key(i) >> low];
  }
  std::size_t at = 0;
  for (std::size_t h = 0; h < buckets; ++h) {
    first[h] = at;
    for (std::size_t s = 0; s < T; ++s) {
      const std::size_t m = count[s * buckets + h];
      count[s * buckets + h] = static_cast<std::uint32_t>(at);
      at += m;
    }
  }
  first[buckets] = at;
  // Each slice reduces whole buckets, about n / T items of them.
  for (std::size_t s = 1, h = 0; s < T; ++s) {
    while (h < buckets && first[h] < n * s / T) ++h;
    cut[s] = h;
  }
  cut[T] = buckets;
  begin_phase(phases, "scatter");
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (long t = 0; t < slices; ++t) {
    std::uint32_t* c = &count[t * buckets];
    for (std::size_t i = slice[t]; i < slice[t + 1]; ++i) {
      const std::uint64_t k = key(i);
      items[c[k >> low]++] = (k & low_mask) << 32 | i;
    }
  }
  begin_phase(phases, "groups");
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (long t = 0; t < slices; ++t) {
    std::vector<std::uint64_t> used(entries / 64 + 1, 0);
    std::size_t distinct = 0;
    for (std::size_t h = cut[t]; h < cut[t + 1]; ++h) {
      for (std::size_t j = first[h]; j < first[h + 1]; ++j) {
        const std::uint64_t e = items[j] >> 32;
        const std::uint64_t bit = std::uint64_t(1) << (e & 63);
        distinct += (used[e >> 6] & bit) == 0;
        used[e >> 6] |= bit;
      }
      for (std::size_t j = first[h]; j < first[h + 1]; ++j) used[items[j] >> 38] = 0;
    }
    kept[t + 1] = distinct;
  }
  for (std::size_t t = 0; t < T; ++t) kept[t + 1] += kept[t];
  voxels = kept[T];
  begin_phase(phases, "sums");
  PointCloud out;
  out.frame = in.frame;
  kit::resize_huge(out.points, voxels);
  // How far ahead the sums prefetch their points: the items' input order is random, so without it every point
  // is a cache (and TLB) miss waited for in turn.
  constexpr std::size_t kPrefetch = 24;
  struct Sum {
    double x, y, z;
    std::uint64_t m;
  };
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (long t = 0; t < slices; ++t) {
    // Zeroed once; an entry is zeroed again as its centroid is emitted, so the sums need no branch on whether
    // an entry is new (with 1.6 points per voxel that branch mispredicts for most points).
    std::vector<Sum> sum(entries, Sum{0.0, 0.0, 0.0, 0});
    std::vector<std::uint64_t> used(entries / 64 + 1, 0);
    std::size_t k = kept[t];
    const std::size_t end = first[cut[t + 1]];
    for (std::size_t h = cut[t]; h < cut[t + 1]; ++h) {
      std::uint64_t lo_word = entries, hi_word = 0;
      for (std::size_t j = first[h]; j < first[h + 1]; ++j) {
        if (j + kPrefetch < end) __builtin_prefetch(&in.points[static_cast<std::uint32_t>(items[j + kPrefetch])]);
        const std::uint64_t e = items[j] >> 32;
        const Eigen::Vector3f& p = in.points[static_cast<std::uint32_t>(items[j])];
        const std::uint64_t bit = std::uint64_t(1) << (e & 63);
        lo_word = std::min(lo_word, e >> 6);
        hi_word = std::max(hi_word, e >> 6);
        Sum& s = sum[e];
        used[e >> 6] |= bit;
        s.x += p.x();
        s.y += p.y();
        s.z += p.z();
        ++s.m;
      }
      for (std::uint64_t w = lo_word; w <= hi_word && lo_word < entries; ++w) {
        for (std::uint64_t bits_left = used[w]; bits_left; bits_left &= bits_left - 1) {
          Sum& s = sum[w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits_left))];
          const double m = static_cast<double>(s.m);
          out.points[k++] = Eigen::Vector3f(static_cast<float>(s.x / m), static_cast<float>(s.y / m),
                                            static_cast<float>(s.z / m));
          s = {0.0, 0.0, 0.0, 0};
        }
        used[w] = 0;
      }
    }
  }
  return out;
}

}  // namespace cellmap::filters
