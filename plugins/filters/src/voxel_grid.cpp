#include "voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "cloud_checks.hpp"
#include "radix_sort.hpp"

namespace cellmap::filters {
namespace {

using Coords = std::array<std::int64_t, 3>;

// Points grouped by voxel: order[start[v] .. start[v+1]) are the input indices of voxel v, voxels in PCL order.
struct Groups {
  std::vector<std::uint32_t> order;
  std::vector<std::uint32_t> start;
};

template <class Key, class KeyOf>
Groups group_radix(std::size_t n, const KeyOf& key_of, int bits, int threads, Phases* phases) {
  begin_phase(phases, "keys");
  Groups g;
  std::vector<Key> keys(n);
  g.order.resize(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    keys[i] = static_cast<Key>(key_of(i));
    g.order[i] = static_cast<std::uint32_t>(i);
  }
  begin_phase(phases, "sort");
  radix_sort(keys, g.order, bits, threads);
  begin_phase(phases, "groups");
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || keys[i] != keys[i - 1]) g.start.push_back(static_cast<std::uint32_t>(i));
  g.start.push_back(static_cast<std::uint32_t>(n));
  return g;
}

// Beyond 2^64 voxels no linear index exists; triples sorted z, y, x keep PCL's order.
template <class CoordsOf>
Groups group_triples(std::size_t n, const CoordsOf& coords_of) {
  struct Item {
    Coords k;
    std::uint32_t i;
  };
  std::vector<Item> items(n);
  for (std::size_t i = 0; i < n; ++i) items[i] = {coords_of(i), static_cast<std::uint32_t>(i)};
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.k[2] != b.k[2]) return a.k[2] < b.k[2];
    if (a.k[1] != b.k[1]) return a.k[1] < b.k[1];
    return a.k[0] < b.k[0];
  });
  Groups g;
  g.order.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.order[i] = items[i].i;
    if (i == 0 || items[i].k != items[i - 1].k) g.start.push_back(static_cast<std::uint32_t>(i));
  }
  g.start.push_back(static_cast<std::uint32_t>(n));
  return g;
}

std::uint32_t average_color(const PointCloud& in, const std::uint32_t* idx, std::size_t m) {
  std::uint64_t r = 0, g = 0, b = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const auto c = in.colors[idx[j]];
    r += (c >> 16) & 0xff;
    g += (c >> 8) & 0xff;
    b += c & 0xff;
  }
  const auto avg = [m](std::uint64_t s) { return static_cast<std::uint32_t>((s + m / 2) / m); };
  return (avg(r) << 16) | (avg(g) << 8) | avg(b);
}

}  // namespace

PointCloud voxel_grid(const PointCloud& in, const VoxelGridOptions& o, VoxelGridStats* stats, Phases* phases) {
  require_points(in, "voxel grid input");
  if (!(o.leaf > 0) || !std::isfinite(o.leaf)) throw Error(fmt::format("voxel leaf {} is not positive", o.leaf));
  const std::size_t n = in.size();
  const int threads = std::max(1, o.threads);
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
  const bool use_float = std::isfinite(inv_f) && reach < 4194304.0f;
  const double inv_d = 1.0 / o.leaf;
  const auto cell = [&](float x) -> double {
    return use_float ? static_cast<double>(std::floor(x * inv_f)) : std::floor(static_cast<double>(x) * inv_d);
  };
  // floor() without SSE4.1 is a library call per coordinate; truncation corrected by one below zero is the same
  // integer for every float under 2^22 in magnitude (use_float guarantees that).
  const auto index = [&](float x) -> std::int64_t {
    if (!use_float) return static_cast<std::int64_t>(std::floor(static_cast<double>(x) * inv_d));
    const float v = x * inv_f;
    const auto t = static_cast<std::int32_t>(v);
    return t - (v < static_cast<float>(t));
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
  const int bits = bits_for(total);
  Groups g = bits <= 32   ? group_radix<std::uint32_t>(n, linear, bits, threads, phases)
             : bits <= 64 ? group_radix<std::uint64_t>(n, linear, bits, threads, phases)
                          : group_triples(n, coords_of);
  const std::size_t voxels = g.start.size() - 1;
  if (stats) *stats = {voxels, use_float};

  std::vector<std::uint32_t> kept;
  kept.reserve(voxels);
  for (std::size_t v = 0; v < voxels; ++v)
    if (g.start[v + 1] - g.start[v] >= o.min_points) kept.push_back(static_cast<std::uint32_t>(v));

  begin_phase(phases, "reduce");
  PointCloud out;
  out.frame = in.frame;
  out.points.resize(kept.size());
  if (in.has_normals()) out.normals.resize(kept.size());
  if (in.has_colors()) out.colors.resize(kept.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::uint32_t* idx = &g.order[g.start[kept[k]]];
    const std::size_t m = g.start[kept[k] + 1] - g.start[kept[k]];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < m; ++j) sum += in.points[idx[j]].cast<double>();
    const Eigen::Vector3d c = sum / static_cast<double>(m);
    if (o.nearest) {
      std::size_t best = 0;
      double best_d = INFINITY;
      for (std::size_t j = 0; j < m; ++j) {
        const double d = (in.points[idx[j]].cast<double>() - c).squaredNorm();
        if (d < best_d) { best_d = d; best = j; }
      }
      out.points[k] = in.points[idx[best]];
      if (in.has_normals()) out.normals[k] = in.normals[idx[best]];
      if (in.has_colors()) out.colors[k] = in.colors[idx[best]];
      continue;
    }
    out.points[k] = c.cast<float>();
    if (in.has_normals()) {
      Eigen::Vector3f s = Eigen::Vector3f::Zero();
      for (std::size_t j = 0; j < m; ++j) s += in.normals[idx[j]];
      const float len = s.norm();
      out.normals[k] = len > 0 ? Eigen::Vector3f(s / len) : s;
    }
    if (in.has_colors()) out.colors[k] = average_color(in, idx, m);
  }
  return out;
}

}  // namespace cellmap::filters
