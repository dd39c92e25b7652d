#include "cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "cellmap/error.hpp"
#include "cellmap/kit/radix_sort.hpp"
#include "cellmap/kit/huge_pages.hpp"

namespace cellmap::filters {
namespace {

constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();

// Narrow keys halve the sort's memory traffic: most clouds need fewer than 2^32 cells.
template <class Traits, class KeyOf>
void sort_into(std::size_t n, const KeyOf& key_of, int bits, int threads, kit::Scratch<std::uint32_t>& order,
               std::vector<std::uint32_t>& start, std::vector<std::uint64_t>& cell_key) {
  using Item = typename Traits::Item;
  kit::Scratch<Item> a, b;
  const auto make = [&](std::size_t i) { return Traits::make(key_of(i), static_cast<std::uint32_t>(i)); };
  const Item* it = kit::radix_sort_made<Traits>(n, bits, threads, make, a, b);
  order = kit::Scratch<std::uint32_t>(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) order[i] = Traits::index(it[i]);
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || Traits::key(it[i]) != Traits::key(it[i - 1])) {
      start.push_back(static_cast<std::uint32_t>(i));
      cell_key.push_back(Traits::key(it[i]));
    }
  start.push_back(static_cast<std::uint32_t>(n));
}

}  // namespace

CellGrid::CellGrid(const std::vector<Eigen::Vector3f>& points, double cell, int threads)
    : cell_(cell), inv_(1.0 / cell) {
  const std::size_t n = points.size();
  if (n > std::numeric_limits<std::uint32_t>::max() - 1) throw Error("cloud has more than 4 billion points");
  if (!(cell > 0) || !std::isfinite(inv_)) throw Error(fmt::format("grid cell size {} is not positive", cell));
  float lx = INFINITY, ly = INFINITY, lz = INFINITY, hx = -INFINITY, hy = -INFINITY, hz = -INFINITY;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = points[i];
    lx = std::min(lx, p.x()); ly = std::min(ly, p.y()); lz = std::min(lz, p.z());
    hx = std::max(hx, p.x()); hy = std::max(hy, p.y()); hz = std::max(hz, p.z());
  }
  const double lo[3] = {lx, ly, lz}, hi[3] = {hx, hy, hz};
  unsigned __int128 total = 1;
  for (int a = 0; a < 3; ++a) {
    const double l = std::floor(lo[a] * inv_), h = std::floor(hi[a] * inv_);
    // 2^52: every cell coordinate is an exact double and the differences below cannot overflow.
    if (std::abs(l) > 4.5e15 || std::abs(h) > 4.5e15)
      throw Error(fmt::format("cell size {} m is too small for coordinates up to {} m (cell index beyond 2^52)",
                              cell, std::max(std::abs(lo[a]), std::abs(hi[a]))));
    lo_[a] = static_cast<std::int64_t>(l);
    dim_[a] = static_cast<std::uint64_t>(static_cast<std::int64_t>(h) - lo_[a] + 1);
    total *= dim_[a];
  }
  if (total > static_cast<unsigned __int128>(std::numeric_limits<std::uint64_t>::max() / 2))
    throw Error(fmt::format("cell size {} m is too small for an extent of {} x {} x {} m (more than 2^63 cells)", cell,
                            hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
  const int bits = kit::bits_for(total);
  const auto key_of = [&](std::size_t i) { return linear(coords_of(points[i])); };
  if (bits <= 32)
    sort_into<kit::PackedItem>(n, key_of, bits, threads, order_, start_, cell_key_);
  else
    sort_into<kit::WideItem>(n, key_of, bits, threads, order_, start_, cell_key_);

  // The input order is random with respect to cells: prefetching a little ahead keeps several misses in flight.
  constexpr std::size_t kPrefetch = 24;
  sorted_ = kit::Scratch<Eigen::Vector3f>(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kPrefetch < n) __builtin_prefetch(&points[order_[i + kPrefetch]]);
    sorted_[i] = points[order_[i]];
  }

  std::size_t slots = 16;
  slot_shift_ = 60;
  while (slots < 2 * cell_key_.size()) { slots *= 2; --slot_shift_; }
  kit::resize_huge(slot_key_, slots);
  std::fill(slot_key_.begin(), slot_key_.end(), kEmpty);
  kit::resize_huge(slot_cell_, slots);
  for (std::size_t c = 0; c < cell_key_.size(); ++c) {
    std::size_t s = (cell_key_[c] * 0x9E3779B97F4A7C15ull) >> slot_shift_;
    while (slot_key_[s] != kEmpty) s = (s + 1) & (slots - 1);
    slot_key_[s] = cell_key_[c];
    slot_cell_[s] = static_cast<std::uint32_t>(c);
  }
}

CellGrid::Coords CellGrid::coords_of(const Eigen::Vector3f& p) const {
  Coords k;
  for (int a = 0; a < 3; ++a) {
    // floor() is a library call without SSE4.1; below 2^52 truncation corrected by one under zero is the same.
    const double v = static_cast<double>(p[a]) * inv_;
    std::int64_t f;
    if (std::abs(v) < 4.5e15) {
      f = static_cast<std::int64_t>(v);
      f -= v < static_cast<double>(f);
    } else {
      f = static_cast<std::int64_t>(std::floor(v));
    }
    const auto c = f - lo_[a];
    k[a] = c;
  }
  return k;
}

CellGrid::Coords CellGrid::coords_of_cell(std::size_t c) const {
  std::uint64_t key = cell_key_[c];
  Coords k;
  k[0] = static_cast<std::int64_t>(key % dim_[0]);
  key /= dim_[0];
  k[1] = static_cast<std::int64_t>(key % dim_[1]);
  k[2] = static_cast<std::int64_t>(key / dim_[1]);
  return k;
}

std::size_t CellGrid::lower_bound(std::uint64_t key) const {
  return static_cast<std::size_t>(std::lower_bound(cell_key_.begin(), cell_key_.end(), key) - cell_key_.begin());
}

std::int64_t CellGrid::find(const Coords& k) const {
  for (int a = 0; a < 3; ++a)
    if (k[a] < 0 || static_cast<std::uint64_t>(k[a]) >= dim_[a]) return -1;
  const std::uint64_t key = linear(k);
  const std::size_t mask = slot_key_.size() - 1;
  std::size_t s = (key * 0x9E3779B97F4A7C15ull) >> slot_shift_;
  while (true) {
    if (slot_key_[s] == key) return slot_cell_[s];
    if (slot_key_[s] == kEmpty) return -1;
    s = (s + 1) & mask;
  }
}

}  // namespace cellmap::filters
