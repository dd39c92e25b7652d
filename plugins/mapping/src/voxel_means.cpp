#include "voxel_means.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "cellmap/error.hpp"
#include "cellmap/kit/radix_sort.hpp"
#include "cellmap/kit/voxel_index.hpp"

namespace cellmap::mapping {

namespace {

// 21 bits a coordinate: +-2^20 voxels, 10 km at 1 cm, far beyond any room a headset maps. Key order is then
// z, y, x from the top bits: sorting keys gives PCL's voxel order.
constexpr std::int64_t kReach = std::int64_t{1} << 20;
constexpr double kQuantum = 16777216.0;  // 2^24 steps a metre; 10 km * 2^24 * 2^25 points stays inside int64

std::int64_t fixed(float x) { return std::llrint(static_cast<double>(x) * kQuantum); }

float inverse(double leaf) {
  const float inv = 1.0f / static_cast<float>(leaf);
  if (!(leaf > 0) || !std::isfinite(inv)) throw Error(fmt::format("voxel {} m is not a positive size", leaf));
  return inv;
}

struct Index {
  std::int64_t i, j, k;
};

// The point's voxel, checked: Error naming `what` and the point when it is not finite or beyond the key's reach.
Index index_of(const Eigen::Vector3f& p, float inv, double leaf, const std::string& what) {
  const Index v{kit::voxel_index(p.x(), inv), kit::voxel_index(p.y(), inv), kit::voxel_index(p.z(), inv)};
  if (std::abs(v.i) >= kReach || std::abs(v.j) >= kReach || std::abs(v.k) >= kReach || !p.allFinite())
    throw Error(fmt::format("{}: point ({:.6g}, {:.6g}, {:.6g}) m lies beyond the reach of {} m voxels (+-{:.6g} m from "
                            "the origin): is the pose right?",
                            what, p.x(), p.y(), p.z(), leaf, kReach * leaf));
  return v;
}

std::uint64_t pack(const Index& v) {
  return static_cast<std::uint64_t>(v.i + kReach) | static_cast<std::uint64_t>(v.j + kReach) << 21 |
         static_cast<std::uint64_t>(v.k + kReach) << 42;
}

Eigen::Vector3f mean_of(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t count) {
  const double n = count * kQuantum;
  return {static_cast<float>(x / n), static_cast<float>(y / n), static_cast<float>(z / n)};
}

}  // namespace

VoxelMeans::VoxelMeans(double leaf) : leaf_(leaf), inv_(inverse(leaf)) {
  // Robin-hood probing stays short at 0.8; the default 0.5 doubled the walk's map (the demo's 653k voxels: 100 MB).
  cells_.max_load_factor(0.8f);
}

void VoxelMeans::add(PointSpan points, const std::string& what) {
  // A frame's points come row by row, and neighbouring pixels mostly share a voxel: the last one is kept at hand.
  std::uint64_t last_key = ~std::uint64_t{0};
  Sums* last = nullptr;
  for (const auto& p : points) {
    const std::uint64_t key = pack(index_of(p, inv_, leaf_, what));
    if (key != last_key) {
      last = &cells_[key];
      last_key = key;
    }
    last->x += fixed(p.x());
    last->y += fixed(p.y());
    last->z += fixed(p.z());
    ++last->count;
  }
}

void VoxelMeans::add(const SortedVoxels& other) {
  other.require_flushed();
  if (other.leaf_ != leaf_) throw Error(fmt::format("voxel means of {} m added to {} m ones", other.leaf_, leaf_));
  reserve(size() + other.size());
  for (const auto& o : other.cells_) cells_[o.key] += o.sums;
}

void VoxelMeans::clear() { cells_.clear(); }

void VoxelMeans::reserve(std::size_t voxels) {
  // robin_map's reserve rehashes to the size asked, smaller too: only ever grow, or a frame's merge would rebuild
  // the walk's map.
  if (static_cast<double>(voxels) > static_cast<double>(cells_.bucket_count()) * cells_.max_load_factor())
    cells_.reserve(voxels);
}

void VoxelMeans::append_means(std::vector<Eigen::Vector3f>& out) const {
  std::vector<std::pair<std::uint64_t, const Sums*>> order;
  order.reserve(cells_.size());
  for (const auto& [key, sums] : cells_) order.emplace_back(key, &sums);
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  out.reserve(out.size() + cells_.size());
  for (const auto& o : order) {
    const Sums& c = *o.second;
    out.push_back(mean_of(c.x, c.y, c.z, c.count));
  }
}

SortedVoxels::SortedVoxels(double leaf) : leaf_(leaf), inv_(inverse(leaf)) {
  bounds_ = {{kReach, kReach, kReach}, {-kReach, -kReach, -kReach}};
}

namespace {
// Points gathered before a sort: the demo walk's 7.1M in seven batches, in 12 MB however long the walk. Fresh
// memory's first touch is what a batch costs most (the kernel zeroes each page), so batches are small and their
// buffers are kept from one to the next.
constexpr std::size_t kBatchPoints = std::size_t{1} << 20;
}  // namespace

void SortedVoxels::add(const std::vector<std::vector<Eigen::Vector3f>>& frames, std::size_t count,
                       const std::vector<const std::string*>& what, int threads) {
  // Checked per frame, so an error names the frame; the bounds number the batch's voxels densely for the sort.
  std::vector<Bounds> b(count, bounds_);
  std::vector<std::exception_ptr> errors(count);
  const auto n = static_cast<std::int64_t>(count);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t f = 0; f < n; ++f) {
    try {
      for (const auto& p : frames[f]) {
        const Index v = index_of(p, inv_, leaf_, *what[f]);
        const std::int64_t c[3] = {v.i, v.j, v.k};
        for (int a = 0; a < 3; ++a) {
          b[f].lo[a] = std::min(b[f].lo[a], c[a]);
          b[f].hi[a] = std::max(b[f].hi[a], c[a]);
        }
      }
    } catch (...) {
      errors[f] = std::current_exception();  // an exception may not leave an OpenMP region
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  // Room for a whole batch at once: growing by doubling would fault in fresh pages at each step.
  if (points_.capacity() < kBatchPoints) points_.reserve(kBatchPoints + kBatchPoints / 2);
  for (std::size_t f = 0; f < count; ++f) {
    for (int a = 0; a < 3; ++a) {
      bounds_.lo[a] = std::min(bounds_.lo[a], b[f].lo[a]);
      bounds_.hi[a] = std::max(bounds_.hi[a], b[f].hi[a]);
    }
    points_.insert(points_.end(), frames[f].begin(), frames[f].end());
  }
  if (points_.size() >= kBatchPoints) flush(threads);
}

void SortedVoxels::flush(int threads) {
  const std::size_t n = points_.size();
  if (n == 0) return;
  const Bounds& b = bounds_;
  const std::uint64_t di = static_cast<std::uint64_t>(b.hi[0] - b.lo[0] + 1), dj = static_cast<std::uint64_t>(b.hi[1] - b.lo[1] + 1),
                      dk = static_cast<std::uint64_t>(b.hi[2] - b.lo[2] + 1);
  const auto index = [&](std::size_t q) {
    const Eigen::Vector3f& p = points_[q];
    return Index{kit::voxel_index(p.x(), inv_), kit::voxel_index(p.y(), inv_), kit::voxel_index(p.z(), inv_)};
  };
  // x fastest, as in the packed key: the dense order is the key order.
  const auto dense = [&](std::size_t q) {
    const Index v = index(q);
    return static_cast<std::uint64_t>(v.i - b.lo[0]) +
           di * (static_cast<std::uint64_t>(v.j - b.lo[1]) + dj * static_cast<std::uint64_t>(v.k - b.lo[2]));
  };
  const int bits = kit::bits_for(static_cast<unsigned __int128>(di) * dj * dk);
  batch_.clear();
  batch_.reserve(n);
  const auto reduce = [&](auto traits, auto& scratch) {
    using Traits = decltype(traits);
    using Item = typename Traits::Item;
    // Sized once for a batch and a half: the sort keeps them while they hold n.
    for (auto& buffer : scratch)
      if (buffer.size() < n) buffer = kit::Scratch<Item>(std::max(n, kBatchPoints + kBatchPoints / 2));
    const auto* it = kit::radix_sort_made<Traits>(
        n, bits, threads, [&](std::size_t q) { return Traits::make(dense(q), static_cast<std::uint32_t>(q)); },
        scratch[0], scratch[1]);
    // Each thread reduces a stretch of the sorted items that starts at a voxel's first point; the stretches are
    // then joined in order. The points are read in voxel order, all over the batch: fetched a few dozen ahead, the
    // misses overlap.
    const std::size_t T = static_cast<std::size_t>(std::max(1, threads));
    std::vector<std::size_t> from(T + 1, n);
    for (std::size_t t = 0; t < T; ++t) {
      std::size_t q = n * t / T;
      while (q > 0 && q < n && Traits::key(it[q]) == Traits::key(it[q - 1])) ++q;
      from[t] = q;
    }
    parts_.resize(T);
    for (auto& part : parts_) part.clear();
#pragma omp parallel for num_threads(threads) schedule(static, 1)
    for (std::size_t t = 0; t < T; ++t) {
      constexpr std::size_t kAhead = 32;
      auto& part = parts_[t];
      const std::size_t end = std::max(from[t], from[t + 1]);
      for (std::size_t q = from[t]; q < end; ++q) {
        if (q + kAhead < end) __builtin_prefetch(&points_[Traits::index(it[q + kAhead])]);
        const std::size_t at = Traits::index(it[q]);
        const Eigen::Vector3f& p = points_[at];
        if (q == from[t] || Traits::key(it[q]) != Traits::key(it[q - 1])) part.push_back({pack(index(at)), {}});
        auto& c = part.back().sums;
        c.x += fixed(p.x());
        c.y += fixed(p.y());
        c.z += fixed(p.z());
        ++c.count;
      }
    }
    for (const auto& part : parts_) batch_.insert(batch_.end(), part.begin(), part.end());
  };
  // A few metres of 1 cm voxels take under 32 bits: then the item is 8 B, the key beside a 32-bit index.
  if (bits <= 32) {
    reduce(kit::PackedItem{}, packed_);
  } else {
    reduce(kit::WideItem{}, wide_);
  }
  points_.clear();
  bounds_ = {{kReach, kReach, kReach}, {-kReach, -kReach, -kReach}};
  // Both in key order: one pass merges them.
  merged_.clear();
  // With room to grow: the two arrays take turns, and each new block is fresh memory to fault in.
  const std::size_t need = cells_.size() + batch_.size();
  if (merged_.capacity() < need) merged_.reserve(need + need / 2);
  std::size_t x = 0, y = 0;
  while (x < cells_.size() || y < batch_.size()) {
    if (y == batch_.size() || (x < cells_.size() && cells_[x].key < batch_[y].key)) {
      merged_.push_back(cells_[x++]);
    } else if (x == cells_.size() || batch_[y].key < cells_[x].key) {
      merged_.push_back(batch_[y++]);
    } else {
      Cell c = cells_[x++];
      c.sums += batch_[y++].sums;
      merged_.push_back(c);
    }
  }
  cells_.swap(merged_);
}

void SortedVoxels::require_flushed() const {
  if (!points_.empty()) throw std::logic_error("SortedVoxels: flush() before reading the voxels");
}

void SortedVoxels::append_means(std::vector<Eigen::Vector3f>& out) const {
  require_flushed();
  out.reserve(out.size() + cells_.size());
  for (const auto& c : cells_) out.push_back(mean_of(c.sums.x, c.sums.y, c.sums.z, c.sums.count));
}

}  // namespace cellmap::mapping
