#include "voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "cloud_checks.hpp"
#include "cellmap/kit/radix_sort.hpp"
#include "voxel_buckets.hpp"
#include "cellmap/kit/huge_pages.hpp"
#include "cellmap/kit/voxel_index.hpp"

namespace cellmap::filters {
namespace {

using Coords = std::array<std::int64_t, 3>;

// Beyond 2^64 voxels no linear index exists; triples sorted z, y, x keep PCL's order.
struct TripleItem {
  Coords k;
  std::uint32_t i;
};
template <class CoordsOf>
std::vector<TripleItem> sort_triples(std::size_t n, const CoordsOf& coords_of) {
  std::vector<TripleItem> items(n);
  for (std::size_t i = 0; i < n; ++i) items[i] = {coords_of(i), static_cast<std::uint32_t>(i)};
  std::stable_sort(items.begin(), items.end(), [](const TripleItem& a, const TripleItem& b) {
    if (a.k[2] != b.k[2]) return a.k[2] < b.k[2];
    if (a.k[1] != b.k[1]) return a.k[1] < b.k[1];
    return a.k[0] < b.k[0];
  });
  return items;
}

template <class Index>
std::uint32_t average_color(const PointCloud& in, const Index& idx, std::size_t m) {
  std::uint64_t r = 0, g = 0, b = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const auto c = in.colors[idx(j)];
    r += (c >> 16) & 0xff;
    g += (c >> 8) & 0xff;
    b += c & 0xff;
  }
  const auto avg = [m](std::uint64_t s) { return static_cast<std::uint32_t>((s + m / 2) / m); };
  return (avg(r) << 16) | (avg(g) << 8) | avg(b);
}

// How far ahead the reduction prefetches the points of the sorted order: their input order is random, so
// without it every point is a cache (and TLB) miss waited for in turn.
constexpr std::size_t kPrefetch = 24;

// One output point per run of equal keys in the sorted items 0..n-1 (index_at(i): the input index of item i;
// new_run(i): item i's key differs from item i-1's). Each thread takes a slice of the items moved to a run
// boundary: one pass counts its kept voxels, a prefix sum places them, a second pass reduces them.
template <class NewRun, class IndexAt>
PointCloud reduce_runs(const PointCloud& in, const VoxelGridOptions& o, int threads, std::size_t n,
                       const NewRun& new_run, const IndexAt& index_at, std::size_t& voxels, Phases* phases) {
  begin_phase(phases, "groups");
  std::vector<std::size_t> cut(threads + 1, n), runs(threads, 0), kept(threads + 1, 0);
  for (int t = 0; t < threads; ++t) {
    std::size_t c = t == 0 ? 0 : std::max(cut[t - 1], n * t / threads);
    while (c > 0 && c < n && !new_run(c)) ++c;
    cut[t] = c;
  }
  const auto run_end = [&](std::size_t i, std::size_t end) {
    ++i;
    while (i < end && !new_run(i)) ++i;
    return i;
  };
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t) {
    std::size_t r = 0, k = 0;
    if (o.min_points <= 1) {
      // Branch-free: a run of random length 1-3 would mispredict once per voxel.
      for (std::size_t i = cut[t] + 1; i < cut[t + 1]; ++i) r += new_run(i);
      k = r += cut[t] < cut[t + 1];
    } else {
      for (std::size_t i = cut[t]; i < cut[t + 1];) {
        const std::size_t e = run_end(i, cut[t + 1]);
        ++r;
        k += e - i >= o.min_points;
        i = e;
      }
    }
    runs[t] = r;
    kept[t + 1] = k;
  }
  voxels = 0;
  for (int t = 0; t < threads; ++t) {
    voxels += runs[t];
    kept[t + 1] += kept[t];
  }
  begin_phase(phases, "reduce");
  const std::size_t outs = kept[threads];
  PointCloud out;
  out.frame = in.frame;
  kit::resize_huge(out.points, outs);
  if (in.has_normals()) kit::resize_huge(out.normals, outs);
  if (in.has_colors()) kit::resize_huge(out.colors, outs);
  // The representative of the voxel of sorted items first .. first+m-1.
  const auto emit = [&](std::size_t k, std::size_t first, std::size_t m) {
    const auto idx = [&](std::size_t j) -> std::uint32_t { return index_at(first + j); };
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < m; ++j) sum += in.points[idx(j)].template cast<double>();
    const Eigen::Vector3d c = sum / static_cast<double>(m);
    if (o.nearest) {
      std::size_t best = 0;
      double best_d = INFINITY;
      for (std::size_t j = 0; j < m; ++j) {
        const double d = (in.points[idx(j)].template cast<double>() - c).squaredNorm();
        if (d < best_d) { best_d = d; best = j; }
      }
      out.points[k] = in.points[idx(best)];
      if (in.has_normals()) out.normals[k] = in.normals[idx(best)];
      if (in.has_colors()) out.colors[k] = in.colors[idx(best)];
      return;
    }
    out.points[k] = c.cast<float>();
    if (in.has_normals()) {
      Eigen::Vector3f s = Eigen::Vector3f::Zero();
      for (std::size_t j = 0; j < m; ++j) s += in.normals[idx(j)];
      const float len = s.norm();
      out.normals[k] = len > 0 ? Eigen::Vector3f(s / len) : s;
    }
    if (in.has_colors()) out.colors[k] = average_color(in, idx, m);
  };
  // Centroids of points alone (the common case) in one streaming pass; the points of a voxel are summed in
  // the same order as emit() sums them, so the result is the same to the bit.
  const bool plain = !o.nearest && !in.has_normals() && !in.has_colors() && o.min_points <= 1;
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t) {
    std::size_t k = kept[t];
    if (plain) {
      if (cut[t] == cut[t + 1]) continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      std::size_t m = 0;
      for (std::size_t i = cut[t]; i < cut[t + 1]; ++i) {
        if (i + kPrefetch < n) __builtin_prefetch(&in.points[index_at(i + kPrefetch)]);
        if (m > 0 && new_run(i)) {
          out.points[k++] = (sum / static_cast<double>(m)).template cast<float>();
          sum.setZero();
          m = 0;
        }
        sum += in.points[index_at(i)].template cast<double>();
        ++m;
      }
      out.points[k] = (sum / static_cast<double>(m)).template cast<float>();
      continue;
    }
    for (std::size_t first = cut[t]; first < cut[t + 1];) {
      const std::size_t e = run_end(first, cut[t + 1]);
      for (std::size_t j = first; j < e && j + kPrefetch < n; ++j) {
        const std::uint32_t ahead = index_at(j + kPrefetch);
        __builtin_prefetch(&in.points[ahead]);
        if (in.has_normals()) __builtin_prefetch(&in.normals[ahead]);
        if (in.has_colors()) __builtin_prefetch(&in.colors[ahead]);
      }
      if (e - first >= o.min_points) emit(k++, first, e - first);
      first = e;
    }
  }
  return out;
}

}  // namespace

PointCloud voxel_grid(const PointCloud& in, const VoxelGridOptions& o, VoxelGridStats* stats, Phases* phases) {
  require_points(in, "voxel grid input");
  if (!(o.leaf > 0) || !std::isfinite(o.leaf)) throw Error(fmt::format("voxel leaf {} is not positive", o.leaf));
  const std::size_t n = in.size();
  const bool plain = !o.nearest && !in.has_normals() && !in.has_colors() && o.min_points <= 1;
  const bool try_buckets = plain && n >= o.bucket_points;
  int threads = try_buckets || n >= o.two_thread_points ? std::max(1, o.threads) : 1;
  begin_phase(phases, "bounds");
  float lx = in.points[0].x(), ly = in.points[0].y(), lz = in.points[0].z(), hx = lx, hy = ly, hz = lz;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = in.points[i];
    lx = std::min(lx, p.x()); ly = std::min(ly, p.y()); lz = std::min(lz, p.z());
    hx = std::max(hx, p.x()); hy = std::max(hy, p.y()); hz = std::max(hz, p.z());
  }
  const Eigen::Vector3f lo(lx, ly, lz), hi(hx, hy, hz);
  // PCL's definition, in its float arithmetic while that is exact enough to name a voxel (|index| < 2^22);
  // double beyond, where float would merge neighbouring voxels.
  const float inv_f = 1.0f / static_cast<float>(o.leaf);
  const float reach = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) * inv_f;
  const bool use_float = std::isfinite(inv_f) && reach < kit::kVoxelIndexFloatReach;
  const double inv_d = 1.0 / o.leaf;
  const auto cell = [&](float x) -> double {
    return use_float ? static_cast<double>(std::floor(x * inv_f)) : std::floor(static_cast<double>(x) * inv_d);
  };
  const auto index = [&](float x) -> std::int64_t {
    return use_float ? kit::voxel_index(x, inv_f) : kit::voxel_index_wide(x, inv_d);
  };
  Coords base;
  std::array<std::uint64_t, 3> dim;
  unsigned __int128 total = 1;
  for (int a = 0; a < 3; ++a) {
    const double l = cell(lo[a]), h = cell(hi[a]);
    if (std::abs(l) > 4.5e15 || std::abs(h) > 4.5e15)
      throw Error(fmt::format("voxel leaf {} m is too small for coordinates up to {} m: voxel index beyond 2^52",
                              o.leaf, std::max(std::abs(lo[a]), std::abs(hi[a]))));
    base[a] = static_cast<std::int64_t>(l);
    dim[a] = static_cast<std::uint64_t>(static_cast<std::int64_t>(h) - base[a] + 1);
    total *= dim[a];
  }
  const auto coords_of = [&](std::size_t i) {
    const auto& p = in.points[i];
    return Coords{index(p.x()) - base[0], index(p.y()) - base[1], index(p.z()) - base[2]};
  };
  const auto linear = [&](std::size_t i) {
    const Coords k = coords_of(i);
    return static_cast<std::uint64_t>(k[0]) +
           dim[0] * (static_cast<std::uint64_t>(k[1]) + dim[1] * static_cast<std::uint64_t>(k[2]));
  };
  const int bits = kit::bits_for(total);
  std::size_t voxels = 0;
  PointCloud out;
  const bool bucketed = try_buckets && voxel_buckets_apply(bits);
  // Everything else, a plain cloud too wide for the buckets included, takes the full sort with its own threshold.
  if (!bucketed) threads = n >= o.two_thread_points ? std::max(1, o.threads) : 1;
  if (bucketed) {
    out = voxel_centroids_by_buckets(in, threads, bits, linear, voxels, phases);
  } else if (bits <= 64) {
    // Sorting indices, not points: the items stay 8 B (16 B beyond 2^32 voxels) whatever a point carries.
    const auto sorted = [&](auto traits) {
      using Traits = decltype(traits);
      using Item = typename Traits::Item;
      begin_phase(phases, "sort");
      kit::Scratch<Item> a, b;
      const auto make = [&](std::size_t i) { return Traits::make(linear(i), static_cast<std::uint32_t>(i)); };
      const Item* it = kit::radix_sort_made<Traits>(n, bits, threads, make, a, b);
      return reduce_runs(
          in, o, threads, n, [&](std::size_t i) { return Traits::key(it[i]) != Traits::key(it[i - 1]); },
          [&](std::size_t i) { return Traits::index(it[i]); }, voxels, phases);
    };
    out = bits <= 32 ? sorted(kit::PackedItem{}) : sorted(kit::WideItem{});
  } else {
    begin_phase(phases, "sort");
    const auto items = sort_triples(n, coords_of);
    out = reduce_runs(
        in, o, threads, n, [&](std::size_t i) { return items[i].k != items[i - 1].k; },
        [&](std::size_t i) { return items[i].i; }, voxels, phases);
  }
  if (stats) *stats = {voxels, use_float, bucketed};
  return out;
}

}  // namespace cellmap::filters
